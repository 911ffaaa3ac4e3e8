#include "trady/dynamics/rigid_coupling.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace trady {
namespace {

using State = RigidBodyState;

// The checked, normalised attitude of a 13-entry state; `where` is "function: argument".
Eigen::Quaterniond checked_attitude(const Eigen::Ref<const Eigen::VectorXd>& x, const std::string& where) {
  if (x.size() != State::kSize) {
    throw std::invalid_argument(where + " must have " + std::to_string(State::kSize) +
                                " entries (RigidBodyState layout), got " + std::to_string(x.size()));
  }
  if (!x.allFinite()) {
    throw std::invalid_argument(where + " has a non-finite entry (NaN or infinity)");
  }
  const Eigen::Quaterniond q = attitude(x);
  if (!(q.norm() > 1e-12)) {
    throw std::invalid_argument(where + ": the attitude quaternion is zero; give a unit quaternion (w, x, y, z)");
  }
  return q.normalized();
}

void check_pose(const Eigen::Isometry3d& pose, const std::string& where) {
  const Eigen::Matrix3d rotation = pose.linear();
  if (!pose.matrix().allFinite() || (rotation.transpose() * rotation - Eigen::Matrix3d::Identity()).norm() > 1e-9 ||
      !(rotation.determinant() > 0.0)) {
    throw std::invalid_argument(where +
                                " must be a finite proper rigid transform (orthonormal rotation with determinant +1)");
  }
}

void check_part(const RigidBodyParameters& part, const std::string& where) {
  if (!(part.mass_kg > 0.0) || !std::isfinite(part.mass_kg)) {
    throw std::invalid_argument(where + ".mass_kg must be a finite value > 0 [kg], got " +
                                std::to_string(part.mass_kg));
  }
  if (!part.inertia_kgm2.allFinite()) {
    throw std::invalid_argument(where + ".inertia_kgm2 must be finite [kg m^2]");
  }
}

Eigen::Vector3d position(const Eigen::Ref<const Eigen::VectorXd>& x) { return x.segment<3>(State::kPosition); }
Eigen::Vector3d velocity(const Eigen::Ref<const Eigen::VectorXd>& x) { return x.segment<3>(State::kVelocity); }
Eigen::Vector3d angular_velocity(const Eigen::Ref<const Eigen::VectorXd>& x) {
  return x.segment<3>(State::kAngularVelocity);
}

// The rotation angle [rad] in [0, π] between two unit quaternions (either sign).
double angle_between(const Eigen::Quaterniond& p, const Eigen::Quaterniond& q) {
  const Eigen::Quaterniond relative = p.conjugate() * q;
  return 2.0 * std::atan2(relative.vec().norm(), std::abs(relative.w()));
}

}  // namespace

