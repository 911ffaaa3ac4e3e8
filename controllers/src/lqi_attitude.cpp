#include "trady/controllers/lqi_attitude.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>
#include <string>

#include "trady/controllers/pseudo_inverse.hpp"

namespace trady {
namespace {

void require_non_negative(const Eigen::Vector3d& v, const char* name) {
  if (!v.allFinite() || (v.array() < 0.0).any()) {
    throw std::invalid_argument(std::string("LqiAttitude: the ") + name + " weights must be finite and ≥ 0");
  }
}

}  // namespace

LqiAttitude::LqiAttitude(const Eigen::Matrix3d& inertia_c_kgm2, const UnitAllocation& q_tran_c,
                         const UnitAllocation& q_rot_c, const LqiWeights& weights, const CareOptions& riccati_options)
    : inertia_c_(inertia_c_kgm2), q_tran_c_(q_tran_c), q_rot_c_(q_rot_c) {
  if (!inertia_c_kgm2.allFinite() ||
      (inertia_c_kgm2 - inertia_c_kgm2.transpose()).norm() > 1e-12 * inertia_c_kgm2.norm()) {
    throw std::invalid_argument("LqiAttitude: the inertia I_C must be finite and symmetric");
  }
  const Eigen::LLT<Eigen::Matrix3d> inertia_factor(inertia_c_kgm2);
  if (inertia_factor.info() != Eigen::Success) {
    throw std::invalid_argument("LqiAttitude: the inertia I_C must be positive definite [kg m²]");
  }
  if (!q_tran_c.allFinite() || !q_rot_c.allFinite()) {
    throw std::invalid_argument("LqiAttitude: Q'_tran and Q'_rot must have finite entries");
  }
  require_non_negative(weights.angle, "angle");
  require_non_negative(weights.rate, "rate");
  require_non_negative(weights.integral, "integral");
  require_non_negative(weights.force, "force");
  if (!(weights.input > 0.0) || !std::isfinite(weights.input)) {
    throw std::invalid_argument(
        "LqiAttitude: the input weight W1 must be finite and > 0 (it makes N positive definite)");
  }
  const PseudoInverse rot_pinv = pseudo_inverse(q_rot_c, 1e-9);
  if (rot_pinv.rank < 3) {
    throw std::invalid_argument("LqiAttitude: Q'_rot has rank " + std::to_string(rot_pinv.rank) +
                                " < 3; the rotors cannot produce torque about every axis");
  }
  q_rot_c_pinv_ = rot_pinv.matrix;

  const Eigen::Matrix<double, 3, kUnitRotors> angular_acceleration = inertia_factor.solve(q_rot_c);
  b_.setZero();
  for (int axis = 0; axis < 3; ++axis) b_.row(2 * axis + 1) = angular_acceleration.row(axis);

  m_.setZero();
  for (int axis = 0; axis < 3; ++axis) {
    m_(2 * axis, 2 * axis) = weights.angle[axis];
    m_(2 * axis + 1, 2 * axis + 1) = weights.rate[axis];
    m_(6 + axis, 6 + axis) = weights.integral[axis];
  }
  n_ = weights.input * Eigen::Matrix4d::Identity() + q_tran_c.transpose() * weights.force.asDiagonal() * q_tran_c;

  care_ = solve_care(state_matrix(), b_, m_, n_, riccati_options);
  k_ = care_.k;
}

Eigen::Matrix<double, kLqiStates, kLqiStates> LqiAttitude::state_matrix() {
  Eigen::Matrix<double, kLqiStates, kLqiStates> a = Eigen::Matrix<double, kLqiStates, kLqiStates>::Zero();
  for (int axis = 0; axis < 3; ++axis) {
    a(2 * axis, 2 * axis + 1) = 1.0;  // d/dt e = ė
    a(6 + axis, 2 * axis) = 1.0;      // d/dt ∫e = e
  }
  return a;
}

Eigen::Matrix<double, kLqiStates, kLqiStates> LqiAttitude::closed_loop_matrix() const {
  return state_matrix() - b_ * k_;
}

double LqiAttitude::stability_margin() const { return -spectral_abscissa(closed_loop_matrix()); }

UnitThrusts LqiAttitude::gyroscopic_compensation(const Eigen::Vector3d& w) const {
  return q_rot_c_pinv_ * w.cross(inertia_c_ * w);
}

}  // namespace trady
