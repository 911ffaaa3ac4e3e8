#pragma once
// `trady simulate [SCENARIO]`: one assembly/disassembly mission of the TRADY pair, its report on the
// terminal and (with --out) its result files and plots. The helpers below are shared with
// `trady experiment transition`.

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "trady/automata/simulation_options.hpp"
#include "trady/robot/mission.hpp"
#include "trady/robot/mission_config.hpp"
#include "trady/robot/mission_report.hpp"

namespace trady::cli {

/// Exit codes of the mission commands (besides 0 for a completed mission and 2 for user errors).
inline constexpr int kExitAbort = 3;       ///< the mission ended in Abort: a deliberate, safe end
inline constexpr int kExitIncomplete = 4;  ///< neither complete nor aborted, or the simulator failed
/// Stopped by SIGINT or SIGTERM; what finished is reported and written (as `deploy`'s kExitStopped).
inline constexpr int kExitInterrupted = 5;

/// Command-line changes to a scenario, applied after loading it.
struct ScenarioOverrides {
  std::optional<std::uint64_t> seed;
  bool no_transition = false;  ///< controllers.transition.enabled = false
  std::optional<GuardSemantics> semantics;
  std::optional<Integrator> integrator;
  std::optional<double> end_time_s;
};

struct SimulateCommandOptions {
  std::string scenario_path;     ///< empty: the embedded default scenario
  std::string output_directory;  ///< empty: print the report only
  ScenarioOverrides overrides;
  bool quiet = false;     ///< no progress lines on stderr
  bool no_plots = false;  ///< with --out: skip the gnuplot figures
  // A registered model instead of a scenario (`trady simulate MODEL …`, model_commands.hpp).
  std::vector<std::string> specs;   ///< --spec, repeatable: evaluated on the run
  std::string spec_file;            ///< --spec-file
  std::string run_path;             ///< --run FILE: parameters and inputs of one run
  std::vector<std::string> params;  ///< --param NAME=VALUE
};

/// Registers the `simulate` subcommand; parsed values land in `options`.
CLI::App* add_simulate_command(CLI::App& app, SimulateCommandOptions& options);

/// Runs the mission and prints its report. Returns 0 (complete), kExitAbort or kExitIncomplete.
/// @throws std::invalid_argument (ScenarioError included) for a bad scenario or override, and
///         std::runtime_error when the output files cannot be written.
int run_simulate_command(const SimulateCommandOptions& options, std::ostream& out, std::ostream& err);

// --- shared with `trady experiment transition` ----------------------------------------------------

/// Registers --seed, --no-transition (optional), --semantics and --end-time on `sub`.
void add_override_options(CLI::App* sub, ScenarioOverrides& overrides, bool with_transition_flag);

/// The scenario at `path` (empty: the embedded default) with `overrides` applied, validated.
/// @throws std::invalid_argument (ScenarioError for the file, plain for an override out of range).
MissionConfig load_mission_config(const std::string& path, const ScenarioOverrides& overrides);

/// run_mission with progress lines on `err` unless `quiet`: on a terminal a line per location,
/// updated in place about once per simulated second; otherwise a line every 10 simulated seconds.
MissionRun run_mission_with_progress(const MissionConfig& config, bool quiet, std::ostream& err,
                                     const std::string& prefix = "", std::function<bool()> stop_requested = {});

/// 0, kExitAbort or kExitIncomplete for the summary's outcome.
int mission_exit_code(const MissionSummary& summary);

/// "complete", "abort (cause)", "incomplete (status: message)".
std::string describe_outcome(const MissionSummary& summary);

/// The terminal report of one run (locations, outcome, docking, switches, solver, timing).
/// `source` names the scenario file (empty: the embedded default).
void print_mission_report(std::ostream& out, const MissionRun& run, const MissionSummary& summary,
                          const std::string& source);

/// Writes the result files and (unless `no_plots`) the plots into `directory`, then tells `out`
/// (and `err` for a skipped plot step) what was written, naming the directory `shown` when given
/// (the final name of a staged directory).
/// @throws std::runtime_error naming the path when a result file cannot be written.
void write_mission_directory(const std::string& directory, const MissionRun& run, const MissionSummary& summary,
                             bool no_plots, std::ostream& out, std::ostream& err, const std::string& shown = "");

}  // namespace trady::cli
