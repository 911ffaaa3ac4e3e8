#include "trady/controllers/under_actuated_controller.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "trady/controllers/attitude.hpp"
#include "trady/controllers/saturation.hpp"

namespace trady {
namespace {

bool is_rotation(const Eigen::Matrix3d& r) {
  return r.allFinite() && (r.transpose() * r - Eigen::Matrix3d::Identity()).norm() < 1e-9 &&
         std::abs(r.determinant() - 1.0) < 1e-9;
}

const UnderActuatedModel& validated(const UnderActuatedModel& model) {
  const std::string prefix = "UnderActuatedController: ";
  if (!(model.mass_kg > 0.0) || !std::isfinite(model.mass_kg)) {
    throw std::invalid_argument(prefix + "the mass must be finite and > 0 kg");
  }
  if (!(model.gravity_mps2 > 0.0) || !std::isfinite(model.gravity_mps2)) {
    throw std::invalid_argument(prefix + "gravity must be finite and > 0 m/s²");
  }
  if (!(model.max_thrust_n > 0.0) || !std::isfinite(model.max_thrust_n)) {
    throw std::invalid_argument(prefix + "the rotor thrust limit λ_max must be finite and > 0 N");
  }
  if (!is_rotation(model.rotation_c)) {
    throw std::invalid_argument(prefix + "R_C (rotation_c) must be a rotation matrix (orthonormal, det +1)");
  }
  if (!model.static_thrust_n.allFinite() || !model.q_tran_c.allFinite() || !model.q_rot_c.allFinite()) {
    throw std::invalid_argument(prefix + "λ_s, Q'_tran and Q'_rot must have finite entries");
  }
  if (!(model.static_thrust_n.array() > 0.0).all()) {
    throw std::invalid_argument(prefix + "every entry of the static thrust λ_s must be > 0 N");
  }
  return model;
}

Eigen::Matrix3d inertia_in_c(const UnderActuatedModel& m) {
  return m.rotation_c * m.inertia_kgm2 * m.rotation_c.transpose();
}

const UnderActuatedGains& validated(const UnderActuatedGains& gains) {
  const std::string prefix = "UnderActuatedController: ";
  if (gains.position.kp.size() != 3) {
    throw std::invalid_argument(prefix + "the position PID needs 3 axes (x, y, z), got " +
                                std::to_string(gains.position.kp.size()));
  }
  if (!(gains.max_target_tilt_rad > 0.0 && gains.max_target_tilt_rad < 0.5 * std::numbers::pi)) {
    throw std::invalid_argument(prefix + "max_target_tilt_rad must lie in (0, π/2), got " +
                                std::to_string(gains.max_target_tilt_rad));
  }
  if (!(gains.attitude_period_s >= 0.0) || !std::isfinite(gains.attitude_period_s)) {
    throw std::invalid_argument(prefix + "attitude_period_s must be finite and ≥ 0 s (0: the position period)");
  }
  if (!(gains.attitude_integral_limit_rad_s.array() > 0.0).all() || !gains.attitude_integral_limit_rad_s.allFinite()) {
    throw std::invalid_argument(prefix + "attitude_integral_limit_rad_s must be finite and > 0 on every axis");
  }
  return gains;
}

void require_finite(const EstimatedState& s) {
  if (!s.position_m.allFinite() || !s.velocity_mps.allFinite() || !s.attitude.coeffs().allFinite() ||
      !s.body_rate_radps.allFinite() || !(s.attitude.norm() > 0.0)) {
    throw std::invalid_argument(
        "UnderActuatedController::update: the state estimate has a non-finite entry or a "
        "zero quaternion");
  }
}

void require_finite(const UnderActuatedTarget& t) {
  if (!t.position_m.allFinite() || !t.velocity_mps.allFinite() || !std::isfinite(t.yaw_rad) ||
      !t.level_roll_pitch_rad.allFinite()) {
    throw std::invalid_argument("UnderActuatedController::update: the target has a non-finite entry");
  }
}

}  // namespace

PidGains UnderActuatedGains::default_position_gains() {
  PidGains gains;
  gains.kp = Eigen::Vector3d(3.0, 3.0, 4.0);
  gains.ki = Eigen::Vector3d(1.0, 1.0, 2.0);
  gains.kd = Eigen::Vector3d(2.5, 2.5, 3.0);
  gains.integral_limit = Eigen::Vector3d(2.0, 2.0, 2.0 * 9.81);
  return gains;
}

UnderActuatedController::UnderActuatedController(const UnderActuatedModel& model, const UnderActuatedGains& gains,
                                                 double period_s)
    : model_(validated(model)),
      gains_(validated(gains)),
      position_pid_(gains.position, period_s),
      lqi_(inertia_in_c(model), model.q_tran_c, model.q_rot_c, gains.attitude, gains.riccati),
      attitude_period_s_(gains.attitude_period_s > 0.0 ? gains.attitude_period_s : period_s) {}

UnderActuatedOutput UnderActuatedController::update(const EstimatedState& estimate, const UnderActuatedTarget& target) {
  update_position(estimate, target);
  return attitude_stage(estimate, period_s());
}

UnderActuatedOutput UnderActuatedController::update_attitude(const EstimatedState& estimate) {
  require_finite(estimate);
  return attitude_stage(estimate, attitude_period_s_);
}

UnderActuatedCommand UnderActuatedController::update_position(const EstimatedState& estimate,
                                                              const UnderActuatedTarget& target) {
  require_finite(estimate);
  require_finite(target);
  UnderActuatedCommand& cmd = command_;
  const Eigen::Matrix3d rotation_wc = estimate.attitude.normalized().toRotationMatrix() * model_.rotation_c.transpose();
  const double yaw_c = roll_pitch_yaw(rotation_wc).z();

  // 1. Position PID → desired force in {W} (equation:des_f).
  const Eigen::Vector3d position_error = target.position_m - estimate.position_m;
  const Eigen::Vector3d velocity_error = target.velocity_mps - estimate.velocity_mps;
  cmd.desired_force_world_n = model_.mass_kg * Eigen::Vector3d(position_pid_.update(position_error, velocity_error));

  // 2. Target roll and pitch from the force in the heading frame (equation:theta, equation:phi).
  const Eigen::Vector3d f_heading =
      Eigen::AngleAxisd(yaw_c, Eigen::Vector3d::UnitZ()).inverse() * cmd.desired_force_world_n;
  const double tilt = gains_.max_target_tilt_rad;
  const double roll_target =
      target.level_roll_pitch_rad.x() +
      std::clamp(std::atan2(-f_heading.y(), std::hypot(f_heading.x(), f_heading.z())), -tilt, tilt);
  const double pitch_target =
      target.level_roll_pitch_rad.y() + std::clamp(std::atan2(f_heading.x(), f_heading.z()), -tilt, tilt);
  cmd.target_roll_pitch_yaw_rad = Eigen::Vector3d(roll_target, pitch_target, wrap_angle(target.yaw_rad));

  // 3. Collective force along the {C} z axis and its thrusts along λ_s (equation:lambda_z).
  cmd.collective_force_n = rotation_wc.col(2).dot(cmd.desired_force_world_n);
  cmd.collective_thrusts_n = (cmd.collective_force_n * collective_gain()) * model_.static_thrust_n;
  return cmd;
}

UnderActuatedOutput UnderActuatedController::attitude_stage(const EstimatedState& estimate, double step_s) {
  UnderActuatedOutput out;
  out.desired_force_world_n = command_.desired_force_world_n;
  out.collective_force_n = command_.collective_force_n;
  out.collective_thrusts_n = command_.collective_thrusts_n;
  out.target_roll_pitch_yaw_rad = command_.target_roll_pitch_yaw_rad;

  const Eigen::Matrix3d rotation_wc = estimate.attitude.normalized().toRotationMatrix() * model_.rotation_c.transpose();
  const Eigen::Vector3d rate_c = model_.rotation_c * estimate.body_rate_radps;

  // 4. LQI attitude loop (equation:state_func).
  const Eigen::Vector3d error = euler_error(out.target_roll_pitch_yaw_rad, roll_pitch_yaw(rotation_wc));
  attitude_integral_ = (attitude_integral_ + error * step_s)
                           .cwiseMax(-gains_.attitude_integral_limit_rad_s)
                           .cwiseMin(gains_.attitude_integral_limit_rad_s);
  LqiState& x = out.attitude_state;
  for (int axis = 0; axis < 3; ++axis) {
    x[2 * axis] = error[axis];
    x[2 * axis + 1] = -rate_c[axis];
    x[6 + axis] = attitude_integral_[axis];
  }
  out.rotational_thrusts_n = lqi_.rotational_thrust(x, rate_c);
  out.desired_torque_c_nm = model_.q_rot_c * out.rotational_thrusts_n;

  // 5. Sum and saturate.
  out.unclipped_thrusts_n = out.collective_thrusts_n + out.rotational_thrusts_n;
  out.thrusts_n = out.unclipped_thrusts_n;
  const SaturationReport report = saturate(out.thrusts_n, model_.max_thrust_n);
  out.clipped_rotors = report.clipped_rotors;
  out.max_clip_n = report.max_clip_n;
  out.total_clip_n = report.total_clip_n;
  return out;
}

double UnderActuatedController::collective_gain() const {
  return gains_.z_allocation == UnitZAllocation::kAsFlown ? 1.0 / model_.static_thrust_n.sum()
                                                          : 1.0 / (model_.mass_kg * model_.gravity_mps2);
}

const char* to_string(UnitZAllocation allocation) {
  return allocation == UnitZAllocation::kAsFlown ? "as_flown" : "equation";
}

void UnderActuatedController::reset() {
  position_pid_.reset();
  attitude_integral_.setZero();
  command_ = UnderActuatedCommand{};
}

void UnderActuatedController::set_attitude_integral(const Eigen::Vector3d& integral_rad_s) {
  if (!integral_rad_s.allFinite()) {
    throw std::invalid_argument("UnderActuatedController: the attitude integral must be finite");
  }
  attitude_integral_ =
      integral_rad_s.cwiseMax(-gains_.attitude_integral_limit_rad_s).cwiseMin(gains_.attitude_integral_limit_rad_s);
}

ControllerIntegrals UnderActuatedController::export_integrals() const {
  ControllerIntegrals out;
  out.position_accel_mps2 = position_integral_term();
  out.position_ki = position_pid_.ki();
  const Eigen::Vector3d torque_c = model_.q_rot_c * (lqi_.integral_gain() * attitude_integral_);
  out.attitude_torque_nm = model_.rotation_c.transpose() * torque_c;
  return out;
}

void UnderActuatedController::import_integrals(const ControllerIntegrals& integrals) {
  if (!integrals.position_accel_mps2.allFinite() || !integrals.attitude_torque_nm.allFinite()) {
    throw std::invalid_argument("UnderActuatedController::import_integrals: the integrals must be finite");
  }
  set_position_integral_term(integrals.position_accel_mps2);
  const Eigen::Matrix3d torque_per_integral = model_.q_rot_c * lqi_.integral_gain();
  const Eigen::Vector3d torque_c = model_.rotation_c * integrals.attitude_torque_nm;
  set_attitude_integral(torque_per_integral.colPivHouseholderQr().solve(torque_c));
}

}  // namespace trady
