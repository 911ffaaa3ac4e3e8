#pragma once
// `trady deploy [SCENARIO] --hal sim|emulated|serial|pwm`: runs the mission automaton through the
// HAL's executor — on the simulated plant (software in the loop), through device emulators on
// pseudo-terminals (hardware in the loop), or on the robot's servos and ESCs — with arming, the
// watchdog, the docking interlock, and SIGINT / SIGTERM → motors idle, disarm, logs flushed.

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "simulate_command.hpp"

namespace trady::cli {

/// Exit codes of `trady deploy` besides 0 (mission complete), 2 (user error), kExitAbort and
/// kExitIncomplete (watchdog, end time, device or automaton failure).
inline constexpr int kExitStopped = 5;        ///< stopped by a signal (idle, disarmed)
inline constexpr int kExitArmingRefused = 6;  ///< never armed

struct DeployCommandOptions {
  std::string scenario_path;  ///< empty: the embedded default scenario
  std::string config_path;    ///< empty: the defaults (`--print-config` shows them)
  std::string hal;            ///< overrides hal.backend when given
  std::string output_directory;
  ScenarioOverrides overrides;
  bool realtime = false;  ///< overrides hal.realtime when set
  bool print_config = false;
  bool quiet = false;
  std::vector<std::string> specs;  ///< --spec: safety specs (past-time STL) monitored every cycle
  std::string spec_file;           ///< --spec-file: more of them, one per line
};

CLI::App* add_deploy_command(CLI::App& app, DeployCommandOptions& options);

/// @throws std::invalid_argument (ScenarioError included) for a bad scenario or configuration, and
///         std::runtime_error when the devices or the output directory cannot be set up.
int run_deploy_command(const DeployCommandOptions& options, std::ostream& out, std::ostream& err);

}  // namespace trady::cli
