#pragma once
// `trady experiment circle|yaw`: the paper's closed-loop flight experiments in simulation.

#include <cstdint>
#include <iosfwd>

#include <CLI/CLI.hpp>

namespace trady::cli {

struct ExperimentCommandOptions {
  std::uint64_t seed = 1;
  bool calm = false;  ///< gusts and sensor noise off
  bool json = false;
  double duration_s = 60.0;   ///< circle: two laps at two laps a minute
  double yaw_step_rad = 2.0;  ///< yaw: the commanded step
};

struct ExperimentCommand {
  CLI::App* circle = nullptr;
  CLI::App* yaw = nullptr;
};

/// Registers `experiment circle` and `experiment yaw`; parsed values land in `options`.
ExperimentCommand add_experiment_command(CLI::App& app, ExperimentCommandOptions& options);

/// The circle (radius 0.5 m, 1 m altitude, two laps a minute) for the female unit, the male unit and
/// the assembled pair: position RMSE beside the paper's. Returns 0 when all three runs completed.
int run_experiment_circle(const ExperimentCommandOptions& options, std::ostream& out, std::ostream& err);
/// A yaw step at hover for a unit and the assembled pair: the largest yaw torque delivered beside
/// the paper's. Returns 0 when both runs completed.
int run_experiment_yaw(const ExperimentCommandOptions& options, std::ostream& out, std::ostream& err);

}  // namespace trady::cli
