#include "trady/dynamics/sensor_noise.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace trady {

void validate(const SensorNoiseParameters& parameters) {
  const double values[] = {parameters.scale, parameters.position_sigma_m, parameters.velocity_sigma_mps,
                           parameters.attitude_sigma_rad, parameters.angular_rate_sigma_radps};
  for (double value : values) {
    if (!(value >= 0.0) || !std::isfinite(value)) {
      throw std::invalid_argument(
          "SensorNoiseParameters: scale and every sigma must be finite and >= 0 (position [m], velocity [m/s], "
          "attitude [rad], angular rate [rad/s])");
    }
  }
}

RigidBodyStateVector corrupt_measurement(const SensorNoiseParameters& parameters,
                                         const Eigen::Ref<const Eigen::VectorXd>& x, std::mt19937_64& engine) {
  if (x.size() != RigidBodyState::kSize) {
    throw std::invalid_argument("corrupt_measurement: the state must have 13 entries (RigidBodyState), got " +
                                std::to_string(x.size()));
  }
  RigidBodyStateVector measured = x;
  if (!parameters.enabled) {
    return measured;
  }
  std::normal_distribution<double> normal(0.0, 1.0);
  const auto draw = [&](double sigma) {
    return Eigen::Vector3d(sigma * normal(engine), sigma * normal(engine), sigma * normal(engine));
  };
  const double s = parameters.scale;
  measured.segment<3>(RigidBodyState::kPosition) += draw(s * parameters.position_sigma_m);
  measured.segment<3>(RigidBodyState::kVelocity) += draw(s * parameters.velocity_sigma_mps);
  const Eigen::Vector3d rotation_vector = draw(s * parameters.attitude_sigma_rad);
  const double angle = rotation_vector.norm();
  const Eigen::Quaterniond perturbation = angle > 0.0
                                              ? Eigen::Quaterniond(Eigen::AngleAxisd(angle, rotation_vector / angle))
                                              : Eigen::Quaterniond::Identity();
  set_attitude(measured, (attitude(x).normalized() * perturbation).normalized());
  measured.segment<3>(RigidBodyState::kAngularVelocity) += draw(s * parameters.angular_rate_sigma_radps);
  return measured;
}

}  // namespace trady
