#pragma once
// A small closed-loop flight simulation for the controller tests: rigid-body dynamics from
// trady::dynamics, rotor thrusts held over each control period, classic RK4.

#include <Eigen/Core>

#include "trady/controllers/flight_state.hpp"
#include "trady/dynamics/newton_euler.hpp"
#include "trady/dynamics/rotor_configuration.hpp"

namespace trady::test {

class FlightSimulation {
 public:
  FlightSimulation(const RigidBodyParameters& body, RotorConfiguration rotors, const RigidBodyStateVector& initial)
      : body_(body), rotors_(std::move(rotors)), x_(initial) {}

  /// Integrates `duration_s` with the thrusts held constant, in steps of at most `step_s`.
  void advance(const Eigen::VectorXd& thrusts_n, double duration_s, double step_s = 1e-3) {
    const Wrench w = rotors_.wrench(thrusts_n, CounterTorque::kInclude);
    const int steps = std::max(1, static_cast<int>(std::ceil(duration_s / step_s - 1e-9)));
    const double h = duration_s / steps;
    for (int i = 0; i < steps; ++i) {
      RigidBodyStateVector k1, k2, k3, k4;
      rigid_body_derivative(body_, x_, w.force_n, w.torque_nm, k1);
      rigid_body_derivative(body_, RigidBodyStateVector(x_ + 0.5 * h * k1), w.force_n, w.torque_nm, k2);
      rigid_body_derivative(body_, RigidBodyStateVector(x_ + 0.5 * h * k2), w.force_n, w.torque_nm, k3);
      rigid_body_derivative(body_, RigidBodyStateVector(x_ + h * k3), w.force_n, w.torque_nm, k4);
      x_ += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
      normalize_attitude(x_);
    }
    time_s_ += duration_s;
  }

  /// The exact state as the controller's estimate (no noise).
  [[nodiscard]] EstimatedState estimate() const {
    EstimatedState s;
    s.position_m = x_.segment<3>(RigidBodyState::kPosition);
    s.velocity_mps = x_.segment<3>(RigidBodyState::kVelocity);
    s.attitude = attitude(x_);
    s.body_rate_radps = x_.segment<3>(RigidBodyState::kAngularVelocity);
    return s;
  }

  [[nodiscard]] const RigidBodyStateVector& state() const { return x_; }
  [[nodiscard]] double time_s() const { return time_s_; }

 private:
  RigidBodyParameters body_;
  RotorConfiguration rotors_;
  RigidBodyStateVector x_;
  double time_s_ = 0.0;
};

}  // namespace trady::test
