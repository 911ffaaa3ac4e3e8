#include "trady/robot/mission.hpp"

#include <algorithm>
#include <any>
#include <chrono>
#include <cmath>
#include <numbers>
#include <optional>
#include <span>
#include <stdexcept>

#include "trady/automata/builder.hpp"
#include "trady/automata/simulator.hpp"
#include "trady/controllers/attitude.hpp"
#include "trady/controllers/dynamics_models.hpp"
#include "trady/dynamics/docking_mechanism.hpp"
#include "trady/dynamics/motor_model.hpp"
#include "trady/dynamics/rigid_coupling.hpp"
#include "trady/guards/docking_guards.hpp"
#include "trady/robot/flight_control_law.hpp"
#include "trady/robot/flight_loop.hpp"

namespace trady {
namespace {

using L = MissionLayout;

int request_index(MissionInput input) { return L::kRequests + static_cast<int>(input); }
namespace loc = mission_location;

// Priorities: hazards and timeouts first, then the paper's back-edges, then the forward edges.
constexpr int kHazardPriority = 30;
constexpr int kBackPriority = 20;
constexpr int kForwardPriority = 10;

UnitModel perturbed(const UnitConfig& unit) {
  UnitModel truth = unit.model;
  truth.body.mass_kg *= unit.mass_scale;
  truth.body.inertia_kgm2 *= unit.mass_scale * unit.inertia_scale;
  return truth;
}

Eigen::Isometry3d cog_frame_in_pair(const Eigen::Isometry3d& body_frame_in_pair, const UnitModel& unit) {
  return body_frame_in_pair * Eigen::Translation3d(unit.body.center_of_mass_m);
}

Eigen::Matrix3d yaw_rotation(double yaw_rad) { return Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).matrix(); }

FramePose c_frame(const Eigen::Ref<const Eigen::VectorXd>& body, const Eigen::Matrix3d& rotation_c,
                  const Eigen::Vector3d& bias_m) {
  FramePose pose;
  pose.position_m = body.segment<3>(RigidBodyState::kPosition) + bias_m;
  const Eigen::Matrix3d r_wc = attitude(body).normalized().toRotationMatrix() * rotation_c.transpose();
  pose.orientation = Eigen::Quaterniond(r_wc).normalized();
  return pose;
}

double yaw_of(const Eigen::Matrix3d& r) { return std::atan2(r(1, 0), r(0, 0)); }

bool is_docked_location(const std::string& name) {
  return name == loc::kToAssembled || name == loc::kAssembled || name == loc::kToUnit || name == loc::kUndocking ||
         name == loc::kAbortDocked;
}

bool uses_assembled_controller(const std::string& name) {
  return name == loc::kToAssembled || name == loc::kAssembled || name == loc::kAbortDocked;
}

// Everything a run's controllers remember (the run's abstract state).
struct MissionMemory {
  std::shared_ptr<UnderActuatedController> female;
  std::shared_ptr<UnderActuatedController> male;
  std::shared_ptr<FullyActuatedController> female_copy;  // the assembled controller, female's rotors
  std::shared_ptr<FullyActuatedController> male_copy;
  std::shared_ptr<ThrustTransition> female_transition;
  std::shared_ptr<ThrustTransition> male_transition;
  std::shared_ptr<GustProcess> female_gust;
  std::shared_ptr<GustProcess> male_gust;
  bool started = false;
  bool assembled_mode = false;
  long ticks = 0;
  long last_location = -1;
  double approach_distance_m = 0.0;
  double separation_distance_m = 0.0;
  double abort_start_s = 0.0;
  Eigen::Vector3d abort_female_start = Eigen::Vector3d::Zero();
  double next_progress_s = 0.0;
  std::function<void(double, const std::string&)> progress;
  MissionInputs inputs;
  bool gusts_started = false;
  RigidBodyStateVector last_female_measurement = RigidBodyStateVector::Zero();
  RigidBodyStateVector last_male_measurement = RigidBodyStateVector::Zero();
  MissionLog log;

