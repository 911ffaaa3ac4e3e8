#include "trady/hal/executor_log.hpp"

#include "trady/automata/trace_io.hpp"

#include <cerrno>
#include <cstring>

namespace trady::hal {

ExecutorLog::~ExecutorLog() { close(); }

bool ExecutorLog::open(const std::string& directory, std::string& error) noexcept {
  close();
  auto open_one = [&](const char* name, std::FILE*& file) {
    const std::string path = directory + "/" + name;
    file = std::fopen(path.c_str(), "w");
    if (!file) error = "cannot write " + path + ": " + std::strerror(errno);
    return file != nullptr;
  };
  if (!open_one("events.csv", events_) || !open_one("cycles.csv", cycles_) || !open_one("safety.log", safety_)) {
    close();
    return false;
  }
  std::fprintf(events_, "%s\n", events_csv_header().c_str());
  std::fputs("time_s,phase,location,state_age_s,cycle_s,jitter_s", cycles_);
  for (int i = 1; i <= 8; ++i) std::fprintf(cycles_, ",thrust%d", i);
  std::fputs(",magnet_target,pegs_target\n", cycles_);
  flush();
  return true;
}

void ExecutorLog::event(const HybridAutomaton& automaton, const EventRecord& event) noexcept {
  if (!events_) return;
  try {
    std::fprintf(events_, "%s\n", events_csv_row(automaton, event).c_str());
  } catch (...) {
    std::fputs("# an event could not be written (out of memory)\n", events_);
  }
  flush();
}

void ExecutorLog::cycle(const CycleLogLine& l) noexcept {
  if (!cycles_) return;
  std::fprintf(cycles_, "%.10g,%s,%s,%.6g,%.6g,%.6g", l.time_s, l.phase, l.location, l.state_age_s, l.cycle_s,
               l.jitter_s);
  for (double t : l.thrust_n) std::fprintf(cycles_, ",%.6g", t);
  std::fprintf(cycles_, ",%d,%d\n", l.magnet_target_raw, l.pegs_target_raw);
  if (++cycles_since_flush_ >= 40) {
    std::fflush(cycles_);
    cycles_since_flush_ = 0;
  }
}

void ExecutorLog::safety(double time_s, const std::string& message) noexcept {
  if (!safety_) return;
  std::fprintf(safety_, "[%10.4f] %s\n", time_s, message.c_str());
  flush();
}

void ExecutorLog::flush() noexcept {
  for (std::FILE* f : {events_, cycles_, safety_}) {
    if (f) std::fflush(f);
  }
  cycles_since_flush_ = 0;
}

void ExecutorLog::close() noexcept {
  for (std::FILE** f : {&events_, &cycles_, &safety_}) {
    if (*f) std::fclose(*f);
    *f = nullptr;
  }
}

}  // namespace trady::hal
