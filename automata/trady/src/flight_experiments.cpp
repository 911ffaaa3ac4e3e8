#include "trady/robot/flight_experiments.hpp"

#include <cmath>
#include <numbers>

#include "trady/automata/simulator.hpp"
#include "trady/controllers/dynamics_models.hpp"
#include "trady/robot/flight_laws.hpp"

namespace trady {
namespace {

UnitModel perturbed(const UnitModel& nominal, double mass_scale, double inertia_scale) {
  UnitModel truth = nominal;
  truth.body.mass_kg *= mass_scale;
  truth.body.inertia_kgm2 *= mass_scale * inertia_scale;
  return truth;
}

MotorParameters motors(const FlightConditions& c, const Eigen::VectorXd& efficiency) {
  MotorParameters m;
  m.time_constant_s = c.motor_time_constant_s;
  m.max_thrust_n = kTradyMaxThrust_n;
  m.efficiency = efficiency;
  return m;
}

}  // namespace

std::string_view to_string(FlightBody body) {
  switch (body) {
    case FlightBody::kFemaleUnit:
      return "female";
    case FlightBody::kMaleUnit:
      return "male";
    case FlightBody::kAssembled:
      return "assembled";
  }
  return "assembled";
}

GustParameters FlightConditions::default_gust() {
  GustParameters g;
  g.enabled = true;
  g.sigma_n = Eigen::Vector3d(0.15, 0.15, 0.05);
  g.correlation_time_s = 1.0;
  return g;
}

SensorNoiseParameters FlightConditions::default_noise() {
  SensorNoiseParameters n;
  n.enabled = true;
  return n;
}

FlightLoopConfig flight_config(FlightBody body, const FlightConditions& c, FlightReference reference) {
  const UnitModel nominal = UnitModel::trady_unit();
  const ModelError& e = c.model_error;
  FlightLoopConfig config;
  config.name = std::string(to_string(body));
  config.control_period_s = c.control_period_s;
  config.gust = c.gust;
  config.gust.enabled = c.disturbances && c.gust.enabled;
  config.noise = c.noise;
  config.noise.enabled = c.disturbances && c.noise.enabled;
  const FlightTarget start = reference(0.0);
  config.reference = std::move(reference);

  if (body == FlightBody::kAssembled) {
    const AssembledModel model = assemble(nominal, nominal);
    const AssembledModel truth = assemble(perturbed(nominal, e.female_mass_scale, e.inertia_scale),
                                          perturbed(nominal, e.male_mass_scale, e.inertia_scale));
    config.body = make_rigid_body_parameters(truth.body.mass_kg, truth.body.inertia_kgm2);
    config.rotors = truth.rotors;
    Eigen::VectorXd efficiency(8);
    efficiency << e.female_efficiency, e.male_efficiency;
    config.motors = motors(c, efficiency);
    config.controller =
        std::make_shared<AssembledFlightLaw>(fully_actuated_model(model), FullyActuatedGains{}, c.control_period_s);
    config.initial_state = make_rigid_body_state(start.position_m);
    return config;
  }

  const bool female = body == FlightBody::kFemaleUnit;
  const UnitModel truth = perturbed(nominal, female ? e.female_mass_scale : e.male_mass_scale, e.inertia_scale);
  config.body = make_rigid_body_parameters(truth.body.mass_kg, truth.body.inertia_kgm2);
  config.rotors = truth.rotors_about_center_of_mass();
  config.motors = motors(c, female ? Eigen::VectorXd(e.female_efficiency) : Eigen::VectorXd(e.male_efficiency));
  const UnderActuatedModel model = under_actuated_model(nominal);
  config.controller =
      std::make_shared<UnitFlightLaw>(model, UnderActuatedGains{}, c.position_period_s, c.control_period_s);
  // Level {C}: R_WB = R_WC R_C with R_WC = 1 (the airframe itself leans, sec. Flight Characteristics).
  config.initial_state = make_rigid_body_state(start.position_m, Eigen::Vector3d::Zero(),
                                               Eigen::Quaterniond(model.rotation_c).normalized());
  return config;
}

FlightReference circle_reference(const CircleOptions& o) {
  const double omega = 2.0 * std::numbers::pi * o.laps_per_minute / 60.0;
  return [o, omega](double t) {
    FlightTarget target;
    target.position_m =
        Eigen::Vector3d(o.radius_m * std::cos(omega * t), o.radius_m * std::sin(omega * t), o.altitude_m);
    target.velocity_mps =
        Eigen::Vector3d(-o.radius_m * omega * std::sin(omega * t), o.radius_m * omega * std::cos(omega * t), 0.0);
    return target;
  };
}

FlightRunResult run_flight(FlightBody body, const FlightLoopConfig& config, double end_time_s, double evaluate_from_s,
                           double output_period_s, std::uint64_t seed) {
  const HybridAutomaton automaton = make_flight_loop(config);
  SimulationOptions options;
  options.end_time_s = end_time_s;
  options.relative_tolerance = 1e-6;
  options.absolute_tolerance = 1e-8;
  options.output_period_s = output_period_s;
  ExecutionContext context = ExecutionContext::initial(automaton, seed);
  const SimulationResult sim = Simulator(automaton, options).run(context);

  FlightRunResult r;
  r.body = body;
  r.status = sim.status;
  r.message = sim.message;
  r.statistics = sim.statistics;
  const int n = config.rotors.size();
  double sum_sq = 0.0;
  for (const TraceSample& s : sim.trace) {
    if (s.kind != SampleKind::kOutput || s.time_s < evaluate_from_s) continue;
    const Eigen::Vector3d error = s.state.segment<3>(RigidBodyState::kPosition) - config.reference(s.time_s).position_m;
    sum_sq += error.squaredNorm();
    r.max_position_error_m = std::max(r.max_position_error_m, error.norm());
    const auto thrusts = s.state.segment(FlightLayout::kThrusts, n);
    r.max_abs_yaw_torque_nm =
        std::max(r.max_abs_yaw_torque_nm, std::abs(delivered_wrench(config, thrusts).torque_nm.z()));
    r.max_thrust_n = std::max(r.max_thrust_n, thrusts.maxCoeff());
    const Eigen::Vector3d body_z = attitude(s.state).normalized() * Eigen::Vector3d::UnitZ();
    r.max_tilt_rad = std::max(r.max_tilt_rad, std::acos(std::clamp(body_z.z(), -1.0, 1.0)));
    ++r.samples;
  }
  r.position_rmse_m = r.samples > 0 ? std::sqrt(sum_sq / static_cast<double>(r.samples)) : 0.0;
  return r;
}

FlightRunResult run_circle(FlightBody body, const FlightConditions& conditions, const CircleOptions& options) {
  FlightLoopConfig config = flight_config(body, conditions, circle_reference(options));
  // Each body gets its own noise and gust streams, reproducible from the seed.
  const std::uint64_t seed = conditions.seed * 3 + static_cast<std::uint64_t>(body);
  return run_flight(body, config, options.duration_s, options.settle_s, options.output_period_s, seed);
}

FlightRunResult run_yaw_step(FlightBody body, const FlightConditions& conditions, double yaw_step_rad,
                             double duration_s) {
  const double step_time_s = 1.0;
  FlightReference reference = [yaw_step_rad, step_time_s](double t) {
    FlightTarget target;
    target.position_m = Eigen::Vector3d(0.0, 0.0, 1.0);
    target.yaw_rad = t < step_time_s ? 0.0 : yaw_step_rad;
    return target;
  };
  FlightLoopConfig config = flight_config(body, conditions, reference);
  return run_flight(body, config, duration_s, step_time_s, 0.01, conditions.seed);
}

}  // namespace trady
