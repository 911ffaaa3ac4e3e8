#include "trady/controllers/fully_actuated_controller.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "trady/controllers/attitude.hpp"
#include "trady/controllers/saturation.hpp"

namespace trady {
namespace {

const std::string kPrefix = "FullyActuatedController: ";

const FullyActuatedModel& validated(const FullyActuatedModel& model) {
  if (!(model.mass_kg > 0.0) || !std::isfinite(model.mass_kg)) {
    throw std::invalid_argument(kPrefix + "the mass must be finite and > 0 kg");
  }
  if (!(model.max_thrust_n > 0.0) || !std::isfinite(model.max_thrust_n)) {
    throw std::invalid_argument(kPrefix + "the rotor thrust limit λ_max must be finite and > 0 N");
  }
  if (model.allocation.cols() == 0) throw std::invalid_argument(kPrefix + "the allocation matrix has no rotors");
  if (!model.allocation.allFinite()) throw std::invalid_argument(kPrefix + "the allocation matrix must be finite");
  const Eigen::Matrix3d& inertia = model.inertia_kgm2;
  if (!inertia.allFinite() || (inertia - inertia.transpose()).norm() > 1e-12 * inertia.norm() ||
      Eigen::LLT<Eigen::Matrix3d>(inertia).info() != Eigen::Success) {
    throw std::invalid_argument(kPrefix + "the inertia must be symmetric positive definite [kg m²]");
  }
  return model;
}

const PidGains& three_axes(const PidGains& gains, const char* which) {
  if (gains.kp.size() != 3) {
    throw std::invalid_argument(kPrefix + "the " + which + " PID needs 3 axes, got " + std::to_string(gains.kp.size()));
  }
  return gains;
}

}  // namespace

PidGains FullyActuatedGains::default_position_gains() {
  PidGains gains;
  gains.kp = Eigen::Vector3d(4.0, 4.0, 4.0);
  gains.ki = Eigen::Vector3d(2.0, 2.0, 2.0);
  gains.kd = Eigen::Vector3d(3.0, 3.0, 3.0);
  gains.integral_limit = Eigen::Vector3d(2.0, 2.0, 2.0 * 9.81);
  return gains;
}

PidGains FullyActuatedGains::default_attitude_gains() {
  PidGains gains;
  gains.kp = Eigen::Vector3d(60.0, 60.0, 30.0);
  gains.ki = Eigen::Vector3d(40.0, 40.0, 15.0);
  gains.kd = Eigen::Vector3d(12.0, 12.0, 10.0);
  gains.integral_limit = Eigen::Vector3d::Constant(10.0);
  return gains;
}

FullyActuatedController::FullyActuatedController(const FullyActuatedModel& model, const FullyActuatedGains& gains,
                                                 double period_s, RotorSlice slice)
    : model_(validated(model)),
      position_pid_(three_axes(gains.position, "position"), period_s),
      attitude_pid_(three_axes(gains.attitude, "attitude"), period_s) {
  const int n = static_cast<int>(model.allocation.cols());
  if (slice.count == -1) slice.count = n - slice.first;
  if (slice.first < 0 || slice.count < 1 || slice.first + slice.count > n) {
    throw std::invalid_argument(kPrefix + "the rotor slice [" + std::to_string(slice.first) + ", " +
                                std::to_string(slice.first + slice.count) + ") does not lie within the " +
                                std::to_string(n) + " rotors");
  }
  first_ = slice.first;
  count_ = slice.count;
  if (!(gains.pseudo_inverse_tolerance >= 0.0)) {
    throw std::invalid_argument(kPrefix + "the pseudo-inverse tolerance must be ≥ 0");
  }
  Eigen::Matrix<double, 6, 6> row_scale = Eigen::Matrix<double, 6, 6>::Identity();
  if (gains.scaling == AllocationScaling::kNormalised) {
    row_scale.topLeftCorner<3, 3>() /= model.mass_kg;
    row_scale.bottomRightCorner<3, 3>() = model.inertia_kgm2.inverse();
  }
  const Eigen::MatrixXd scaled = row_scale * model.allocation;
  pinv_ = pseudo_inverse(scaled, gains.pseudo_inverse_tolerance);
  if (pinv_.rank < 6) {
    throw std::invalid_argument(kPrefix + "the allocation matrix has rank " + std::to_string(pinv_.rank) +
                                " < 6 at tolerance " + std::to_string(gains.pseudo_inverse_tolerance) +
                                "; this body is not fully actuated (use the under-actuated controller)");
  }
  allocation_inverse_ = pinv_.matrix * row_scale;
}

FullyActuatedOutput FullyActuatedController::update(const EstimatedState& estimate, const FullyActuatedTarget& target) {
  if (!estimate.position_m.allFinite() || !estimate.velocity_mps.allFinite() ||
      !estimate.attitude.coeffs().allFinite() || !estimate.body_rate_radps.allFinite() ||
      !(estimate.attitude.norm() > 0.0)) {
    throw std::invalid_argument(
        "FullyActuatedController::update: the state estimate has a non-finite entry or a "
        "zero quaternion");
  }
  if (!target.position_m.allFinite() || !target.velocity_mps.allFinite() || !target.roll_pitch_yaw_rad.allFinite()) {
    throw std::invalid_argument("FullyActuatedController::update: the target has a non-finite entry");
  }
  FullyActuatedOutput out;
  const Eigen::Matrix3d rotation_wb = estimate.attitude.normalized().toRotationMatrix();
  const Eigen::Vector3d& w = estimate.body_rate_radps;

  const Eigen::Vector3d position_error = target.position_m - estimate.position_m;
  const Eigen::Vector3d velocity_error = target.velocity_mps - estimate.velocity_mps;
  out.force_world_n = model_.mass_kg * Eigen::Vector3d(position_pid_.update(position_error, velocity_error));
  out.force_body_n = rotation_wb.transpose() * out.force_world_n;

  out.attitude_error_rad = euler_error(target.roll_pitch_yaw_rad, roll_pitch_yaw(rotation_wb));
  const Eigen::Vector3d angular_accel = attitude_pid_.update(out.attitude_error_rad, -w);
  out.torque_body_nm = model_.inertia_kgm2 * angular_accel + w.cross(model_.inertia_kgm2 * w);

  Eigen::Matrix<double, 6, 1> wrench;
  wrench << out.force_body_n, out.torque_body_nm;
  out.unclipped_thrusts_n = allocation_inverse_.middleRows(first_, count_) * wrench;
  out.thrusts_n = out.unclipped_thrusts_n;
  const SaturationReport report = saturate(out.thrusts_n, model_.max_thrust_n);
  out.clipped_rotors = report.clipped_rotors;
  out.max_clip_n = report.max_clip_n;
  out.total_clip_n = report.total_clip_n;
  return out;
}

void FullyActuatedController::reset() {
  position_pid_.reset();
  attitude_pid_.reset();
}

ControllerIntegrals FullyActuatedController::export_integrals() const {
  ControllerIntegrals out;
  out.position_accel_mps2 = position_pid_.integral_term();
  out.attitude_torque_nm = model_.inertia_kgm2 * Eigen::Vector3d(attitude_pid_.integral_term());
  out.position_ki = position_pid_.ki();
  return out;
}

void FullyActuatedController::import_integrals(const ControllerIntegrals& integrals) {
  if (!integrals.position_accel_mps2.allFinite() || !integrals.attitude_torque_nm.allFinite()) {
    throw std::invalid_argument("FullyActuatedController::import_integrals: the integrals must be finite");
  }
  position_pid_.set_integral_term(integrals.position_accel_mps2);
  attitude_pid_.set_integral_term(model_.inertia_kgm2.llt().solve(integrals.attitude_torque_nm));
}

}  // namespace trady
