#pragma once
// The TRADY assembly/disassembly mission as one hybrid automaton (sec. Motion Strategy, sec. System
// Switching): the paper's FSM (Standby → Approach → Assembly → Transition → Hovering and back, with
// the back-edges on ¬#1 and ¬#2), extended by separated flight before and after, an explicit capture
// and release of the docking mechanism, and Abort locations reached by hazards and timeouts.
//
// Locations and their continuous modes:
//   separate layout (two free units, 40 states): separated, standby, approach, docking, separation,
//     complete (terminal), abort (terminal)
//   docked layout (one rigid pair, 27 states): to_assembled, assembled, to_unit, undocking,
//     abort_docked (terminal)
// The controllers run as one periodic time event; which controller runs follows the location:
// the units' under-actuated controllers in the separate layout and in to_unit / undocking (the paper
// switches first, then releases), the two copies of the fully-actuated controller in to_assembled,
// assembled and abort_docked. A change of controller happens at the first control tick after the
// jump, with the integral carry-over and the thrust transition (equation:trans_lambda).

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "trady/automata/execution_context.hpp"
#include "trady/automata/hybrid_automaton.hpp"
#include "trady/automata/simulation_options.hpp"
#include "trady/automata/state_layout.hpp"
#include "trady/automata/trace.hpp"
#include "trady/dynamics/assembly.hpp"
#include "trady/dynamics/newton_euler.hpp"
#include "trady/guards/relative_pose.hpp"
#include "trady/robot/mission_config.hpp"

