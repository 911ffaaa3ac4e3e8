#pragma once
// Rigid-body dynamics in the world frame with a unit-quaternion attitude
// (equation:translation, equation:rotation).
//
// State layout (13 entries, RigidBodyState):
//   [0, 3)   r    position of the CoG in {W} [m]
//   [3, 6)   v    velocity of the CoG in {W} [m/s]
//   [6, 10)  q    attitude (w, x, y, z), unit quaternion mapping {CoG} vectors to {W} (R = R(q))
//   [10, 13) ω    angular velocity in {CoG} [rad/s]
// {W} has z up; gravity is (0, 0, −g).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "trady/dynamics/constants.hpp"

namespace trady {

/// Offsets and size of the 13-entry rigid-body state (see the file comment).
struct RigidBodyState {
  static constexpr int kPosition = 0;
  static constexpr int kVelocity = 3;
  static constexpr int kQuaternion = 6;  ///< w at 6, then x, y, z
  static constexpr int kAngularVelocity = 10;
  static constexpr int kSize = 13;
};

/// A 13-entry state vector in the RigidBodyState layout.
using RigidBodyStateVector = Eigen::Matrix<double, RigidBodyState::kSize, 1>;

/// Mass [kg], inertia about the CoG in {CoG} [kg m²] and its inverse, gravity [m/s²].
/// Build with make_rigid_body_parameters() so that the inverse is computed and checked once.
struct RigidBodyParameters {
  double mass_kg = 1.0;
  Eigen::Matrix3d inertia_kgm2 = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d inverse_inertia = Eigen::Matrix3d::Identity();
  double gravity_mps2 = kGravity_mps2;
};

/// Checked parameters. @throws std::invalid_argument for m ≤ 0, g < 0, or an inertia that is not
/// symmetric positive definite.
RigidBodyParameters make_rigid_body_parameters(double mass_kg, const Eigen::Matrix3d& inertia_kgm2,
                                               double gravity_mps2 = kGravity_mps2);

/// ẋ for state x under a body-frame force f [N] and torque τ [N·m] about the CoG:
///   ṙ = v,  m v̇ = R f + (0, 0, −m g)                       (equation:translation)
///   q̇ = ½ q ⊗ (0, ω)
///   I ω̇ = τ − ω × I ω                                      (equation:rotation)
/// τ is the total torque; add the counter torque σ f there if it is modelled (Wrench does).
/// The quaternion is used as given (R(q/‖q‖)); its derivative keeps ‖q‖ constant to first order.
/// Pure, allocation-free; x and x_dot must both have 13 entries and must not alias.
void rigid_body_derivative(const RigidBodyParameters& parameters, const Eigen::Ref<const Eigen::VectorXd>& x,
                           const Eigen::Vector3d& force_body_n, const Eigen::Vector3d& torque_body_nm,
                           Eigen::Ref<Eigen::VectorXd> x_dot);

/// The attitude quaternion stored in x (not renormalised).
Eigen::Quaterniond attitude(const Eigen::Ref<const Eigen::VectorXd>& x);
/// Writes q into x's attitude slot.
void set_attitude(Eigen::Ref<Eigen::VectorXd> x, const Eigen::Quaterniond& q);
/// Scales x's quaternion to unit length (call after each integrator step). Leaves a zero quaternion
/// as the identity. Returns the norm found before scaling.
double normalize_attitude(Eigen::Ref<Eigen::VectorXd> x);

/// A state from its parts: position [m], velocity [m/s], attitude, body rate [rad/s].
RigidBodyStateVector make_rigid_body_state(const Eigen::Vector3d& position_m,
                                           const Eigen::Vector3d& velocity_mps = Eigen::Vector3d::Zero(),
                                           const Eigen::Quaterniond& attitude = Eigen::Quaterniond::Identity(),
                                           const Eigen::Vector3d& angular_velocity_radps = Eigen::Vector3d::Zero());

/// Angular momentum in {W} about the CoG [kg m²/s]: R(q) I ω.
Eigen::Vector3d angular_momentum_world(const RigidBodyParameters& parameters,
                                       const Eigen::Ref<const Eigen::VectorXd>& x);
/// Rotational kinetic energy ½ ωᵀ I ω [J].
double rotational_kinetic_energy(const RigidBodyParameters& parameters, const Eigen::Ref<const Eigen::VectorXd>& x);

}  // namespace trady
