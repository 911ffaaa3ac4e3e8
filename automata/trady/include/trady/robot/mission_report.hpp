#pragma once
// What a mission run amounts to: the outcome, the location sequence, the docking time, the switches
// with their thrust jumps and altitude excursions, and the trace as a table of named columns.

#include <optional>
#include <string>
#include <vector>

#include "trady/robot/mission.hpp"

namespace trady {

/// One stay in a location.
struct LocationVisit {
  std::string location;
  double enter_s = 0.0;
  double leave_s = 0.0;  ///< the final time for the last visit
  std::string left_by;   ///< label of the edge that left it (empty for the last visit)
};

/// A change of controller and how the pair took it (sec. Stability of System Switching).
struct SwitchSummary {
  double time_s = 0.0;
  bool to_assembled = true;
  double total_before_n = 0.0;       ///< Σλ commanded just before [N]
  double total_new_raw_n = 0.0;      ///< Σλ the new controller asked for at its first tick [N]
  double total_new_applied_n = 0.0;  ///< Σλ after the transition scaling [N]
  /// total_new_applied_n − total_before_n: the discrete jump the rotors were asked for [N].
  double total_jump_n = 0.0;
  /// Over the window after the switch: max (z − z_target) and max |z − z_target| of the units'
  /// mean altitude (the pair's CoG while docked) [m].
  double max_rise_m = 0.0;
  double altitude_excursion_m = 0.0;
  /// The same over the window before the switch, as a baseline [m].
  double altitude_excursion_before_m = 0.0;
  double peak_desired_thrust_n = 0.0;  ///< largest desired rotor thrust in the window after [N]
  int clipped_samples = 0;             ///< trace samples in the window with a rotor asked beyond λ_max
};

struct MissionSummary {
  std::string name;
  /// "complete", "abort" / "abort_docked" (with abort_cause), or "incomplete" (the run ended
  /// elsewhere: end time reached or a simulator status other than completed).
  std::string outcome;
  std::string abort_cause;  ///< label of the hazard edge, e.g. "snag", "timeout"
  RunStatus status = RunStatus::kCompleted;
  std::string message;
  std::string semantics;
  std::uint64_t seed = 0;
  std::vector<LocationVisit> visits;
  std::optional<double> docking_duration_s;  ///< assemble command → capture [s]
  std::optional<double> capture_time_s;
  std::optional<double> release_time_s;
  int alignment_retries = 0;  ///< Approach → Standby jumps (¬#1)
  int docking_retries = 0;    ///< Docking → Approach jumps (¬#2)
  std::vector<SwitchSummary> switches;
  double peak_desired_thrust_n = 0.0;
  double peak_desired_time_s = 0.0;
  double max_thrust_n = 0.0;  ///< λ_max
  long saturated_ticks = 0;
  long control_ticks = 0;
  SolverStatistics statistics;
  double simulated_s = 0.0;
  double wall_time_s = 0.0;
  double real_time_factor = 0.0;  ///< simulated_s / wall_time_s
};

/// Window after (and before) each switch over which excursions are measured [s].
inline constexpr double kSwitchWindow_s = 5.0;

MissionSummary summarize(const MissionRun& run);

/// The trace as columns (trace.csv): time, location, both units' {C} poses (x, y, z, roll, pitch,
/// yaw), actual and desired rotor thrusts, W of each unit, robustness of #1 and #2 (as the FSM
/// measures), the mechanism's commanded state, each unit's altitude error.
struct MissionTable {
  std::vector<std::string> columns;  ///< numeric columns; the location is separate
  std::vector<std::string> locations;
  std::vector<std::vector<double>> rows;
  /// Index of a column by name. @throws std::out_of_range naming it.
  [[nodiscard]] std::size_t column(const std::string& name) const;
};

/// Output and jump samples of the run, in time order.
MissionTable mission_table(const MissionRun& run);

}  // namespace trady