  MissionMemory clone_fresh() const {
    MissionMemory m = *this;
    m.female = std::make_shared<UnderActuatedController>(*female);
    m.male = std::make_shared<UnderActuatedController>(*male);
    m.female_copy = std::make_shared<FullyActuatedController>(*female_copy);
    m.male_copy = std::make_shared<FullyActuatedController>(*male_copy);
    m.female_transition = std::make_shared<ThrustTransition>(*female_transition);
    m.male_transition = std::make_shared<ThrustTransition>(*male_transition);
    m.female_gust = std::make_shared<GustProcess>(*female_gust);
    m.male_gust = std::make_shared<GustProcess>(*male_gust);
    return m;
  }
};

// The immutable data every callback of one automaton shares.
struct MissionModel {
  MissionConfig config;
  MissionModels models;
  MotorParameters motors;  // 8 rotors: female 0–3, male 4–7, with the true efficiencies
  MotorParameters female_motors;
  MotorParameters male_motors;
  RotorConfiguration female_rotors = RotorConfiguration::trady_unit();  // true, about each unit's CoG
  RotorConfiguration male_rotors = RotorConfiguration::trady_unit();
  DockingMechanismParameters mechanism;
  // Each unit's CoG frame in the pair as the controllers' model has it (nominal masses).
  Eigen::Isometry3d female_in_pair_nominal = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d male_in_pair_nominal = Eigen::Isometry3d::Identity();
  // Roll and pitch of each unit's {C} when the docked pair is level (nominal model): the units'
  // level attitude while docked under unit control (UnderActuatedTarget::level_roll_pitch_rad).
  Eigen::Vector2d female_docked_level_rad = Eigen::Vector2d::Zero();
  Eigen::Vector2d male_docked_level_rad = Eigen::Vector2d::Zero();
  double mechanism_time_s = 0.0;  // magnet and pegs both engaged
  double settle_time_s = 0.0;     // W reaches the settle weight
  std::vector<std::string> location_names;
};

Eigen::Vector3d impulse_force(const MissionConfig& c, double t, bool male) {
  Eigen::Vector3d f = Eigen::Vector3d::Zero();
  for (const GustImpulse& i : c.disturbances.impulses) {
    if (i.on_male == male && t >= i.time_s && t < i.time_s + i.duration_s) f += i.force_n;
  }
  return f;
}

// Smooth 0 → 1 over [0, 1] (C¹), 0 before, 1 after.
double smoothstep(double s) {
  if (s <= 0.0) return 0.0;
  if (s >= 1.0) return 1.0;
  return s * s * (3.0 - 2.0 * s);
}

enum class MagnetState { kOff, kEngaging };

// ẋ of the separate layout: two free units, their rotors, interaction and the mechanism.
void separate_flow(const MissionModel& m, MagnetState magnet, double t, ConstStateRef x, ConstStateRef d,
                   StateRef xdot) {
  const auto female = x.segment<RigidBodyState::kSize>(L::kFemale);
  const auto male = x.segment<RigidBodyState::kSize>(L::kMale);
  const auto thrusts = x.segment<L::kRotors>(L::kSeparateThrusts);
  Eigen::VectorXd delivered(L::kRotors);
  delivered_thrust(m.motors, thrusts, delivered);
  const Wrench wf = m.female_rotors.wrench(delivered.head<kUnitRotors>(), CounterTorque::kInclude);
  const Wrench wm = m.male_rotors.wrench(delivered.tail<kUnitRotors>(), CounterTorque::kInclude);
  const Eigen::Matrix3d rf = attitude(female).normalized().toRotationMatrix();
  const Eigen::Matrix3d rm = attitude(male).normalized().toRotationMatrix();
  const Eigen::Vector3d pf = female.segment<3>(RigidBodyState::kPosition);
  const Eigen::Vector3d pm = male.segment<3>(RigidBodyState::kPosition);

  Eigen::Vector3d on_female = d.segment<3>(L::kGustFemale) + impulse_force(m.config, t, false);
  Eigen::Vector3d on_male = d.segment<3>(L::kGustMale) + impulse_force(m.config, t, true);
  const InteractionParameters& ip = m.config.disturbances.interaction;
  if (ip.enabled) {
    on_male += interaction_force(ip, pm - pf);
    on_female += interaction_force(ip, pf - pm);
  }
  // The mechanism acts along the female's {C} frame (the drogue's axis is its x axis).
  const Eigen::Matrix3d r_wf = rf * m.models.female_rotation_c.transpose();
  const Eigen::Vector3d rel = r_wf.transpose() * (pm - pf);
  const Eigen::Vector3d rel_rate =
      r_wf.transpose() * (male.segment<3>(RigidBodyState::kVelocity) - female.segment<3>(RigidBodyState::kVelocity));
  Eigen::Vector3d mech = docking_mechanism_force(m.mechanism, rel, rel_rate, false);
  if (magnet == MagnetState::kEngaging) {
    // The magnet's flux builds up while its servo turns it (magnet_time_s); a faulty servo does not turn.
    const bool stuck = d[request_index(MissionInput::kServoFault)] > 0.5;
    const double engaged = stuck ? 0.0 : smoothstep(x[L::kSeparateClock] / m.config.mechanism.magnet_time_s);
    if (engaged > 0.0) mech += engaged * (docking_mechanism_force(m.mechanism, rel, rel_rate, true) - mech);
  }
  const Eigen::Vector3d mech_world = r_wf * mech;
  on_male += mech_world;
  on_female -= mech_world;

  rigid_body_derivative(m.models.female_body, female, wf.force_n + rf.transpose() * on_female, wf.torque_nm,
                        xdot.segment<RigidBodyState::kSize>(L::kFemale));
  rigid_body_derivative(m.models.male_body, male, wm.force_n + rm.transpose() * on_male, wm.torque_nm,
                        xdot.segment<RigidBodyState::kSize>(L::kMale));
  motor_thrust_derivative(m.motors, thrusts, d.segment<L::kRotors>(L::kCommands),
                          xdot.segment<L::kRotors>(L::kSeparateThrusts));
  xdot[L::kSeparateClock] = 1.0;
  xdot[L::kSeparateAssemblyClock] = 1.0;
}

// ẋ of the docked layout: one rigid pair with eight rotors.
void docked_flow(const MissionModel& m, double t, ConstStateRef x, ConstStateRef d, StateRef xdot) {
  const auto pair = x.segment<RigidBodyState::kSize>(L::kPair);
  const auto thrusts = x.segment<L::kRotors>(L::kDockedThrusts);
  Eigen::VectorXd delivered(L::kRotors);
  delivered_thrust(m.motors, thrusts, delivered);
  const Wrench w = m.models.pair_truth.rotors.wrench(delivered, CounterTorque::kInclude);
  const Eigen::Matrix3d r = attitude(pair).normalized().toRotationMatrix();
  const Eigen::Vector3d gust = d.segment<3>(L::kGustFemale) + d.segment<3>(L::kGustMale) +
                               impulse_force(m.config, t, false) + impulse_force(m.config, t, true);
  rigid_body_derivative(m.models.pair_body, pair, w.force_n + r.transpose() * gust, w.torque_nm,
                        xdot.segment<RigidBodyState::kSize>(L::kPair));
  motor_thrust_derivative(m.motors, thrusts, d.segment<L::kRotors>(L::kCommands),
                          xdot.segment<L::kRotors>(L::kDockedThrusts));
  xdot[L::kDockedClock] = 1.0;
  xdot[L::kDockedAssemblyClock] = 1.0;
}

// A body state with a usable attitude: the validator probes resets with the zero state, whose
// quaternion is zero; flows never produce one.
RigidBodyStateVector usable(const Eigen::Ref<const Eigen::VectorXd>& body) {
  RigidBodyStateVector b = body;
  if (attitude(b).norm() < 1e-12) set_attitude(b, Eigen::Quaterniond::Identity());
  return b;
}

int clock_index(bool docked) { return docked ? L::kDockedClock : L::kSeparateClock; }
int assembly_clock_index(bool docked) { return docked ? L::kDockedAssemblyClock : L::kSeparateAssemblyClock; }

// --- the control tick ------------------------------------------------------------------------

struct UnitTargets {
  FlightTarget female;
  FlightTarget male;
};

// The motion planner: what each unit is asked to reach in the current location.
UnitTargets plan(const MissionModel& m, MissionMemory& memory, const std::string& name, double t, bool entered,
                 const EstimatedState& female_estimate) {
  const MissionConfig& c = m.config;
  const double d_st = c.tolerances.alignment.target_position_m.x();
  const double d_dock = c.tolerances.docking.target_position_m.x();
  const double dt = c.controllers.control_period_s;
  UnitTargets targets;
  targets.female.position_m = c.female.start_position_m;
  targets.female.yaw_rad = c.female.start_yaw_rad;
  targets.male.position_m = c.male.start_position_m;
  targets.male.yaw_rad = c.male.start_yaw_rad;

  // The male's targets relative to the female as motion capture reports her (equation:standby).
  const double female_yaw =
      yaw_of(female_estimate.attitude.toRotationMatrix() * m.models.female_rotation_c.transpose());
  auto relative_to_female = [&](double distance_m) {
    FlightTarget target;
    target.position_m = female_estimate.position_m + yaw_rotation(female_yaw) * Eigen::Vector3d(distance_m, 0.0, 0.0);
    target.yaw_rad = female_yaw + std::numbers::pi;
    return target;
  };

  if (name == loc::kSeparated) return targets;
  if (name == loc::kStandby) {
    memory.approach_distance_m = d_st;
    targets.male = relative_to_female(d_st);
  } else if (name == loc::kApproach) {
    memory.approach_distance_m = std::max(d_dock, memory.approach_distance_m - c.timeline.approach_speed_mps * dt);
    targets.male = relative_to_female(memory.approach_distance_m);
  } else if (name == loc::kDocking || name == loc::kToUnit || name == loc::kUndocking) {
    targets.male = relative_to_female(d_dock);
    memory.separation_distance_m = d_dock;
  } else if (name == loc::kSeparation || name == loc::kComplete) {
    memory.separation_distance_m = std::min(d_st, memory.separation_distance_m + c.timeline.separation_speed_mps * dt);
    targets.male = relative_to_female(memory.separation_distance_m);
  } else if (name == loc::kAbort) {
    if (entered) {
      memory.abort_start_s = t;
      memory.abort_female_start = female_estimate.position_m;
      memory.approach_distance_m = std::max(memory.approach_distance_m, d_dock);
    }
    // Back off to the retreat distance, then both descend to the abort altitude.
    memory.approach_distance_m = std::min(c.safety.abort_retreat_m, memory.approach_distance_m + 0.2 * dt);
    targets.female.position_m = memory.abort_female_start;
    targets.male = relative_to_female(memory.approach_distance_m);
    const double z = std::max(c.safety.abort_altitude_m,
                              memory.abort_female_start.z() - c.safety.abort_descent_mps * (t - memory.abort_start_s));
    targets.female.position_m.z() = z;
    targets.male.position_m.z() = z;
  }
  return targets;
}

// The pair's target: the female's hover target carried to the pair's CoG (nominal model).
FullyActuatedTarget pair_target(const MissionModel& m, MissionMemory& memory, const std::string& name, double t,
                                bool entered, const EstimatedState& pair_estimate) {
  const MissionConfig& c = m.config;
  const Eigen::Isometry3d female_in_pair = cog_frame_in_pair(m.models.pair_nominal.female_pose, c.female.model);
  const Eigen::Vector3d pair_in_female = female_in_pair.inverse().translation();
  FullyActuatedTarget target;
  target.position_m = c.female.start_position_m + yaw_rotation(c.female.start_yaw_rad) * pair_in_female;
  target.position_m.z() = c.female.start_position_m.z();
  target.roll_pitch_yaw_rad = Eigen::Vector3d(0.0, 0.0, c.female.start_yaw_rad);
  if (name == loc::kAbortDocked) {
    if (entered) {
      memory.abort_start_s = t;
      memory.abort_female_start = pair_estimate.position_m;
    }
    target.position_m = memory.abort_female_start;
    target.position_m.z() =
        std::max(c.safety.abort_altitude_m,
                 memory.abort_female_start.z() - c.safety.abort_descent_mps * (t - memory.abort_start_s));
  }
  return target;
}

void control_tick(const MissionModel& m, Tick& tick) {
  auto& memory = std::any_cast<MissionMemory&>(tick.abstract_state);
  const MissionConfig& c = m.config;
  const std::string& name = m.location_names[tick.location];
  const bool docked = is_docked_location(name);
  const bool entered = memory.last_location != static_cast<long>(tick.location);
  memory.last_location = static_cast<long>(tick.location);
  ++memory.log.control_ticks;

  // Motion capture and IMU of each unit: one draw each per tick, in every location, so the random
  // stream does not depend on when the jumps happen.
  auto [female_true, male_true] = unit_states(m.models, docked, tick.state);
  RigidBodyStateVector female_meas = corrupt_measurement(c.disturbances.noise, female_true, tick.random);
  RigidBodyStateVector male_meas = corrupt_measurement(c.disturbances.noise, male_true, tick.random);
  female_meas.segment<3>(RigidBodyState::kPosition) += c.female.position_bias_m;
  male_meas.segment<3>(RigidBodyState::kPosition) += c.male.position_bias_m;
  // Inputs: a sensor dropout holds the last measurements; operator commands and a servo fault
  // become requests in the discrete variables, consumed by urgent edges after this tick.
  MissionInputs& inputs = memory.inputs;
  // The declared inputs of the run's timeline (the scenario's `inputs`) have set their requests at
  // their own instants, before this tick; pushes are the disturbance tick's.
  if (inputs.sensor_dropout_ticks > 0 && memory.started) {
    --inputs.sensor_dropout_ticks;
    female_meas = memory.last_female_measurement;
    male_meas = memory.last_male_measurement;
  }
  memory.last_female_measurement = female_meas;
  memory.last_male_measurement = male_meas;
  auto latch = [&](MissionInput input, bool& request) {
    if (request) tick.discrete[request_index(input)] = 1.0;
    request = false;
  };
  latch(MissionInput::kAssemble, inputs.assemble);
  latch(MissionInput::kDisassemble, inputs.disassemble);
  latch(MissionInput::kAbort, inputs.abort);
  tick.discrete[request_index(MissionInput::kServoFault)] = inputs.servo_fault ? 1.0 : 0.0;
  const EstimatedState female_est = estimated_state(female_meas);
  const EstimatedState male_est = estimated_state(male_meas);

  if (!memory.started) {
    memory.started = true;
    memory.next_progress_s = tick.time_s;
  }
  if (memory.progress && tick.time_s >= memory.next_progress_s) {
    memory.progress(tick.time_s, name);
    memory.next_progress_s += 1.0;
  }

  auto commands = tick.discrete.segment<L::kRotors>(L::kCommands);
  const double before_female = commands.head<kUnitRotors>().sum();
  const double before_male = commands.tail<kUnitRotors>().sum();

  // The switching section: a change of controller, with integral carry-over (sec. System Switching).
  const bool want_assembled = uses_assembled_controller(name);
  bool switched = false;
  SwitchRecord record;
  if (want_assembled != memory.assembled_mode) {
    switched = true;
    auto integrals = [&](bool assembled) {
      return assembled ? std::array{memory.female_copy->export_integrals().position_accel_mps2,
                                    memory.male_copy->export_integrals().position_accel_mps2}
                       : std::array{memory.female->export_integrals().position_accel_mps2,
                                    memory.male->export_integrals().position_accel_mps2};
    };
    record.position_integral_before_mps2 = integrals(memory.assembled_mode);
    const Eigen::Matrix3d female_rot = m.models.female_in_pair.rotation();
    const Eigen::Matrix3d male_rot = m.models.male_in_pair.rotation();
    const Eigen::Vector3d unit_ki = c.controllers.unit.position.ki;
    const Eigen::Vector3d assembled_ki = c.controllers.assembled.position.ki;
    if (want_assembled) {
      memory.female_copy->reset();
      memory.male_copy->reset();
      memory.female_copy->import_integrals(
          carry_over(memory.female->export_integrals(), c.controllers.carry_over, female_rot, assembled_ki));
      memory.male_copy->import_integrals(
          carry_over(memory.male->export_integrals(), c.controllers.carry_over, male_rot, assembled_ki));
    } else {
      const ControllerIntegrals f =
          carry_over(memory.female_copy->export_integrals(), c.controllers.carry_over, female_rot.transpose(), unit_ki);
      const ControllerIntegrals mm =
          carry_over(memory.male_copy->export_integrals(), c.controllers.carry_over, male_rot.transpose(), unit_ki);
      memory.female->reset();
      memory.male->reset();
      memory.female->import_integrals(f);
      memory.male->import_integrals(mm);
      memory.ticks = 0;  // the position loops restart on this tick
    }
    memory.female_transition->start(before_female);
    memory.male_transition->start(before_male);
    memory.assembled_mode = want_assembled;
    record.position_integral_after_mps2 = integrals(memory.assembled_mode);
  }

  Eigen::Matrix<double, L::kRotors, 1> desired;
  if (memory.assembled_mode) {
    // Each unit estimates the pair from its own sensors (the units do not talk to each other).
    const RigidBodyStateVector pair_from_female = body_state_from_part(female_meas, m.female_in_pair_nominal);
    const RigidBodyStateVector pair_from_male = body_state_from_part(male_meas, m.male_in_pair_nominal);
    const EstimatedState pf = estimated_state(pair_from_female);
    const EstimatedState pm = estimated_state(pair_from_male);
    const FullyActuatedTarget target = pair_target(m, memory, name, tick.time_s, entered, pf);
    desired.head<kUnitRotors>() = memory.female_copy->update(pf, target).unclipped_thrusts_n;
    desired.tail<kUnitRotors>() = memory.male_copy->update(pm, target).unclipped_thrusts_n;
  } else {
    const UnitTargets targets = plan(m, memory, name, tick.time_s, entered, female_est);
    const bool position_tick =
        memory.ticks % std::lround(c.controllers.position_period_s / c.controllers.control_period_s) == 0;
    ++memory.ticks;
    const bool docked = is_docked_location(name);
    auto unit = [&](UnderActuatedController& controller, const EstimatedState& est, const FlightTarget& t,
                    const Eigen::Vector2d& docked_level_rad) {
      if (position_tick) {
        const Eigen::Vector2d level = docked ? docked_level_rad : Eigen::Vector2d::Zero();
        (void)controller.update_position(est, UnderActuatedTarget{t.position_m, t.velocity_mps, t.yaw_rad, level});
      }
      return controller.update_attitude(est).unclipped_thrusts_n;
    };
    desired.head<kUnitRotors>() = unit(*memory.female, female_est, targets.female, m.female_docked_level_rad);
    desired.tail<kUnitRotors>() = unit(*memory.male, male_est, targets.male, m.male_docked_level_rad);
  }

  // The thrust transition outside the controllers (equation:trans_lambda), each unit on its own rotors.
  tick.discrete[L::kWeightFemale] =
      memory.female_transition->active() ? memory.female_transition->current_weight() : 1.0;
  tick.discrete[L::kWeightMale] = memory.male_transition->active() ? memory.male_transition->current_weight() : 1.0;
  const double raw_total = desired.sum();
  desired.head<kUnitRotors>() = memory.female_transition->apply(desired.head<kUnitRotors>());
  desired.tail<kUnitRotors>() = memory.male_transition->apply(desired.tail<kUnitRotors>());
  if (switched) {
    record.time_s = tick.time_s;
    record.to_assembled = memory.assembled_mode;
    record.total_before_n = before_female + before_male;
    record.total_new_raw_n = raw_total;
    record.total_new_applied_n = desired.sum();
    memory.log.switches.push_back(record);
  }

  tick.discrete.segment<L::kRotors>(L::kDesired) = desired;
  bool clipped = false;
  for (int i = 0; i < L::kRotors; ++i) {
    commands[i] = std::clamp(desired[i], 0.0, c.max_thrust_n);
    clipped = clipped || commands[i] != desired[i];
    if (desired[i] > memory.log.peak_desired_thrust_n) {
      memory.log.peak_desired_thrust_n = desired[i];
      memory.log.peak_desired_time_s = tick.time_s;
    }
  }
  if (clipped) ++memory.log.saturated_ticks;
}

// The disturbance tick, right after the control tick at the same instants (declared after it, so
// the run's random stream draws the measurement noise first, then the gusts): each unit's gust and
// the scenario's pushes, held as discrete variables the flows read. It belongs to the plant, not to
// the robot: the HAL's simulated plant runs it without the control tick.
void disturbance_tick(const MissionModel& m, Tick& tick) {
  auto& memory = std::any_cast<MissionMemory&>(tick.abstract_state);
  const MissionConfig& c = m.config;
  MissionInputs& inputs = memory.inputs;
  if (!memory.gusts_started) {
    memory.female_gust->reset(tick.random);
    memory.male_gust->reset(tick.random);
    memory.gusts_started = true;
  } else {
    memory.female_gust->step(c.controllers.control_period_s, tick.random);
    memory.male_gust->step(c.controllers.control_period_s, tick.random);
  }
  tick.discrete.segment<3>(L::kGustFemale) = memory.female_gust->force_n();
  tick.discrete.segment<3>(L::kGustMale) = memory.male_gust->force_n();
  if (inputs.push_ticks > 0) {
    --inputs.push_ticks;
    tick.discrete.segment<3>(inputs.push_on_male ? L::kGustMale : L::kGustFemale) += inputs.push_n;
  }
}

// --- guards ----------------------------------------------------------------------------------

Predicate clock_at_least(bool docked, double threshold_s, const std::string& name) {
  return Predicate::component_at_least(name, clock_index(docked), threshold_s);
}

Predicate assembly_clock_at_least(bool docked, double threshold_s, const std::string& name) {
  return Predicate::component_at_least(name, assembly_clock_index(docked), threshold_s);
}

Predicate servos_working() {
  return Predicate::discrete_at_most("docking servos working", request_index(MissionInput::kServoFault), 0.5);
}

Predicate input_set(MissionInput input, const std::string& name) {
  return Predicate::discrete_at_least(name, request_index(input), 0.5);
}

// A reset that restarts the location clock and clears the given request.
ResetFunction consume(bool docked, MissionInput input, bool restart_assembly_clock = false) {
  return [docked, input, restart_assembly_clock](double, ConstStateRef x, StateRef d) {
    StateVector y = x;
    y[clock_index(docked)] = 0.0;
    if (restart_assembly_clock) y[assembly_clock_index(docked)] = 0.0;
    d[request_index(input)] = 0.0;
    return y;
  };
}

}  // namespace

