#include "trady/dynamics/motor_model.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace trady {
namespace {

void require_same_size(Eigen::Index a, Eigen::Index b, const char* what) {
  if (a != b) {
    throw std::invalid_argument(std::string(what) + ": thrust vectors must have the same size (got " +
                                std::to_string(a) + " and " + std::to_string(b) + ")");
  }
}

double clamp_thrust(double commanded_n, double max_thrust_n) {
  // NaN commands are treated as zero thrust: a safe value rather than a poisoned state.
  if (!(commanded_n > 0.0)) {
    return 0.0;
  }
  return commanded_n < max_thrust_n ? commanded_n : max_thrust_n;
}

}  // namespace

void validate(const MotorParameters& parameters) {
  if (!(parameters.time_constant_s >= 0.0) || !std::isfinite(parameters.time_constant_s)) {
    throw std::invalid_argument("MotorParameters: time_constant_s must be a finite value >= 0 [s], got " +
                                std::to_string(parameters.time_constant_s));
  }
  if (!(parameters.max_thrust_n > 0.0) || !std::isfinite(parameters.max_thrust_n)) {
    throw std::invalid_argument("MotorParameters: max_thrust_n must be a finite value > 0 [N], got " +
                                std::to_string(parameters.max_thrust_n));
  }
  for (Eigen::Index i = 0; i < parameters.efficiency.size(); ++i) {
    if (!(parameters.efficiency[i] > 0.0) || !std::isfinite(parameters.efficiency[i])) {
      throw std::invalid_argument("MotorParameters: efficiency of rotor " + std::to_string(i + 1) +
                                  " must be a finite value > 0 (1 = nominal), got " +
                                  std::to_string(parameters.efficiency[i]));
    }
  }
}

void saturate_thrust(const MotorParameters& parameters, const Eigen::Ref<const Eigen::VectorXd>& commanded_n,
                     Eigen::Ref<Eigen::VectorXd> saturated_n) {
  require_same_size(commanded_n.size(), saturated_n.size(), "saturate_thrust");
  for (Eigen::Index i = 0; i < commanded_n.size(); ++i) {
    saturated_n[i] = clamp_thrust(commanded_n[i], parameters.max_thrust_n);
  }
}

void motor_thrust_derivative(const MotorParameters& parameters, const Eigen::Ref<const Eigen::VectorXd>& thrust_n,
                             const Eigen::Ref<const Eigen::VectorXd>& commanded_n,
                             Eigen::Ref<Eigen::VectorXd> thrust_rate_n_per_s) {
  if (!(parameters.time_constant_s > 0.0)) {
    throw std::invalid_argument(
        "motor_thrust_derivative: time_constant_s is 0, so the motors have no state; use step_motors or a "
        "time constant > 0");
  }
  require_same_size(thrust_n.size(), commanded_n.size(), "motor_thrust_derivative");
  require_same_size(thrust_n.size(), thrust_rate_n_per_s.size(), "motor_thrust_derivative");
  const double rate = 1.0 / parameters.time_constant_s;
  for (Eigen::Index i = 0; i < thrust_n.size(); ++i) {
    thrust_rate_n_per_s[i] = rate * (clamp_thrust(commanded_n[i], parameters.max_thrust_n) - thrust_n[i]);
  }
}

void step_motors(const MotorParameters& parameters, double dt_s, const Eigen::Ref<const Eigen::VectorXd>& commanded_n,
                 Eigen::Ref<Eigen::VectorXd> thrust_n) {
  if (!(dt_s >= 0.0) || !std::isfinite(dt_s)) {
    throw std::invalid_argument("step_motors: the step must be a finite value >= 0 [s], got " + std::to_string(dt_s));
  }
  require_same_size(commanded_n.size(), thrust_n.size(), "step_motors");
  const double decay = parameters.time_constant_s > 0.0 ? std::exp(-dt_s / parameters.time_constant_s) : 0.0;
  for (Eigen::Index i = 0; i < thrust_n.size(); ++i) {
    const double target = clamp_thrust(commanded_n[i], parameters.max_thrust_n);
    thrust_n[i] = target + (thrust_n[i] - target) * decay;
  }
}

void delivered_thrust(const MotorParameters& parameters, const Eigen::Ref<const Eigen::VectorXd>& thrust_n,
                      Eigen::Ref<Eigen::VectorXd> delivered_n) {
  require_same_size(thrust_n.size(), delivered_n.size(), "delivered_thrust");
  if (parameters.efficiency.size() == 0) {
    delivered_n = thrust_n;
    return;
  }
  require_same_size(thrust_n.size(), parameters.efficiency.size(), "delivered_thrust (efficiency)");
  delivered_n = parameters.efficiency.cwiseProduct(thrust_n);
}

}  // namespace trady
