#pragma once
// Everything one assembly/disassembly mission of the TRADY pair needs: the two units (the
// controllers' model and the plant's deviation from it), the controllers, disturbances and faults,
// the guards' tolerances, the docking mechanism, the mission timeline and the safety limits.
// A YAML scenario (scenarios/) maps one to one onto this struct; MissionConfig::validate() is the
// single place where ranges are checked, so the C++ API and the scenario files agree.

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "trady/automata/simulation_options.hpp"
#include "trady/controllers/fully_actuated_controller.hpp"
#include "trady/controllers/integral_carry_over.hpp"
#include "trady/controllers/thrust_transition.hpp"
#include "trady/controllers/under_actuated_controller.hpp"
#include "trady/dynamics/assembly.hpp"
#include "trady/dynamics/gust.hpp"
#include "trady/dynamics/interaction_force.hpp"
#include "trady/dynamics/sensor_noise.hpp"
#include "trady/guards/docking_guards.hpp"

namespace trady {

/// One unit: what its controller believes (`model`) and how the real airframe differs from it.
struct UnitConfig {
  /// The controllers' model: mass properties in the unit's body frame and the rotors.
  UnitModel model = UnitModel::trady_unit();
  /// The plant: true mass = mass_scale · m, true inertia = mass_scale · inertia_scale · I
  /// (documented model error, sec. System Switching), each in (0, +∞).
  double mass_scale = 1.0;
  double inertia_scale = 1.0;
  /// True thrust / commanded thrust of each rotor, each in (0, 2].
  Eigen::Vector4d efficiency = Eigen::Vector4d::Ones();
  /// A constant motion-capture calibration error [m] in {W}: the FSM's guards and the unit's
  /// controller see r + bias (a fault to inject; zero for a healthy system).
  Eigen::Vector3d position_bias_m = Eigen::Vector3d::Zero();
  /// Initial CoG position in {W} [m] and yaw of the unit's {C} frame [rad]; the unit starts at rest
  /// with {C} level, hovering.
  Eigen::Vector3d start_position_m = Eigen::Vector3d(0.0, 0.0, 1.0);
  double start_yaw_rad = 0.0;
};

/// A deterministic push on one unit: a forced gust for tests and falsification.
struct GustImpulse {
  double time_s = 0.0;                                ///< start [s], ≥ 0
  double duration_s = 0.1;                            ///< > 0 [s]
  bool on_male = true;                                ///< which unit is pushed (false: the female)
  Eigen::Vector3d force_n = Eigen::Vector3d::Zero();  ///< in {W} [N]; added to the random gust
};

/// What an operator or a test harness does at a time (the scenario's `inputs` list). The control
/// tick applies each one at its first tick at or after time_s, exactly as MissionInputs set between
/// simulation segments (mission.hpp), so a sequence found by a stateful test replays from a file.
enum class MissionCommand {
  kAssemble,       ///< start the assembly (separated → standby)
  kDisassemble,    ///< start the disassembly (assembled → to_unit)
  kAbort,          ///< abort from any non-terminal location
  kServoFault,     ///< the docking servos stop moving
  kServoRepaired,  ///< they move again
  kSensorDropout,  ///< the controllers get no new measurement for `ticks` control ticks
  kPush,           ///< a force `force_n` on one unit for `ticks` control ticks
};
/// The names of the commands: the scenario's `inputs` list and the mission's declared inputs.
inline constexpr std::pair<std::string_view, MissionCommand> kMissionCommandNames[] = {
    {"assemble", MissionCommand::kAssemble},
    {"disassemble", MissionCommand::kDisassemble},
    {"abort", MissionCommand::kAbort},
    {"servo_fault", MissionCommand::kServoFault},
    {"servo_repaired", MissionCommand::kServoRepaired},
    {"dropout", MissionCommand::kSensorDropout},
    {"push", MissionCommand::kPush},
};
inline constexpr std::string_view kMissionCommands =
    "assemble, disassemble, abort, servo_fault, servo_repaired, dropout, push";
/// The name of `command` in kMissionCommandNames.
[[nodiscard]] constexpr std::string_view to_string(MissionCommand command) {
  for (const auto& [name, c] : kMissionCommandNames) {
    if (c == command) return name;
  }
  return "abort";
}

struct TimedInput {
  double time_s = 0.0;  ///< ≥ 0 [s]
  MissionCommand command = MissionCommand::kAbort;
  long ticks = 0;                                     ///< kSensorDropout, kPush: ≥ 1
  bool on_male = true;                                ///< kPush: which unit
  Eigen::Vector3d force_n = Eigen::Vector3d::Zero();  ///< kPush: in {W} [N]
};

struct DisturbanceConfig {
  GustParameters gust;                ///< each unit's own Ornstein–Uhlenbeck gust (independent streams)
  SensorNoiseParameters noise;        ///< motion capture and IMU noise seen by the controllers (not the guards)
  InteractionParameters interaction;  ///< downwash between the separated units
  std::vector<GustImpulse> impulses;
};

/// The controllers and the switch between them (sec. Control, sec. System Switching).
struct ControllerConfig {
  /// Attitude loops and the assembled controller run at this period [s] (> 0).
  double control_period_s = 0.005;
  /// The units' position loops [s]: a whole multiple of control_period_s (40 Hz, FACTS).
  double position_period_s = 0.025;
  UnderActuatedGains unit{};
  FullyActuatedGains assembled{};
  /// equation:trans_lambda; `rate_per_cycle` is the paper's a per cycle of `transition_cycle_s`.
  ThrustTransitionOptions transition{};
  double transition_cycle_s = 0.025;  ///< the paper counts W(t) in 40 Hz cycles [s] (> 0)
  /// The transition locations are left once W reaches this weight, in (0, 1) (0.99 after ≈ 2.75 s).
  double transition_settle_weight = 0.99;
  CarryOverPolicy carry_over{};
};

/// The docking mechanism (sec. Docking Mechanism): a drogue on the female, a probe with pegs on the male.
///
/// Geometry along the female's {C} x axis: the male's CoG sits at docked_distance (tolerances) when
/// seated. The probe enters the drogue when the gap x − docked_distance is below drogue_depth_m; the
/// drogue's cone guides a lateral error ρ = ‖(y, z)‖ ≤ capture_radius_m towards the axis; a probe
/// that arrives with ρ > capture_radius_m hits the drogue's rim or the airframe: a snag.
struct MechanismConfig {
  double drogue_radius_m = 0.05;             ///< outer radius of the drogue [m] (> capture radius)
  double capture_radius_m = 0.025;           ///< lateral error the cone absorbs [m] (FACTS: ±2.5 cm)
  double drogue_depth_m = 0.03;              ///< axial length of the cone [m] (> 0)
  double guidance_stiffness_n_per_m = 40.0;  ///< lateral force per metre of ρ inside the cone (> 0)
  double guidance_damping_n_s_per_m = 4.0;   ///< ≥ 0
  double magnet_force_n = 3.0;               ///< axial pull of the switched-on magnet at contact [N] (> 0)
  double magnet_range_m = 0.01;              ///< the pull fades to zero at this gap [m] (> 0)
  /// Contact stiffness once seated (gap < 0) (> 0): the magnet presses the probe
  /// magnet_force / stiffness = 1 mm into the seat, well inside #2's ±5 mm.
  double seat_stiffness_n_per_m = 3000.0;
  double seat_damping_n_s_per_m = 60.0;  ///< ≥ 0
  double magnet_time_s = 0.3;            ///< servo turning the magnet on or off [s] (> 0)
  double pegs_time_s = 0.5;              ///< slider-crank inserting or retracting the pegs [s] (> 0)
};

/// What the operator asks for and how the planner moves the male.
struct TimelineConfig {
  double assemble_at_s = 3.0;         ///< separated flight → Standby at this time [s] (≥ 0)
  double approach_speed_mps = 0.05;   ///< the male's target closes in at this speed [m/s] (> 0)
  double hold_s = 8.0;                ///< time in Assembled before disassembly starts [s] (≥ 0)
  double separation_speed_mps = 0.1;  ///< the male backs off at this speed after undocking [m/s] (> 0)
  /// Separation ends (the mission is complete) when the units are this far apart [m]
  /// (> docked distance, ≤ standby distance).
  double separation_distance_m = 0.55;
};

/// Hazards and timeouts that lead to Abort (no failure needs a hand on the kill switch).
struct SafetyConfig {
  double floor_m = 0.3;              ///< any CoG below this altitude [m]
  double ceiling_m = 2.5;            ///< any CoG above this altitude [m] (> floor)
  double max_tilt_rad = 1.0;         ///< tilt of a {C} frame (of the pair's {CoG} when docked) (FACTS), in (0, π/2)
  double min_separation_m = 0.30;    ///< the separated units' CoGs closer than this: collision [m] (< docked distance)
  double standby_timeout_s = 20.0;   ///< in Standby (> 0)
  double approach_timeout_s = 30.0;  ///< in Approach (> 0)
  double docking_timeout_s = 3.0;    ///< in Docking (> pegs and magnet time)
  double assembly_timeout_s = 60.0;  ///< from the assemble command to capture, over all retries (> 0)
  double separation_timeout_s = 15.0;  ///< in Separation (> 0)
  double abort_descent_mps = 0.3;      ///< controlled descent in Abort [m/s] (> 0)
  double abort_altitude_m = 0.5;       ///< descend to and hold this altitude [m] (> floor)
  double abort_retreat_m = 0.8;        ///< the male backs off to this distance in Abort [m] (> 0)
};

/// One mission scenario.
struct MissionConfig {
  std::string name = "default";
  std::uint64_t seed = 1;
  UnitConfig female;
  UnitConfig male;
  double motor_time_constant_s = 0.05;  ///< first-order rotor lag [s] (> 0)
  double max_thrust_n = 7.0;            ///< λ_max of every rotor [N] (table:op_param) (> 0)
  ControllerConfig controllers;
  DisturbanceConfig disturbances;
  /// #1 and #2 (table:hash_cond, d_st = 0.6 m, docked distance 0.40 m); #2 ⇒ #1 must hold.
  DockingTolerances tolerances = DockingTolerances::paper();
  MechanismConfig mechanism;
  TimelineConfig timeline;
  SafetyConfig safety;
  /// Operator commands and faults at given times, applied in time order.
  std::vector<TimedInput> inputs;