StateLayout mission_body_layout() {
  static_assert(RigidBodyState::kPosition == 0 && RigidBodyState::kVelocity == 3 && RigidBodyState::kQuaternion == 6 &&
                RigidBodyState::kAngularVelocity == 10 && RigidBodyState::kSize == 13);
  StateLayout body;
  body.segment("position_m", 3, "m", {"x", "y", "z"}, "CoG position in {W}")
      .segment("velocity_mps", 3, "m/s", {"x", "y", "z"}, "CoG velocity in {W}")
      .segment("attitude", 4, "1", {"w", "x", "y", "z"}, "unit quaternion, body to {W}")
      .segment("angular_velocity_radps", 3, "rad/s", {"x", "y", "z"}, "in the body frame");
  return body;
}

namespace {
StateLayout with_rotors_and_clocks(StateLayout layout) {
  layout.segment("rotor_thrust_n", L::kRotors, "N", {}, "actual rotor thrusts (female 0-3, male 4-7)")
      .scalar("location_clock_s", "s", "time since the location was entered")
      .scalar("assembly_clock_s", "s", "time since the assembly started");
  return layout;
}

// The layouts name what the offsets of MissionLayout index; a mismatch is a bug here.
const StateLayout& checked(const StateLayout& layout, std::initializer_list<std::pair<const char*, int>> offsets,
                           int size) {
  for (const auto& [name, offset] : offsets) {
    if (layout.view(name).offset != offset) {
      throw std::logic_error(std::string("mission layout: '") + name + "' is not at offset " + std::to_string(offset));
    }
  }
  if (layout.dimension() != size) throw std::logic_error("mission layout: dimension mismatch");
  return layout;
}
}  // namespace

