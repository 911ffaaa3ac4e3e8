#pragma once
// The executor's logs, written as the run goes and flushed at every jump, every safety message and
// at the end, so that a run stopped by a signal leaves them complete up to its last cycle:
//   events.csv  the automaton's jumps (the columns of `trady simulate`'s events.csv)
//   cycles.csv  one line per control cycle: timing, state age, rotor thrusts, servo targets
//   safety.log  arming, watchdog, interlock refusals, device failures, shutdown

#include <array>
#include <cstdio>
#include <string>

#include "trady/automata/hybrid_automaton.hpp"
#include "trady/automata/trace.hpp"

namespace trady::hal {

struct CycleLogLine {
  double time_s = 0.0;  ///< mission time
  const char* phase = "";
  const char* location = "";
  double state_age_s = 0.0;
  double cycle_s = 0.0;   ///< the cycle's own work
  double jitter_s = 0.0;  ///< its start after the scheduled start
  std::array<double, 8> thrust_n{};
  int magnet_target_raw = 0;
  int pegs_target_raw = 0;
};

class ExecutorLog {
 public:
  ExecutorLog() = default;
  ExecutorLog(const ExecutorLog&) = delete;
  ExecutorLog& operator=(const ExecutorLog&) = delete;
  ~ExecutorLog();

  /// Creates the three files in `directory` (which must exist). @return false with `error` set.
  bool open(const std::string& directory, std::string& error) noexcept;
  [[nodiscard]] bool is_open() const noexcept { return events_ != nullptr; }

  /// One jump, as a row of the one events.csv schema (trady/automata/trace_io.hpp).
  void event(const HybridAutomaton& automaton, const EventRecord& event) noexcept;
  void cycle(const CycleLogLine& line) noexcept;
  /// A line of safety.log, prefixed with the mission time (or the executor clock before flight).
  void safety(double time_s, const std::string& message) noexcept;
  void flush() noexcept;
  void close() noexcept;

 private:
  std::FILE* events_ = nullptr;
  std::FILE* cycles_ = nullptr;
  std::FILE* safety_ = nullptr;
  long cycles_since_flush_ = 0;
};

}  // namespace trady::hal