  // Simulation.
  GuardSemantics semantics = GuardSemantics::kContinuous;
  /// > 0 [s]. Longer than the assemble command plus the assembly timeout plus the hold, the two
  /// transitions and the separation timeout, so that a slow mission ends in complete or abort, not
  /// by the clock (a finished one stops terminal_dwell_s after reaching its end).
  double end_time_s = 120.0;
  double terminal_dwell_s = 2.0;  ///< keep simulating this long after Complete or Abort [s] (≥ 0)
  double output_period_s = 0.01;  ///< trace sample period [s] (> 0)
  /// The integrator. The 200 Hz controller changes the right-hand side every 5 ms: a multistep
  /// method restarts at order 1 at every tick, a one-step method keeps its step size. ARKODE's
  /// Dormand–Prince 5(4) is about 4× faster than CVODE's fixed-point Adams here, and closer to a
  /// BDF reference at rtol 1e-10 (docs/performance.md).
  Integrator integrator = Integrator::kErkDormandPrince;
  double relative_tolerance = 1e-6;
  double absolute_tolerance = 1e-8;

  /// The paper's robot and protocol (table:hash_cond), with a documented model error: female
  /// 3 % heavy, male 2 % light, inertia 5 % high, rotor efficiencies 0.96–1.02, gusts and noise on.
  [[nodiscard]] static MissionConfig paper_default();

  /// Checks every range stated above.
  /// @throws std::invalid_argument naming the field (as its scenario key, e.g.
  ///         "units.male.mass_scale") and the expected range.
  void validate() const;
};

}  // namespace trady