StateLayout mission_separate_layout() {
  StateLayout layout;
  layout.nest("female", mission_body_layout()).nest("male", mission_body_layout());
  layout = with_rotors_and_clocks(std::move(layout));
  return checked(layout,
                 {{"female", L::kFemale},
                  {"male", L::kMale},
                  {"rotor_thrust_n", L::kSeparateThrusts},
                  {"location_clock_s", L::kSeparateClock},
                  {"assembly_clock_s", L::kSeparateAssemblyClock}},
                 L::kSeparateSize);
}

StateLayout mission_docked_layout() {
  StateLayout layout;
  layout.nest("pair", mission_body_layout());
  layout = with_rotors_and_clocks(std::move(layout));
  return checked(layout,
                 {{"pair", L::kPair},
                  {"rotor_thrust_n", L::kDockedThrusts},
                  {"location_clock_s", L::kDockedClock},
                  {"assembly_clock_s", L::kDockedAssemblyClock}},
                 L::kDockedSize);
}

StateLayout mission_discrete_layout() {
  StateLayout d;
  d.segment("rotor_command_n", L::kRotors, "N", {}, "held rotor commands, after saturation")
      .segment("desired_thrust_n", L::kRotors, "N", {}, "the controllers' thrusts before saturation")
      .segment("female.gust_force_n", 3, "N", {"x", "y", "z"}, "gust and push on the female in {W}")
      .segment("male.gust_force_n", 3, "N", {"x", "y", "z"}, "gust and push on the male in {W}")
      .scalar("female.transition_weight", "1", "W(t) of the female's controller (equation:trans_lambda)")
      .scalar("male.transition_weight", "1", "W(t) of the male's controller")
      .scalar("magnet_engaged", "1", "the magnet's commanded state (1 engaged)")
      .scalar("pegs_engaged", "1", "the pegs' commanded state (1 in)")
      .scalar("request.assemble", "1", "the operator's assemble, until an edge consumes it")
      .scalar("request.disassemble", "1", "the operator's disassemble, until an edge consumes it")
      .scalar("request.abort", "1", "the operator's abort, until an edge consumes it")
      .scalar("servo_fault", "1", "the docking servos do not move while 1");
  return checked(d,
                 {{"rotor_command_n", L::kCommands},
                  {"desired_thrust_n", L::kDesired},
                  {"female.gust_force_n", L::kGustFemale},
                  {"male.gust_force_n", L::kGustMale},
                  {"female.transition_weight", L::kWeightFemale},
                  {"male.transition_weight", L::kWeightMale},
                  {"magnet_engaged", L::kMagnet},
                  {"pegs_engaged", L::kPegs},
                  {"request.assemble", L::kRequests + static_cast<int>(MissionInput::kAssemble)},
                  {"request.disassemble", L::kRequests + static_cast<int>(MissionInput::kDisassemble)},
                  {"request.abort", L::kRequests + static_cast<int>(MissionInput::kAbort)},
                  {"servo_fault", L::kRequests + static_cast<int>(MissionInput::kServoFault)}},
                 L::kDiscreteSize);
}

