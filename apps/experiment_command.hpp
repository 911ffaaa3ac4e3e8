#pragma once
// `trady experiment circle|yaw|transition`: the paper's closed-loop flight experiments in simulation.

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "simulate_command.hpp"
#include "trady/robot/mission.hpp"
#include "trady/robot/mission_report.hpp"

namespace trady::cli {

struct ExperimentCommandOptions {
  std::uint64_t seed = 1;
  bool calm = false;  ///< gusts and sensor noise off
  bool json = false;
  double duration_s = 60.0;   ///< circle: two laps at two laps a minute
  double yaw_step_rad = 2.0;  ///< yaw: the commanded step
  // transition: the mission with and without the thrust transition.
  std::string scenario_path;     ///< empty: the embedded default scenario
  std::string output_directory;  ///< empty: print the comparison only
  ScenarioOverrides mission;     ///< --seed, --semantics, --end-time
  bool quiet = false;
  bool no_plots = false;
};

struct ExperimentCommand {
  CLI::App* circle = nullptr;
  CLI::App* yaw = nullptr;
  CLI::App* transition = nullptr;
};

/// One run of the thrust-transition ablation: a unit z allocation (equation:lambda_z, or as the
/// makers flew it) with or without the thrust transition (equation:trans_lambda).
struct TransitionAblationRun {
  UnitZAllocation allocation = UnitZAllocation::kEquation;
  bool transition = true;
  std::string key;    ///< output directory and JSON key, e.g. "as_flown_without_transition"
  std::string title;  ///< table header, e.g. "as flown, without W"
  MissionRun run;
  MissionSummary summary;
};

/// The four runs of the ablation on `base` (same scenario and seed; only
/// controllers.unit.z_allocation and controllers.transition.enabled differ), in the order
/// equation with, equation without, as flown with, as flown without. Progress lines go to `err`
/// unless `quiet`.
std::vector<TransitionAblationRun> run_transition_ablation(const MissionConfig& base, bool quiet, std::ostream& err);

/// The first switch of `summary` in the given direction, if any.
std::optional<SwitchSummary> first_switch(const MissionSummary& summary, bool to_assembled);

/// Registers `experiment circle`, `experiment yaw` and `experiment transition`; parsed values land in `options`.
ExperimentCommand add_experiment_command(CLI::App& app, ExperimentCommandOptions& options);

/// The circle (radius 0.5 m, 1 m altitude, two laps a minute) for the female unit, the male unit and
/// the assembled pair: position RMSE beside the paper's. Returns 0 when all three runs completed.
int run_experiment_circle(const ExperimentCommandOptions& options, std::ostream& out, std::ostream& err);
/// A yaw step at hover for a unit and the assembled pair: the largest yaw torque delivered beside
/// the paper's. Returns 0 when both runs completed.
int run_experiment_yaw(const ExperimentCommandOptions& options, std::ostream& out, std::ostream& err);
/// The mission twice, with and without the thrust transition (same scenario and seed): the docking
/// and undocking switches side by side beside the paper's figures. With an output directory, each
/// run's files and plots go to with_transition/ and without_transition/, plus comparison.json.
/// Returns 0 when both runs ended complete or in Abort, kExitIncomplete otherwise.
/// @throws std::invalid_argument for a bad scenario, std::runtime_error for an unwritable directory.
int run_experiment_transition(const ExperimentCommandOptions& options, std::ostream& out, std::ostream& err);

}  // namespace trady::cli
