#include "trady/robot/flight_loop.hpp"

#include <any>
#include <cmath>
#include <stdexcept>

#include "trady/automata/builder.hpp"

namespace trady {
namespace {

// A run's controller memory: its own clone of the control law and gust stream.
struct FlightMemory {
  std::shared_ptr<FlightControlLaw> controller;
  std::shared_ptr<GustProcess> gust;
  bool started = false;
};

void check(const FlightLoopConfig& c) {
  auto fail = [&](const std::string& what) { throw std::invalid_argument("flight loop '" + c.name + "': " + what); };
  if (!c.controller) fail("no controller; set FlightLoopConfig::controller");
  if (!c.reference) fail("no reference; set FlightLoopConfig::reference");
  if (c.controller->rotor_count() != c.rotors.size()) {
    fail("the controller commands " + std::to_string(c.controller->rotor_count()) + " rotors but the plant has " +
         std::to_string(c.rotors.size()));
  }
  if (!(c.control_period_s > 0.0)) fail("control_period_s must be > 0");
  if (!(c.motors.time_constant_s > 0.0)) fail("motors.time_constant_s must be > 0 (the thrusts are plant states)");
  if (c.motors.efficiency.size() != 0 && c.motors.efficiency.size() != c.rotors.size()) {
    fail("motors.efficiency has " + std::to_string(c.motors.efficiency.size()) + " entries for " +
         std::to_string(c.rotors.size()) + " rotors");
  }
  if (c.initial_thrusts_n.size() != 0 && c.initial_thrusts_n.size() != c.rotors.size()) {
    fail("initial_thrusts_n has " + std::to_string(c.initial_thrusts_n.size()) + " entries for " +
         std::to_string(c.rotors.size()) + " rotors");
  }
  validate(c.motors);
  validate(c.gust);
  validate(c.noise);
}

}  // namespace

EstimatedState estimated_state(const RigidBodyStateVector& measured) {
  EstimatedState s;
  s.position_m = measured.segment<3>(RigidBodyState::kPosition);
  s.velocity_mps = measured.segment<3>(RigidBodyState::kVelocity);
  s.attitude = attitude(measured).normalized();
  s.body_rate_radps = measured.segment<3>(RigidBodyState::kAngularVelocity);
  return s;
}

Wrench delivered_wrench(const FlightLoopConfig& config, const Eigen::Ref<const Eigen::VectorXd>& thrusts_n) {
  Eigen::VectorXd delivered(thrusts_n.size());
  delivered_thrust(config.motors, thrusts_n, delivered);
  return config.rotors.wrench(delivered, CounterTorque::kInclude);
}

HybridAutomaton make_flight_loop(const FlightLoopConfig& config) {
  check(config);
  const int n = config.rotors.size();
  const int dim = FlightLayout::state_size(n);

  std::vector<std::string> names = {"x", "y", "z", "vx", "vy", "vz", "qw", "qx", "qy", "qz", "wx", "wy", "wz"};
  for (int i = 0; i < n; ++i) names.push_back("thrust" + std::to_string(i + 1));
  std::vector<std::string> discrete_names;
  for (int i = 0; i < n; ++i) discrete_names.push_back("command" + std::to_string(i + 1));
  for (const char* axis : {"gust_x", "gust_y", "gust_z"}) discrete_names.emplace_back(axis);

  StateVector x0(dim);
  x0.head<RigidBodyState::kSize>() = config.initial_state;
  if (config.initial_thrusts_n.size() == n) {
    x0.tail(n) = config.initial_thrusts_n;
  } else {
    // Share the weight so that the initial vertical thrust about balances gravity.
    const double vertical = config.rotors.translational_allocation().row(2).sum();
    x0.tail(n).setConstant(config.body.mass_kg * config.body.gravity_mps2 / vertical);
  }
  StateVector d0 = StateVector::Zero(n + 3);
  d0.head(n) = x0.tail(n);

  // The plant: rigid body under the delivered wrench and the gust, rotors lagging their commands.
  auto flow = [config, n](double, ConstStateRef x, ConstStateRef d, StateRef xdot) {
    const auto thrusts = x.segment(FlightLayout::kThrusts, n);
    Eigen::VectorXd delivered(n);
    delivered_thrust(config.motors, thrusts, delivered);
    const Wrench w = config.rotors.wrench(delivered, CounterTorque::kInclude);
    const Eigen::Matrix3d body_to_world = attitude(x).normalized().toRotationMatrix();
    const Eigen::Vector3d gust_body = body_to_world.transpose() * d.segment<3>(FlightLayout::gust(n));
    rigid_body_derivative(config.body, x.head<RigidBodyState::kSize>(), w.force_n + gust_body, w.torque_nm,
                          xdot.head<RigidBodyState::kSize>());
    motor_thrust_derivative(config.motors, thrusts, d.head(n), xdot.segment(FlightLayout::kThrusts, n));
  };

  // The controller tick: measure (with noise), compute, hold the commands; step the gust.
  auto control = [config, n](Tick& tick) {
    auto& memory = std::any_cast<FlightMemory&>(tick.abstract_state);
    normalize_attitude(tick.state.head<RigidBodyState::kSize>());
    const RigidBodyStateVector measured =
        corrupt_measurement(config.noise, tick.state.head<RigidBodyState::kSize>(), tick.random);
    const EstimatedState estimate = estimated_state(measured);
    const FlightTarget target = config.reference(tick.time_s);
    if (!memory.started) {
      memory.controller->initialize(estimate, target);
      memory.gust->reset(tick.random);
      memory.started = true;
    } else {
      memory.gust->step(config.control_period_s, tick.random);
    }
    Eigen::VectorXd command(n);
    memory.controller->compute(tick.time_s, estimate, target, command);
    tick.discrete.head(n) = command;
    tick.discrete.segment<3>(FlightLayout::gust(n)) = memory.gust->force_n();
  };

  AutomatonBuilder b(config.name);
  b.location("flying").states(names).flow(flow);
  b.discrete(discrete_names, d0);
  b.every("control", config.control_period_s, control);
  b.abstract_state([prototype = config.controller, gust = config.gust] {
    FlightMemory memory;
    memory.controller = std::shared_ptr<FlightControlLaw>(prototype->clone());
    memory.gust = std::make_shared<GustProcess>(gust);
    return std::any(memory);
  });
  b.initial("flying", x0);
  return b.build();
}

}  // namespace trady