MissionModels MissionModels::from(const MissionConfig& config) {
  config.validate();
  const double d_dock = config.tolerances.docking.target_position_m.x();
  MissionModels m;
  m.female_truth = perturbed(config.female);
  m.male_truth = perturbed(config.male);
  m.pair_truth = assemble(m.female_truth, m.male_truth, d_dock);
  m.pair_nominal = assemble(config.female.model, config.male.model, d_dock);
  m.female_body = make_rigid_body_parameters(m.female_truth.body.mass_kg, m.female_truth.body.inertia_kgm2);
  m.male_body = make_rigid_body_parameters(m.male_truth.body.mass_kg, m.male_truth.body.inertia_kgm2);
  m.pair_body = make_rigid_body_parameters(m.pair_truth.body.mass_kg, m.pair_truth.body.inertia_kgm2);
  m.female_in_pair = cog_frame_in_pair(m.pair_truth.female_pose, m.female_truth);
  m.male_in_pair = cog_frame_in_pair(m.pair_truth.male_pose, m.male_truth);
  m.female_rotation_c = under_actuated_model(config.female.model).rotation_c;
  m.male_rotation_c = under_actuated_model(config.male.model).rotation_c;
  return m;
}

std::pair<RigidBodyStateVector, RigidBodyStateVector> unit_states(const MissionModels& models, bool docked,
                                                                  ConstStateRef x) {
  if (docked) {
    const auto pair = x.segment<RigidBodyState::kSize>(L::kPair);
    return {part_state(pair, models.female_in_pair), part_state(pair, models.male_in_pair)};
  }
  return {x.segment<RigidBodyState::kSize>(L::kFemale), x.segment<RigidBodyState::kSize>(L::kMale)};
}

UnitFrames true_frames(const MissionModels& models, bool docked, ConstStateRef x) {
  const auto [f, m] = unit_states(models, docked, x);
  return {c_frame(f, models.female_rotation_c, Eigen::Vector3d::Zero()),
          c_frame(m, models.male_rotation_c, Eigen::Vector3d::Zero())};
}

UnitFrames measured_frames(const MissionConfig& config, const MissionModels& models, bool docked, ConstStateRef x) {
  const auto [f, m] = unit_states(models, docked, x);
  return {c_frame(f, models.female_rotation_c, config.female.position_bias_m),
          c_frame(m, models.male_rotation_c, config.male.position_bias_m)};
}

namespace {

// The mission's inputs, one per scenario command (kMissionCommandNames): each sets its request in
// the run's MissionInputs, which the control tick latches into the state (pushes: the disturbance
// tick adds them to the gusts).
void declare_inputs(AutomatonBuilder& b) {
  auto request = [](MissionCommand command) {
    return [command](Tick& tick, std::span<const double> args) {
      TimedInput in;
      in.time_s = tick.time_s;
      in.command = command;
      if (command == MissionCommand::kSensorDropout) in.ticks = std::lround(args[0]);
      if (command == MissionCommand::kPush) {
        in.on_male = args[0] > 0.5;
        in.force_n = Eigen::Vector3d(args[1], args[2], args[3]);
        in.ticks = std::lround(args[4]);
      }
      std::any_cast<MissionMemory&>(tick.abstract_state).inputs.apply(in);
    };
  };
  constexpr double kMaxTicks = 1e9;
  constexpr double kMaxPush_n = 1e6;
  b.input("assemble").apply(request(MissionCommand::kAssemble)).describe("start the assembly (separated → standby)");
  b.input("disassemble")
      .apply(request(MissionCommand::kDisassemble))
      .describe("start the disassembly (assembled → to_unit)");
  b.input("abort").apply(request(MissionCommand::kAbort)).describe("abort from any non-terminal location");
  b.input("servo_fault").apply(request(MissionCommand::kServoFault)).describe("the docking servos stop moving");
  b.input("servo_repaired").apply(request(MissionCommand::kServoRepaired)).describe("they move again");
  b.input("dropout")
      .parameter("ticks", "control ticks", 1.0, 1.0, kMaxTicks, "how long the controllers get no new measurement")
      .apply(request(MissionCommand::kSensorDropout))
      .describe("the controllers hold their last measurement");
  b.input("push")
      .parameter("unit", "0 female, 1 male", 1.0, 0.0, 1.0, "which unit is pushed")
      .parameter("force_x_n", "N", 0.0, -kMaxPush_n, kMaxPush_n, "force in {W}")
      .parameter("force_y_n", "N", 0.0, -kMaxPush_n, kMaxPush_n, "force in {W}")
      .parameter("force_z_n", "N", 0.0, -kMaxPush_n, kMaxPush_n, "force in {W}")
      .parameter("ticks", "control ticks", 1.0, 1.0, kMaxTicks, "how long it lasts")
      .apply(request(MissionCommand::kPush))
      .describe("a force on one unit, added to its gust");
}

}  // namespace

