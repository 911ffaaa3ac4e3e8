#include "trady/dynamics/newton_euler.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <stdexcept>
#include <string>

namespace trady {

RigidBodyParameters make_rigid_body_parameters(double mass_kg, const Eigen::Matrix3d& inertia_kgm2,
                                               double gravity_mps2) {
  if (!(mass_kg > 0.0) || !std::isfinite(mass_kg)) {
    throw std::invalid_argument("make_rigid_body_parameters: the mass must be a finite value > 0 [kg], got " +
                                std::to_string(mass_kg));
  }
  if (!(gravity_mps2 >= 0.0) || !std::isfinite(gravity_mps2)) {
    throw std::invalid_argument("make_rigid_body_parameters: gravity must be a finite value >= 0 [m/s^2], got " +
                                std::to_string(gravity_mps2));
  }
  if (!inertia_kgm2.allFinite() ||
      (inertia_kgm2 - inertia_kgm2.transpose()).norm() > 1e-12 * std::max(inertia_kgm2.norm(), 1e-300)) {
    throw std::invalid_argument("make_rigid_body_parameters: the inertia [kg m^2] must be finite and symmetric");
  }
  const Eigen::LLT<Eigen::Matrix3d> cholesky(inertia_kgm2);
  if (cholesky.info() != Eigen::Success) {
    throw std::invalid_argument(
        "make_rigid_body_parameters: the inertia must be positive definite (a point mass or a rod has no "
        "invertible inertia; give every principal moment > 0)");
  }
  RigidBodyParameters parameters;
  parameters.mass_kg = mass_kg;
  parameters.inertia_kgm2 = inertia_kgm2;
  parameters.inverse_inertia = cholesky.solve(Eigen::Matrix3d::Identity());
  parameters.gravity_mps2 = gravity_mps2;
  return parameters;
}

Eigen::Quaterniond attitude(const Eigen::Ref<const Eigen::VectorXd>& x) {
  constexpr int k = RigidBodyState::kQuaternion;
  return {x[k], x[k + 1], x[k + 2], x[k + 3]};
}

void set_attitude(Eigen::Ref<Eigen::VectorXd> x, const Eigen::Quaterniond& q) {
  constexpr int k = RigidBodyState::kQuaternion;
  x[k] = q.w();
  x[k + 1] = q.x();
  x[k + 2] = q.y();
  x[k + 3] = q.z();
}

double normalize_attitude(Eigen::Ref<Eigen::VectorXd> x) {
  auto q = x.segment<4>(RigidBodyState::kQuaternion);
  const double norm = q.norm();
  if (norm > 0.0 && std::isfinite(norm)) {
    q /= norm;
  } else {
    q << 1.0, 0.0, 0.0, 0.0;
  }
  return norm;
}

void rigid_body_derivative(const RigidBodyParameters& parameters, const Eigen::Ref<const Eigen::VectorXd>& x,
                           const Eigen::Vector3d& force_body_n, const Eigen::Vector3d& torque_body_nm,
                           Eigen::Ref<Eigen::VectorXd> x_dot) {
  const Eigen::Quaterniond q = attitude(x);
  const Eigen::Vector3d omega = x.segment<3>(RigidBodyState::kAngularVelocity);

  x_dot.segment<3>(RigidBodyState::kPosition) = x.segment<3>(RigidBodyState::kVelocity);

  // Rotating by the normalised quaternion: q v q* / ‖q‖².
  const Eigen::Vector3d force_world = q.normalized() * force_body_n;
  x_dot.segment<3>(RigidBodyState::kVelocity) = force_world / parameters.mass_kg;
  x_dot[RigidBodyState::kVelocity + 2] -= parameters.gravity_mps2;

  // q̇ = ½ q ⊗ (0, ω)
  const double w = q.w();
  const Eigen::Vector3d vector_part = q.vec();
  constexpr int k = RigidBodyState::kQuaternion;
  x_dot[k] = -0.5 * vector_part.dot(omega);
  x_dot.segment<3>(k + 1) = 0.5 * (w * omega + vector_part.cross(omega));

  x_dot.segment<3>(RigidBodyState::kAngularVelocity) =
      parameters.inverse_inertia * (torque_body_nm - omega.cross(parameters.inertia_kgm2 * omega));
}

RigidBodyStateVector make_rigid_body_state(const Eigen::Vector3d& position_m, const Eigen::Vector3d& velocity_mps,
                                           const Eigen::Quaterniond& attitude_quaternion,
                                           const Eigen::Vector3d& angular_velocity_radps) {
  RigidBodyStateVector x;
  x.segment<3>(RigidBodyState::kPosition) = position_m;
  x.segment<3>(RigidBodyState::kVelocity) = velocity_mps;
  set_attitude(x, attitude_quaternion.normalized());
  x.segment<3>(RigidBodyState::kAngularVelocity) = angular_velocity_radps;
  return x;
}

Eigen::Vector3d angular_momentum_world(const RigidBodyParameters& parameters,
                                       const Eigen::Ref<const Eigen::VectorXd>& x) {
  return attitude(x).normalized() * (parameters.inertia_kgm2 * x.segment<3>(RigidBodyState::kAngularVelocity));
}

double rotational_kinetic_energy(const RigidBodyParameters& parameters, const Eigen::Ref<const Eigen::VectorXd>& x) {
  const Eigen::Vector3d omega = x.segment<3>(RigidBodyState::kAngularVelocity);
  return 0.5 * omega.dot(parameters.inertia_kgm2 * omega);
}

}  // namespace trady
