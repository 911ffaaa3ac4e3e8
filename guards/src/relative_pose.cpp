#include "trady/guards/relative_pose.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace trady {
namespace {

// Angle in (−π, π] [rad]; kept private so that guards/ does not export a second wrap function.
double wrap_to_pi(double angle_rad) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  double wrapped = std::fmod(angle_rad + std::numbers::pi, kTwoPi);
  if (wrapped <= 0.0) wrapped += kTwoPi;
  return wrapped - std::numbers::pi;
}

Eigen::Quaterniond checked_unit(const Eigen::Quaterniond& q, const char* field) {
  const double norm = q.norm();
  if (!std::isfinite(norm) || std::abs(norm - 1.0) > kUnitQuaternionTolerance) {
    throw std::invalid_argument(std::string("relative_pose: ") + field +
                                " must be a unit quaternion (|‖q‖ − 1| ≤ 1e-6), got ‖q‖ = " + std::to_string(norm));
  }
  return q.normalized();
}

void check_finite(const Eigen::Vector3d& v, const char* field) {
  if (!v.allFinite()) {
    throw std::invalid_argument(std::string("relative_pose: ") + field + " must be finite in every component");
  }
}

}  // namespace

RelativePose relative_pose(const FramePose& reference, const FramePose& other) {
  check_finite(reference.position_m, "reference.position_m");
  check_finite(other.position_m, "other.position_m");
  const Eigen::Quaterniond q_wf = checked_unit(reference.orientation, "reference.orientation");
  const Eigen::Quaterniond q_wm = checked_unit(other.orientation, "other.orientation");

  const Eigen::Matrix3d r_wf = q_wf.toRotationMatrix();
  const Eigen::Matrix3d r_fm = (q_wf.conjugate() * q_wm).toRotationMatrix();

  RelativePose out;
  out.position_m = r_wf.transpose() * (other.position_m - reference.position_m);
  // Z-Y-X: R = R_z(ψ) R_y(θ) R_x(φ) ⇒ R(1,0) = sin ψ cos θ, R(0,0) = cos ψ cos θ.
  out.yaw_rad = wrap_to_pi(std::atan2(r_fm(1, 0), r_fm(0, 0)));
  return out;
}

double relative_yaw_error(double yaw_rad, double target_yaw_rad) {
  if (!std::isfinite(yaw_rad) || !std::isfinite(target_yaw_rad)) {
    throw std::invalid_argument("relative_yaw_error: yaw_rad and target_yaw_rad must be finite, got " +
                                std::to_string(yaw_rad) + " and " + std::to_string(target_yaw_rad));
  }
  return wrap_to_pi(yaw_rad - target_yaw_rad);
}

}  // namespace trady