AutomatonSpec mission_spec(const MissionConfig& config) {
  auto shared = std::make_shared<MissionModel>();
  MissionModel& mm = *shared;
  mm.config = config;
  mm.models = MissionModels::from(config);
  const MissionConfig& c = mm.config;
  const MissionModels& models = mm.models;

  Eigen::VectorXd efficiency(L::kRotors);
  efficiency << c.female.efficiency, c.male.efficiency;
  mm.motors.time_constant_s = c.motor_time_constant_s;
  mm.motors.max_thrust_n = c.max_thrust_n;
  mm.motors.efficiency = efficiency;
  mm.female_in_pair_nominal = cog_frame_in_pair(models.pair_nominal.female_pose, c.female.model);
  mm.male_in_pair_nominal = cog_frame_in_pair(models.pair_nominal.male_pose, c.male.model);
  auto docked_level = [](const Eigen::Isometry3d& unit_in_pair, const Eigen::Matrix3d& rotation_c) {
    // R_WC = R_z(ψ) R_PU R_Cᵀ: the roll and pitch do not depend on the pair's yaw ψ.
    return Eigen::Vector2d(roll_pitch_yaw(unit_in_pair.rotation() * rotation_c.transpose()).head<2>());
  };
  mm.female_docked_level_rad = docked_level(mm.female_in_pair_nominal, models.female_rotation_c);
  mm.male_docked_level_rad = docked_level(mm.male_in_pair_nominal, models.male_rotation_c);
  mm.female_rotors = models.female_truth.rotors_about_center_of_mass();
  mm.male_rotors = models.male_truth.rotors_about_center_of_mass();
  const MechanismConfig& mc = c.mechanism;
  mm.mechanism.docked_distance_m = c.tolerances.docking.target_position_m.x();
  mm.mechanism.drogue_radius_m = mc.drogue_radius_m;
  mm.mechanism.capture_radius_m = mc.capture_radius_m;
  mm.mechanism.drogue_depth_m = mc.drogue_depth_m;
  mm.mechanism.guidance_stiffness_n_per_m = mc.guidance_stiffness_n_per_m;
  mm.mechanism.guidance_damping_n_s_per_m = mc.guidance_damping_n_s_per_m;
  mm.mechanism.magnet_force_n = mc.magnet_force_n;
  mm.mechanism.magnet_range_m = mc.magnet_range_m;
  mm.mechanism.seat_stiffness_n_per_m = mc.seat_stiffness_n_per_m;
  mm.mechanism.seat_damping_n_s_per_m = mc.seat_damping_n_s_per_m;
  validate(mm.mechanism);
  mm.mechanism_time_s = std::max(mc.magnet_time_s, mc.pegs_time_s);
  const double w = c.controllers.transition_settle_weight;
  mm.settle_time_s = (w / (1.0 - w)) / c.controllers.transition.rate_per_cycle * c.controllers.transition_cycle_s;
  mm.location_names = {loc::kSeparated,   loc::kStandby,   loc::kApproach, loc::kDocking,
                       loc::kToAssembled, loc::kAssembled, loc::kToUnit,   loc::kUndocking,
                       loc::kSeparation,  loc::kComplete,  loc::kAbort,    loc::kAbortDocked};

  const StateLayout separate_layout = mission_separate_layout();
  const StateLayout docked_layout = mission_docked_layout();

  // The flows.
  auto flow_separate = [shared](double t, ConstStateRef x, ConstStateRef d, StateRef xdot) {
    separate_flow(*shared, MagnetState::kOff, t, x, d, xdot);
  };
  auto flow_docking = [shared](double t, ConstStateRef x, ConstStateRef d, StateRef xdot) {
    separate_flow(*shared, MagnetState::kEngaging, t, x, d, xdot);
  };
  auto flow_docked = [shared](double t, ConstStateRef x, ConstStateRef d, StateRef xdot) {
    docked_flow(*shared, t, x, d, xdot);
  };

  AutomatonBuilder b("trady_mission");
  declare_inputs(b);
  // What the FSM commands (a deployment binds each to a device command or to the log).
  b.action("magnet_on", "energise the docking magnet (lock)")
      .action("pegs_in", "drive the locking pegs in (lock)")
      .action("magnet_off", "release the docking magnet")
      .action("pegs_out", "pull the locking pegs out")
      .action("switch_to_assembled", "the controllers switch to the assembled body (informational)")
      .action("switch_to_unit", "the controllers switch back to the units (informational)")
      .action("abort", "the mission aborted: hold position (informational)");
  for (const char* name : {loc::kSeparated, loc::kStandby, loc::kApproach}) {
    b.location(name).layout(separate_layout).flow(flow_separate);
  }
  b.location(loc::kDocking).layout(separate_layout).flow(flow_docking).on_entry("magnet_on").on_entry("pegs_in");
  b.location(loc::kToAssembled).layout(docked_layout).flow(flow_docked).on_entry("switch_to_assembled");
  b.location(loc::kAssembled).layout(docked_layout).flow(flow_docked);
  b.location(loc::kToUnit).layout(docked_layout).flow(flow_docked).on_entry("switch_to_unit");
  b.location(loc::kUndocking).layout(docked_layout).flow(flow_docked).on_entry("pegs_out").on_entry("magnet_off");
  b.location(loc::kSeparation).layout(separate_layout).flow(flow_separate);
  b.location(loc::kComplete).layout(separate_layout).flow(flow_separate).terminal();
  b.location(loc::kAbort).layout(separate_layout).flow(flow_separate).terminal().on_entry("abort");
  b.location(loc::kAbortDocked).layout(docked_layout).flow(flow_docked).terminal().on_entry("abort");

  // Resets. Every jump restarts the location clock; the assemble command also the assembly clock.
  auto restart_clock = [](bool docked) {
    return [docked](double, ConstStateRef x, StateRef) {
      StateVector y = x;
      y[clock_index(docked)] = 0.0;
      return y;
    };
  };
  auto set_lock = [](StateRef d, double engaged) {
    d[L::kMagnet] = engaged;
    d[L::kPegs] = engaged;
  };

  // Guards on the FSM's view of the relative pose (equation:hash_1, equation:hash_2).
  RelativePoseAccessor measured = memoised([shared](double, ConstStateRef x) {
    const UnitFrames f = measured_frames(shared->config, shared->models, false, x);
    return relative_pose(f.female, f.male);
  });
  const Predicate alignment = inside_predicate(c.tolerances.alignment, measured, "#1");
  const Predicate docking = inside_predicate(c.tolerances.docking, measured, "#2");
  const std::vector<Predicate> not_alignment = exit_predicates(c.tolerances.alignment, measured, "¬#1");
  const std::vector<Predicate> not_docking = exit_predicates(c.tolerances.docking, measured, "¬#2");

  // separated → standby: the operator's assemble command.
  b.edge(loc::kSeparated, loc::kStandby)
      .on("assemble")
      .when(Predicate::at_least_zero("t ≥ assemble_at",
                                     [a = c.timeline.assemble_at_s](double t, ConstStateRef) { return t - a; }))
      .reset([](double, ConstStateRef x, StateRef) {
        StateVector y = x;
        y[L::kSeparateClock] = 0.0;
        y[L::kSeparateAssemblyClock] = 0.0;
        return y;
      })
      .urgent()
      .priority(kForwardPriority);
  b.edge(loc::kSeparated, loc::kStandby)
      .on("operator_assemble")
      .when(input_set(MissionInput::kAssemble, "operator assemble"))
      .reset(consume(false, MissionInput::kAssemble, true))
      .urgent()
      .priority(kForwardPriority);
  b.edge(loc::kStandby, loc::kApproach)
      .on("aligned")
      .when(alignment)
      .reset(restart_clock(false))
      .priority(kForwardPriority);
  for (const Predicate& p : not_alignment) {
    b.edge(loc::kApproach, loc::kStandby).on("misaligned").when(p).reset(restart_clock(false)).priority(kBackPriority);
  }
  b.edge(loc::kApproach, loc::kDocking)
      .on("dockable")
      .when(docking)
      .reset([](double, ConstStateRef x, StateRef d) {
        StateVector y = x;
        y[L::kSeparateClock] = 0.0;
        d[L::kMagnet] = 1.0;
        d[L::kPegs] = 1.0;
        return y;
      })
      .priority(kForwardPriority);
  for (const Predicate& p : not_docking) {
    b.edge(loc::kDocking, loc::kApproach)
        .on("lost_dock")
        .when(p)
        .reset([set_lock](double, ConstStateRef x, StateRef d) {
          StateVector y = x;
          y[L::kSeparateClock] = 0.0;
          set_lock(d, 0.0);
          return y;
        })
        .action("magnet_off")
        .action("pegs_out")
        .priority(kBackPriority);
  }
  // Capture: magnet and pegs engaged; the two bodies become one (momentum conserved).
  b.edge(loc::kDocking, loc::kToAssembled)
      .on("captured")
      .when(clock_at_least(false, mm.mechanism_time_s, "mechanism engaged") && servos_working())
      .reset([shared](double, ConstStateRef x, StateRef) {
        const MissionModels& m = shared->models;
        StateVector y(L::kDockedSize);
        y.segment<RigidBodyState::kSize>(L::kPair) = merge_rigid_bodies(
            m.female_body, usable(x.segment<RigidBodyState::kSize>(L::kFemale)), m.female_in_pair, m.male_body,
            usable(x.segment<RigidBodyState::kSize>(L::kMale)), m.male_in_pair, m.pair_body);
        y.segment<L::kRotors>(L::kDockedThrusts) = x.segment<L::kRotors>(L::kSeparateThrusts);
        y[L::kDockedClock] = 0.0;
        y[L::kDockedAssemblyClock] = x[L::kSeparateAssemblyClock];
        return y;
      })
      .urgent()
      .priority(kForwardPriority);
  b.edge(loc::kToAssembled, loc::kAssembled)
      .on("transition_done")
      .when(clock_at_least(true, mm.settle_time_s, "W settled"))
      .reset(restart_clock(true))
      .urgent()
      .priority(kForwardPriority);
  b.edge(loc::kAssembled, loc::kToUnit)
      .on("disassemble")
      .when(clock_at_least(true, c.timeline.hold_s, "hold done"))
      .reset(restart_clock(true))
      .urgent()
      .priority(kForwardPriority);
  b.edge(loc::kAssembled, loc::kToUnit)
      .on("operator_disassemble")
      .when(input_set(MissionInput::kDisassemble, "operator disassemble"))
      .reset(consume(true, MissionInput::kDisassemble))
      .urgent()
      .priority(kForwardPriority);
  b.edge(loc::kToUnit, loc::kUndocking)
      .on("transition_done")
      .when(clock_at_least(true, mm.settle_time_s, "W settled"))
      .reset([set_lock](double, ConstStateRef x, StateRef d) {
        StateVector y = x;
        y[L::kDockedClock] = 0.0;
        set_lock(d, 0.0);
        return y;
      })
      .urgent()
      .priority(kForwardPriority);
  // Release: pegs out and magnet off; the pair splits into two free units at rest relative to each other.
  b.edge(loc::kUndocking, loc::kSeparation)
      .on("released")
      .when(clock_at_least(true, mm.mechanism_time_s, "mechanism released") && servos_working())
      .reset([shared](double, ConstStateRef x, StateRef) {
        const MissionModels& m = shared->models;
        const RigidBodyStateVector pair = usable(x.segment<RigidBodyState::kSize>(L::kPair));
        StateVector y(L::kSeparateSize);
        y.segment<RigidBodyState::kSize>(L::kFemale) = part_state(pair, m.female_in_pair);
        y.segment<RigidBodyState::kSize>(L::kMale) = part_state(pair, m.male_in_pair);
        y.segment<L::kRotors>(L::kSeparateThrusts) = x.segment<L::kRotors>(L::kDockedThrusts);
        y[L::kSeparateClock] = 0.0;
        y[L::kSeparateAssemblyClock] = x[L::kDockedAssemblyClock];
        return y;
      })
      .urgent()
      .priority(kForwardPriority);
  b.edge(loc::kSeparation, loc::kComplete)
      .on("separated")
      .when(Predicate::at_least_zero("distance ≥ separation_distance",
                                     [measured, d = c.timeline.separation_distance_m](double t, ConstStateRef x) {
                                       return measured(t, x).position_m.x() - d;
                                     }))
      .reset(restart_clock(false))
      .priority(kForwardPriority);

  // Hazards and timeouts → abort (separate layout) or abort_docked (docked layout).
  const SafetyConfig& s = c.safety;
  // An edge to abort (abort_docked from the docked layout): restarts the clock and clears the input
  // request it consumes, if any; out of docking (before capture) it also releases the mechanism so
  // that the male can back off.
  auto hazard = [&](const char* from, const std::string& label, Predicate guard,
                    std::optional<MissionInput> consumed = std::nullopt) {
    const bool docked = is_docked_location(from);
    const bool release = std::string(from) == loc::kDocking;
    EdgeBuilder edge = b.edge(from, docked ? loc::kAbortDocked : loc::kAbort);
    edge.on(label)
        .when(std::move(guard))
        .reset([docked, release, consumed](double, ConstStateRef x, StateRef d) {
          StateVector y = x;
          y[clock_index(docked)] = 0.0;
          if (consumed) d[request_index(*consumed)] = 0.0;
          if (release) {
            d[L::kMagnet] = 0.0;
            d[L::kPegs] = 0.0;
          }
          return y;
        })
        .priority(kHazardPriority)
        // Urgent: a hazard that already holds when its location is entered (a probe at the drogue's
        // mouth outside the capture radius on entering Approach) fires at once, not only when its
        // guard next crosses zero.
        .urgent();
    if (release) edge.action("magnet_off").action("pegs_out");
    return edge;
  };
  const double cos_tilt = std::cos(s.max_tilt_rad);
  for (const char* from : {loc::kSeparated, loc::kStandby, loc::kApproach, loc::kDocking, loc::kSeparation}) {
    struct Body {
      std::string unit;
      int offset;
      Eigen::Matrix3d rotation_c;
      double bias_z;
    };
    for (const Body& body : {Body{"female", L::kFemale, models.female_rotation_c, c.female.position_bias_m.z()},
                             Body{"male", L::kMale, models.male_rotation_c, c.male.position_bias_m.z()}}) {
      const int z = body.offset + RigidBodyState::kPosition + 2;
      const double bz = body.bias_z;
      hazard(from, "floor",
             Predicate::at_least_zero(body.unit + " below floor",
                                      [z, bz, f = s.floor_m](double, ConstStateRef x) { return f - (x[z] + bz); }));
      hazard(from, "ceiling",
             Predicate::at_least_zero(body.unit + " above ceiling",
                                      [z, bz, h = s.ceiling_m](double, ConstStateRef x) { return (x[z] + bz) - h; }));
      hazard(from, "tilt",
             Predicate::at_least_zero(body.unit + " tilt", [offset = body.offset, rc = body.rotation_c, cos_tilt](
                                                               double, ConstStateRef x) {
               const Eigen::Matrix3d r_wc =
                   attitude(x.segment<RigidBodyState::kSize>(offset)).normalized().toRotationMatrix() * rc.transpose();
               return cos_tilt - r_wc(2, 2);
             }));
    }
    hazard(from, "collision",
           Predicate::at_least_zero("units too close", [d = s.min_separation_m](double, ConstStateRef x) {
             return d - (x.segment<3>(L::kMale) - x.segment<3>(L::kFemale)).norm();
           }));
  }
  // A snag: the probe reaches the drogue's mouth outside the capture radius (true geometry, sensed
  // by the drogue's rim contact), the failure the paper stopped by hand.
  {
    const RelativePoseAccessor truth = memoised([shared](double, ConstStateRef x) {
      const UnitFrames f = true_frames(shared->models, false, x);
      return relative_pose(f.female, f.male);
    });
    ScalarFunction reach = [shared, truth](double t, ConstStateRef x) {
      return shared->mechanism.docked_distance_m + shared->mechanism.drogue_depth_m - truth(t, x).position_m.x();
    };
    ScalarFunction off_axis = [shared, truth](double t, ConstStateRef x) {
      return truth(t, x).position_m.tail<2>().norm() - shared->mechanism.capture_radius_m;
    };
    for (const char* from : {loc::kApproach, loc::kDocking}) {
      Predicate snag;
      snag.require("probe at drogue", reach).require("outside capture radius", off_axis);
      hazard(from, "snag", snag);
    }
  }
  for (const char* from : {loc::kToAssembled, loc::kAssembled, loc::kToUnit, loc::kUndocking}) {
    const int z = L::kPair + RigidBodyState::kPosition + 2;
    hazard(from, "floor", Predicate::at_least_zero("pair below floor", [z, f = s.floor_m](double, ConstStateRef x) {
             return f - x[z];
           }));
    hazard(from, "ceiling",
           Predicate::at_least_zero("pair above ceiling",
                                    [z, h = s.ceiling_m](double, ConstStateRef x) { return x[z] - h; }));
    hazard(from, "tilt", Predicate::at_least_zero("pair tilt", [cos_tilt](double, ConstStateRef x) {
             return cos_tilt -
                    attitude(x.segment<RigidBodyState::kSize>(L::kPair)).normalized().toRotationMatrix()(2, 2);
           }));
  }
  hazard(loc::kStandby, "timeout", clock_at_least(false, s.standby_timeout_s, "standby timeout"));
  hazard(loc::kApproach, "timeout", clock_at_least(false, s.approach_timeout_s, "approach timeout"));
  hazard(loc::kDocking, "timeout", clock_at_least(false, s.docking_timeout_s, "docking timeout"));
  hazard(loc::kSeparation, "timeout", clock_at_least(false, s.separation_timeout_s, "separation timeout"));
  // A release that does not happen (a servo fault) ends in abort_docked, still locked.
  hazard(loc::kUndocking, "timeout", clock_at_least(true, s.docking_timeout_s, "undocking timeout"));
  // The operator's abort, from every location that is not an end.
  for (const char* from : {loc::kSeparated, loc::kStandby, loc::kApproach, loc::kDocking, loc::kSeparation,
                           loc::kToAssembled, loc::kAssembled, loc::kToUnit, loc::kUndocking}) {
    hazard(from, "operator_abort", input_set(MissionInput::kAbort, "operator abort"), MissionInput::kAbort).urgent();
  }
  for (const char* from : {loc::kStandby, loc::kApproach, loc::kDocking}) {
    hazard(from, "assembly_timeout", assembly_clock_at_least(false, s.assembly_timeout_s, "assembly timeout"));
  }

  // Initial state: both units hovering at rest with {C} level, each rotor at its static thrust.
  const UnderActuatedModel female_model = under_actuated_model(c.female.model);
  const UnderActuatedModel male_model = under_actuated_model(c.male.model);
  StateVector x0 = StateVector::Zero(L::kSeparateSize);
  auto start_attitude = [](const UnitConfig& u, const Eigen::Matrix3d& rotation_c) {
    // R_WB = R_WC R_C with R_WC = R_z(ψ).
    return Eigen::Quaterniond(yaw_rotation(u.start_yaw_rad) * rotation_c).normalized();
  };
  x0.segment<RigidBodyState::kSize>(L::kFemale) = make_rigid_body_state(
      c.female.start_position_m, Eigen::Vector3d::Zero(), start_attitude(c.female, models.female_rotation_c));
  x0.segment<RigidBodyState::kSize>(L::kMale) = make_rigid_body_state(c.male.start_position_m, Eigen::Vector3d::Zero(),
                                                                      start_attitude(c.male, models.male_rotation_c));
  StateVector d0 = StateVector::Zero(L::kDiscreteSize);
  d0[L::kWeightFemale] = 1.0;
  d0[L::kWeightMale] = 1.0;

  b.every(kMissionControlEvent, c.controllers.control_period_s, [shared](Tick& tick) { control_tick(*shared, tick); });
  b.every(kMissionDisturbanceEvent, c.controllers.control_period_s,
          [shared](Tick& tick) { disturbance_tick(*shared, tick); });

  // Per-run controller memory, cloned from a prototype built once.
  MissionMemory prototype;
  const FullyActuatedModel pair_model = fully_actuated_model(models.pair_nominal);
  UnderActuatedGains unit_gains = c.controllers.unit;
  unit_gains.attitude_period_s = c.controllers.control_period_s;
  prototype.female =
      std::make_shared<UnderActuatedController>(female_model, unit_gains, c.controllers.position_period_s);
  prototype.male = std::make_shared<UnderActuatedController>(male_model, unit_gains, c.controllers.position_period_s);
  prototype.female_copy = std::make_shared<FullyActuatedController>(
      pair_model, c.controllers.assembled, c.controllers.control_period_s, RotorSlice::trady_unit(0));
  prototype.male_copy = std::make_shared<FullyActuatedController>(
      pair_model, c.controllers.assembled, c.controllers.control_period_s, RotorSlice::trady_unit(1));
  ThrustTransitionOptions per_tick = c.controllers.transition;
  // W(t) counts 40 Hz cycles (equation:weight_func); the controllers tick faster.
  per_tick.rate_per_cycle *= c.controllers.control_period_s / c.controllers.transition_cycle_s;
  prototype.female_transition = std::make_shared<ThrustTransition>(per_tick);
  prototype.male_transition = std::make_shared<ThrustTransition>(per_tick);
  prototype.female_gust = std::make_shared<GustProcess>(c.disturbances.gust);
  prototype.male_gust = std::make_shared<GustProcess>(c.disturbances.gust);
  // The units start hovering as after take-off, their integral terms converged (sec. System
  // Switching: model errors are compensated during take-off): the position integral commands the
  // acceleration for which the unit's z allocation asks for the λ_s multiple that lifts the true
  // weight through the true rotors (λ_s m_true/(m η̄), η̄ the λ_s-weighted efficiency; with the
  // as-flown allocation it is about g/η instead of g), the attitude integral cancels the torque
  // those thrusts produce on the true airframe; the rotors start at the first command.
  auto take_off = [&](UnderActuatedController& controller, const UnitConfig& u, const UnderActuatedModel& model,
                      const RotorConfiguration& true_rotors, int offset, int first_rotor) {
    const double eta = u.efficiency.dot(model.static_thrust_n) / model.static_thrust_n.sum();
    const Eigen::Vector4d hover = model.static_thrust_n * (u.mass_scale / eta);
    // λ_z = s m a λ_s (s: the unit's z allocation) must give the hover thrusts.
    const double accel = (u.mass_scale / eta) / (controller.collective_gain() * model.mass_kg);
    const Eigen::Vector4d delivered = u.efficiency.cwiseProduct(hover);
    ControllerIntegrals integrals;
    integrals.position_accel_mps2 = Eigen::Vector3d(0.0, 0.0, accel);
    integrals.attitude_torque_nm = -true_rotors.wrench(delivered, CounterTorque::kInclude).torque_nm;
    controller.import_integrals(integrals);
    UnderActuatedController first = controller;
    const RigidBodyStateVector body = x0.segment<RigidBodyState::kSize>(offset);
    const UnderActuatedOutput out = first.update(
        estimated_state(body), UnderActuatedTarget{u.start_position_m, Eigen::Vector3d::Zero(), u.start_yaw_rad});
    x0.segment<kUnitRotors>(L::kSeparateThrusts + first_rotor) = out.thrusts_n;
  };
  take_off(*prototype.female, c.female, female_model, mm.female_rotors, L::kFemale, 0);
  take_off(*prototype.male, c.male, male_model, mm.male_rotors, L::kMale, kUnitRotors);
  d0.segment<L::kRotors>(L::kCommands) = x0.segment<L::kRotors>(L::kSeparateThrusts);
  d0.segment<L::kRotors>(L::kDesired) = x0.segment<L::kRotors>(L::kSeparateThrusts);
  b.discrete(mission_discrete_layout(), d0);
  b.initial(loc::kSeparated, x0);
  b.abstract_state([prototype] { return std::any(prototype.clone_fresh()); });
  return b.spec();
}