namespace trady {

/// Offsets into the mission automaton's vectors, for the mission's own files (flows, resets, the
/// controllers' tick, its reports). Everything else addresses the state by name through the
/// layouts (mission_separate_layout() and the others below), which a test checks against these.
struct MissionLayout {
  // Separate layout: [female 13 | male 13 | actual thrusts 8 | location clock | assembly clock].
  static constexpr int kFemale = 0;
  static constexpr int kMale = 13;
  static constexpr int kSeparateThrusts = 26;
  static constexpr int kSeparateClock = 34;
  static constexpr int kSeparateAssemblyClock = 35;
  static constexpr int kSeparateSize = 36;
  // Docked layout: [pair 13 | actual thrusts 8 | location clock | assembly clock].
  static constexpr int kPair = 0;
  static constexpr int kDockedThrusts = 13;
  static constexpr int kDockedClock = 21;
  static constexpr int kDockedAssemblyClock = 22;
  static constexpr int kDockedSize = 23;
  // Discrete variables: held rotor commands (after saturation), the desired thrusts before
  // saturation, each unit's gust force in {W}, the transition weight W of each unit, the
  // mechanism's commanded state (1 engaged, 0 released), and the requests (0 or 1) the control
  // tick sets from MissionInputs: operator assemble, disassemble, abort, and a docking-servo fault.
  static constexpr int kCommands = 0;
  static constexpr int kDesired = 8;
  static constexpr int kGustFemale = 16;
  static constexpr int kGustMale = 19;
  static constexpr int kWeightFemale = 22;
  static constexpr int kWeightMale = 23;
  static constexpr int kMagnet = 24;
  static constexpr int kPegs = 25;
  static constexpr int kRequests = 26;  ///< the MissionInput requests (kMissionInputCount)
  static constexpr int kDiscreteSize = 30;
  static constexpr int kRotors = 8;
};

/// The requests, in layout order (offsets from MissionLayout::kRequests in the discrete variables).
enum class MissionInput { kAssemble = 0, kDisassemble = 1, kAbort = 2, kServoFault = 3 };
inline constexpr int kMissionInputCount = 4;

/// A unit's (or the pair's) rigid-body state: position_m, velocity_mps (in {W}), attitude
/// (quaternion w, x, y, z: body to world), angular_velocity_radps (in the body frame).
StateLayout mission_body_layout();
/// The separate layout: female.*, male.* (mission_body_layout()), rotor_thrust_n[8] (actual
/// thrusts, female's 0–3, male's 4–7), location_clock_s, assembly_clock_s.
StateLayout mission_separate_layout();
/// The docked layout: pair.*, rotor_thrust_n[8], location_clock_s, assembly_clock_s.
StateLayout mission_docked_layout();
/// The discrete variables: rotor_command_n[8], desired_thrust_n[8], female.gust_force_n,
/// male.gust_force_n, female.transition_weight, male.transition_weight, magnet_engaged,
/// pegs_engaged, request.assemble, request.disassemble, request.abort, servo_fault.
StateLayout mission_discrete_layout();

/// The mission's time events, both at the control period and in this order at each instant: the
/// robot's control tick (measurement, inputs, controllers, rotor commands) and the plant's
/// disturbance tick (gusts and pushes).
inline constexpr const char* kMissionControlEvent = "control";
inline constexpr const char* kMissionDisturbanceEvent = "disturbance";

/// Location names, in declaration order.
namespace mission_location {
inline constexpr const char* kSeparated = "separated";
inline constexpr const char* kStandby = "standby";
inline constexpr const char* kApproach = "approach";
inline constexpr const char* kDocking = "docking";
inline constexpr const char* kToAssembled = "to_assembled";
inline constexpr const char* kAssembled = "assembled";
inline constexpr const char* kToUnit = "to_unit";
inline constexpr const char* kUndocking = "undocking";
inline constexpr const char* kSeparation = "separation";
inline constexpr const char* kComplete = "complete";
inline constexpr const char* kAbort = "abort";
inline constexpr const char* kAbortDocked = "abort_docked";
}  // namespace mission_location

/// The models a mission derives from its configuration: the plant (truth) and what the
/// controllers believe (nominal).
struct MissionModels {
  UnitModel female_truth = UnitModel::trady_unit();
  UnitModel male_truth = UnitModel::trady_unit();
  AssembledModel pair_truth = assemble(female_truth, male_truth);    ///< true units, docked distance
  AssembledModel pair_nominal = assemble(female_truth, male_truth);  ///< the controllers' units
  RigidBodyParameters female_body;
  RigidBodyParameters male_body;
  RigidBodyParameters pair_body;
  /// Each unit's CoG frame in the true pair's CoG frame (for capture and release).
  Eigen::Isometry3d female_in_pair = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d male_in_pair = Eigen::Isometry3d::Identity();
  /// R_C of each unit's nominal under-actuated model: {C} attitude R_WC = R_WB R_Cᵀ.
  Eigen::Matrix3d female_rotation_c = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d male_rotation_c = Eigen::Matrix3d::Identity();

