#pragma once
// Capture (merge) and release (split) of two rigid bodies: the state jumps at docking and undocking.
//
// Each part i has a 13-entry state x_i in the RigidBodyState layout (newton_euler.hpp) and a pose
// P_i = (R_i, p_i): the part's {CoG} frame expressed in the combined body's {CoG} frame, so that
// m_a p_a + m_b p_b = 0 (the combined frame's origin is the combined centre of mass).
//
// Capture is perfectly inelastic: whatever the parts' relative velocity, the combined body carries
// exactly their total linear momentum and their total angular momentum about the combined CoG. The
// pose error at capture (the parts are never exactly in the rigid configuration) is taken up by the
// drogue; capture_misfit() reports how large it was.
//
// Release is the inverse kinematic map: a part rigidly attached to a body moves with it
// (part_state()), so splitting right after merging returns the parts' rigid-configuration states.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "trady/dynamics/newton_euler.hpp"

namespace trady {

/// The combined body's state after a perfectly inelastic capture of part a and part b.
///
/// - a, b: the parts' 13-entry states; their quaternions are normalised before use.
/// - pose_a, pose_b: each part's {CoG} frame in the combined {CoG} frame (proper rigid transforms
///   whose translations satisfy m_a t_a + m_b t_b = 0 within 1e-9 relative).
/// - part_a, part_b, combined: mass [kg] and inertia about the CoG in the body frame [kg m²];
///   combined.mass_kg must equal part_a.mass_kg + part_b.mass_kg (1e-9 relative). combined's inertia
///   must be positive definite; it is not required to match the parts (a mechanism may add mass
///   distribution of its own), but the round trip with part_state() is exact only when it does
///   (parallel-axis theorem, e.g. AssembledModel::body from assemble()).
///
/// With M = m_a + m_b:
///   r_c = (m_a r_a + m_b r_b) / M,   v_c = (m_a v_a + m_b v_b) / M
///   q_c = normalise(m_a q_ca + m_b q_cb), q_ci = q_i ⊗ q(R_i)⁻¹ (q_cb sign-aligned with q_ca; the
///         result keeps q_ca's sign)
///   L = Σ R(q_i) I_i ω_i + m_i (r_i − r_c) × (v_i − v_c)          (about r_c, in {W}) [kg m²/s]
///   ω_c = I_c⁻¹ R(q_c)ᵀ L                                          (i.e. ω_W = (R I_c Rᵀ)⁻¹ L, in {CoG})
/// so linear and angular momentum are conserved to rounding.
/// @throws std::invalid_argument naming the argument: a state without 13 finite entries or with a zero
///         quaternion, a pose that is not a finite proper rigid transform, inconsistent poses or masses,
///         a non-positive mass, or a combined inertia that is not positive definite.
RigidBodyStateVector merge_rigid_bodies(const RigidBodyParameters& part_a, const Eigen::Ref<const Eigen::VectorXd>& a,
                                        const Eigen::Isometry3d& pose_a, const RigidBodyParameters& part_b,
                                        const Eigen::Ref<const Eigen::VectorXd>& b, const Eigen::Isometry3d& pose_b,
                                        const RigidBodyParameters& combined);

/// The state of a part rigidly attached to a body, its {CoG} frame at `pose` (R_p, p) in the body's
/// {CoG} frame (R = R(q) from the body's normalised quaternion):
///   r = r_body + R p [m],   v = v_body + (R ω) × (R p) [m/s],
///   q = q_body ⊗ q(R_p),    ω = R_pᵀ ω_body (in the part's {CoG}) [rad/s].
/// @throws std::invalid_argument for a body state without 13 finite entries or with a zero quaternion,
///         or a pose that is not a finite proper rigid transform.
RigidBodyStateVector part_state(const Eigen::Ref<const Eigen::VectorXd>& body, const Eigen::Isometry3d& pose);

/// The inverse of part_state(): the state of the body a part is rigidly attached to, from the part's
/// state (e.g. what a unit of a docked pair infers about the pair from its own sensors):
///   q_body = q ⊗ q(R_p)⁻¹,  ω_body = R_p ω,  r_body = r − R_body p,  v_body = v − (R_body ω_body) × (R_body p).
/// @throws std::invalid_argument as part_state() does.
RigidBodyStateVector body_state_from_part(const Eigen::Ref<const Eigen::VectorXd>& part, const Eigen::Isometry3d& pose);

/// How far the parts were from the rigid configuration of a body state (a diagnostic for capture).
struct CaptureMisfit {
  double position_m = 0.0;  ///< max over the parts of ‖r_i − r_i,rigid‖ [m]
  double angle_rad = 0.0;   ///< max over the parts of the rotation angle between q_i and q_i,rigid, in [0, π] [rad]
};

/// The misfit of parts a and b against `merged` (usually merge_rigid_bodies()'s result), where the
/// rigid-configuration states are part_state(merged, pose_i). Velocities are not compared: a
/// perfectly inelastic capture absorbs any relative velocity.
/// @throws std::invalid_argument as part_state() does, naming the argument.
CaptureMisfit capture_misfit(const Eigen::Ref<const Eigen::VectorXd>& a, const Eigen::Isometry3d& pose_a,
                             const Eigen::Ref<const Eigen::VectorXd>& b, const Eigen::Isometry3d& pose_b,
                             const Eigen::Ref<const Eigen::VectorXd>& merged);

}  // namespace trady