HybridAutomaton make_mission(const MissionConfig& config) { return HybridAutomaton::from_spec(mission_spec(config)); }

void MissionInputs::apply(const TimedInput& input) {
  switch (input.command) {
    case MissionCommand::kAssemble:
      assemble = true;
      break;
    case MissionCommand::kDisassemble:
      disassemble = true;
      break;
    case MissionCommand::kAbort:
      abort = true;
      break;
    case MissionCommand::kServoFault:
      servo_fault = true;
      break;
    case MissionCommand::kServoRepaired:
      servo_fault = false;
      break;
    case MissionCommand::kSensorDropout:
      sensor_dropout_ticks = input.ticks;
      break;
    case MissionCommand::kPush:
      push_ticks = input.ticks;
      push_on_male = input.on_male;
      push_n = input.force_n;
      break;
  }
}

MissionInputs& mission_inputs(ExecutionContext& context) {
  return std::any_cast<MissionMemory&>(context.abstract_state).inputs;
}

const MissionLog& mission_log(const ExecutionContext& context) {
  return std::any_cast<const MissionMemory&>(context.abstract_state).log;
}

SimulationOptions mission_simulation_options(const MissionConfig& config) {
  SimulationOptions o;
  o.end_time_s = config.end_time_s;
  o.relative_tolerance = config.relative_tolerance;
  o.absolute_tolerance = config.absolute_tolerance;
  o.output_period_s = config.output_period_s;
  o.guard_semantics = config.semantics;
  o.integrator = config.integrator;
  o.sample_period_s = config.controllers.position_period_s;
  o.terminal_dwell_s = config.terminal_dwell_s;
  return o;
}