  /// @throws std::invalid_argument from MissionConfig::validate() or the model builders.
  static MissionModels from(const MissionConfig& config);
};

/// The poses the FSM reads: each unit's {C} frame as motion capture reports it (true pose plus the
/// configured calibration bias), from a state of either layout.
struct UnitFrames {
  FramePose female;
  FramePose male;
};
UnitFrames measured_frames(const MissionConfig& config, const MissionModels& models, bool docked, ConstStateRef x);
/// The true {C} frames (no bias).
UnitFrames true_frames(const MissionModels& models, bool docked, ConstStateRef x);
/// The true 13-states of both units, from a state of either layout (docked: the rigid parts).
std::pair<RigidBodyStateVector, RigidBodyStateVector> unit_states(const MissionModels& models, bool docked,
                                                                  ConstStateRef x);

/// A change of controller (docking: unit → assembled; undocking: assembled → unit).
struct SwitchRecord {
  double time_s = 0.0;  ///< the control tick at which the new controller took over [s]
  bool to_assembled = true;
  double total_before_n = 0.0;       ///< Σλ of the last commands before the switch (S_unit or S_assem) [N]
  double total_new_raw_n = 0.0;      ///< Σλ the new controller asked for at its first tick [N]
  double total_new_applied_n = 0.0;  ///< Σλ after the transition scaling, before saturation [N]
  /// Each unit's position integral term Ki∫e (female, male) [m/s²] in {W}: exported by the old
  /// controller just before the switch, and held by the new one just after the carry-over.
  std::array<Eigen::Vector3d, 2> position_integral_before_mps2{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  std::array<Eigen::Vector3d, 2> position_integral_after_mps2{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
};

/// What the controllers logged during a run (kept in the run's abstract state).
struct MissionLog {
  std::vector<SwitchRecord> switches;
  double peak_desired_thrust_n = 0.0;  ///< largest desired rotor thrust before saturation [N]
  double peak_desired_time_s = 0.0;
  long saturated_ticks = 0;  ///< control ticks with at least one rotor command clipped
  long control_ticks = 0;
};

/// What a test harness or an operator can do to a running mission between two simulation
/// segments (`Simulator::run(context)` with a later end time). The control tick reads these at its
/// next tick: the operator commands become requests in the discrete variables that urgent edges
/// consume (so they take effect at the tick, in both guard semantics); the rest acts on the
/// controllers.
struct MissionInputs {
  bool assemble = false;     ///< start the assembly now (separated → standby), besides the timeline
  bool disassemble = false;  ///< start the disassembly now (assembled → to_unit), besides the timeline
  bool abort = false;        ///< abort from any non-terminal location
  /// The docking servos do not move while set: no capture in docking, no release in undocking (each
  /// then ends by its timeout).
  bool servo_fault = false;
  /// For this many control ticks the controllers get no new measurement and hold the last one (the
  /// FSM's guards keep reading motion capture).
  long sensor_dropout_ticks = 0;
  /// A force on one unit for this many control ticks [N] in {W}, added to its gust.
  long push_ticks = 0;
  bool push_on_male = true;
  Eigen::Vector3d push_n = Eigen::Vector3d::Zero();

  /// Applies a scenario input (MissionConfig::inputs) as if set between segments.
  void apply(const TimedInput& input);
};

/// The mission automaton.
/// @throws std::invalid_argument from MissionConfig::validate().
HybridAutomaton make_mission(const MissionConfig& config);
/// Its description before validation (to instrument or extend it, e.g. for profiling).
AutomatonSpec mission_spec(const MissionConfig& config);

/// The inputs of a run that uses `make_mission`'s abstract state (modify them between segments).
/// @throws std::bad_any_cast if the context was not made from a mission automaton.
MissionInputs& mission_inputs(ExecutionContext& context);

/// The controllers' log of a run that used `make_mission`'s abstract state.
/// @throws std::bad_any_cast if the context was not made from a mission automaton.
const MissionLog& mission_log(const ExecutionContext& context);

/// Simulator settings from the configuration (tolerances, semantics at the 40 Hz position period,
/// trace period, end time, terminal dwell).
SimulationOptions mission_simulation_options(const MissionConfig& config);
/// The scenario's `inputs` as a timeline of the mission's declared inputs (stable-sorted by time):
/// what run_mission, the simulated plant and the executor apply.
InputTimeline mission_input_timeline(const MissionConfig& config);

/// One finished run with everything needed to report on it.
struct MissionRun {
  MissionConfig config;
  std::shared_ptr<const HybridAutomaton> automaton;
  SimulationResult result;
  MissionLog log;
  double wall_time_s = 0.0;
};

/// Builds, runs (seeded with config.seed) and collects a mission. `progress` (optional) is called
/// from the control tick about once per simulated second with the time and the location name;
/// `stop_requested` (optional) as SimulationOptions::stop_requested (status kInterrupted).
MissionRun run_mission(const MissionConfig& config,
                       const std::function<void(double time_s, const std::string& location)>& progress = {},
                       std::function<bool()> stop_requested = {});

}  // namespace trady