RigidBodyStateVector merge_rigid_bodies(const RigidBodyParameters& part_a, const Eigen::Ref<const Eigen::VectorXd>& a,
                                        const Eigen::Isometry3d& pose_a, const RigidBodyParameters& part_b,
                                        const Eigen::Ref<const Eigen::VectorXd>& b, const Eigen::Isometry3d& pose_b,
                                        const RigidBodyParameters& combined) {
  const std::string fn = "merge_rigid_bodies: ";
  const Eigen::Quaterniond q_a = checked_attitude(a, fn + "a");
  const Eigen::Quaterniond q_b = checked_attitude(b, fn + "b");
  check_pose(pose_a, fn + "pose_a");
  check_pose(pose_b, fn + "pose_b");
  check_part(part_a, fn + "part_a");
  check_part(part_b, fn + "part_b");
  check_part(combined, fn + "combined");

  const double m_a = part_a.mass_kg;
  const double m_b = part_b.mass_kg;
  const double total_mass = m_a + m_b;
  if (std::abs(combined.mass_kg - total_mass) > 1e-9 * total_mass) {
    throw std::invalid_argument(fn + "combined.mass_kg (" + std::to_string(combined.mass_kg) +
                                " kg) must equal part_a.mass_kg + part_b.mass_kg (" + std::to_string(total_mass) +
                                " kg)");
  }
  const Eigen::Vector3d first_moment = m_a * pose_a.translation() + m_b * pose_b.translation();
  const double moment_scale = m_a * pose_a.translation().norm() + m_b * pose_b.translation().norm();
  if (first_moment.norm() > 1e-9 * moment_scale) {
    throw std::invalid_argument(fn +
                                "pose_a and pose_b must place the combined CoG at the origin of the combined frame "
                                "(m_a t_a + m_b t_b = 0), got a first moment of " +
                                std::to_string(first_moment.norm()) + " kg m");
  }
  const Eigen::LLT<Eigen::Matrix3d> inertia(combined.inertia_kgm2);
  if (inertia.info() != Eigen::Success) {
    throw std::invalid_argument(fn + "combined.inertia_kgm2 must be symmetric positive definite [kg m^2]");
  }

  // Translation: the centre of mass and its velocity.
  const Eigen::Vector3d r_c = (m_a * position(a) + m_b * position(b)) / total_mass;
  const Eigen::Vector3d v_c = (m_a * velocity(a) + m_b * velocity(b)) / total_mass;

  // Attitude: the mass-weighted mean of the attitudes the two parts imply for the combined body.
  const Eigen::Quaterniond q_from_a = q_a * Eigen::Quaterniond(pose_a.linear()).normalized().conjugate();
  Eigen::Quaterniond q_from_b = q_b * Eigen::Quaterniond(pose_b.linear()).normalized().conjugate();
  if (q_from_a.coeffs().dot(q_from_b.coeffs()) < 0.0) {
    q_from_b.coeffs() = -q_from_b.coeffs();
  }
  Eigen::Quaterniond q_c;
  q_c.coeffs() = m_a * q_from_a.coeffs() + m_b * q_from_b.coeffs();  // norm ≥ √(m_a² + m_b²) > 0
  q_c.normalize();

  // Rotation: the total angular momentum about the combined CoG, in {W}.
  const Eigen::Matrix3d rotation_a = q_a.toRotationMatrix();
  const Eigen::Matrix3d rotation_b = q_b.toRotationMatrix();
  const Eigen::Vector3d momentum =
      rotation_a * (part_a.inertia_kgm2 * angular_velocity(a)) + m_a * (position(a) - r_c).cross(velocity(a) - v_c) +
      rotation_b * (part_b.inertia_kgm2 * angular_velocity(b)) + m_b * (position(b) - r_c).cross(velocity(b) - v_c);
  const Eigen::Vector3d omega_c = inertia.solve(q_c.toRotationMatrix().transpose() * momentum);

  return make_rigid_body_state(r_c, v_c, q_c, omega_c);
}

RigidBodyStateVector part_state(const Eigen::Ref<const Eigen::VectorXd>& body, const Eigen::Isometry3d& pose) {
  const Eigen::Quaterniond q = checked_attitude(body, "part_state: body");
  check_pose(pose, "part_state: pose");
  const Eigen::Matrix3d rotation = q.toRotationMatrix();
  const Eigen::Vector3d offset_world = rotation * pose.translation();
  const Eigen::Vector3d omega = angular_velocity(body);
  const Eigen::Quaterniond q_part = (q * Eigen::Quaterniond(pose.linear()).normalized()).normalized();
  return make_rigid_body_state(position(body) + offset_world, velocity(body) + (rotation * omega).cross(offset_world),
                               q_part, pose.linear().transpose() * omega);
}

RigidBodyStateVector body_state_from_part(const Eigen::Ref<const Eigen::VectorXd>& part,
                                          const Eigen::Isometry3d& pose) {
  const Eigen::Quaterniond q = checked_attitude(part, "body_state_from_part: part");
  check_pose(pose, "body_state_from_part: pose");
  const Eigen::Quaterniond q_body = (q * Eigen::Quaterniond(pose.linear()).normalized().conjugate()).normalized();
  const Eigen::Matrix3d rotation = q_body.toRotationMatrix();
  const Eigen::Vector3d omega = pose.linear() * angular_velocity(part);
  const Eigen::Vector3d offset_world = rotation * pose.translation();
  return make_rigid_body_state(position(part) - offset_world, velocity(part) - (rotation * omega).cross(offset_world),
                               q_body, omega);
}

CaptureMisfit capture_misfit(const Eigen::Ref<const Eigen::VectorXd>& a, const Eigen::Isometry3d& pose_a,
                             const Eigen::Ref<const Eigen::VectorXd>& b, const Eigen::Isometry3d& pose_b,
                             const Eigen::Ref<const Eigen::VectorXd>& merged) {
  const std::string fn = "capture_misfit: ";
  const Eigen::Quaterniond q_a = checked_attitude(a, fn + "a");
  const Eigen::Quaterniond q_b = checked_attitude(b, fn + "b");
  checked_attitude(merged, fn + "merged");
  check_pose(pose_a, fn + "pose_a");
  check_pose(pose_b, fn + "pose_b");
  const RigidBodyStateVector rigid_a = part_state(merged, pose_a);
  const RigidBodyStateVector rigid_b = part_state(merged, pose_b);
  return {std::max((position(a) - position(rigid_a)).norm(), (position(b) - position(rigid_b)).norm()),
          std::max(angle_between(q_a, attitude(rigid_a)), angle_between(q_b, attitude(rigid_b)))};
}

}  // namespace trady