InputEvent to_input_event(const TimedInput& input) {
  InputEvent e{input.time_s, std::string(to_string(input.command)), {}};
  if (input.command == MissionCommand::kSensorDropout) e.arguments = {static_cast<double>(input.ticks)};
  if (input.command == MissionCommand::kPush) {
    e.arguments = {input.on_male ? 1.0 : 0.0, input.force_n.x(), input.force_n.y(), input.force_n.z(),
                   static_cast<double>(input.ticks)};
  }
  return e;
}

InputTimeline mission_input_timeline(const MissionConfig& config) {
  std::vector<TimedInput> sorted = config.inputs;
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const TimedInput& a, const TimedInput& b) { return a.time_s < b.time_s; });
  InputTimeline timeline;
  for (const TimedInput& input : sorted) timeline.push_back(to_input_event(input));
  return timeline;
}

MissionRun run_mission(const MissionConfig& config, const std::function<void(double, const std::string&)>& progress,
                       std::function<bool()> stop_requested) {
  MissionRun run;
  run.config = config;
  run.automaton = std::make_shared<const HybridAutomaton>(make_mission(config));
  const auto start = std::chrono::steady_clock::now();
  ExecutionContext context = ExecutionContext::initial(*run.automaton, config.seed);
  std::any_cast<MissionMemory&>(context.abstract_state).progress = progress;
  SimulationOptions options = mission_simulation_options(config);
  options.stop_requested = std::move(stop_requested);
  run.result = Simulator(*run.automaton, options).run(context, mission_input_timeline(config));
  run.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  run.log = mission_log(context);
  return run;
}

}  // namespace trady
