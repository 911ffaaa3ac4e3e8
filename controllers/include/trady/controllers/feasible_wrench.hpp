#pragma once
// Guaranteed control force and torque of a multirotor: the radius of the largest ball, centred at an
// offset point, that fits inside the polytope of wrenches the rotors can produce
// (equation:force_convex, equation:torque_convex, equation:f_min of the paper).

#include <Eigen/Core>

#include "trady/dynamics/constants.hpp"
#include "trady/dynamics/rotor_configuration.hpp"

namespace trady {

/// The largest ball centred at `offset` inside the zonotope Z = {Σ_k λ_k c_k : 0 ≤ λ_k ≤ λ_max}
/// spanned by the columns c_k.
struct InscribedBall {
  /// Signed radius in the units of the columns times λ_max ([N] for forces, [N m] for torques):
  /// positive when the offset lies inside Z (then it is the distance to the boundary), negative when it
  /// lies outside (then minus the largest violation of a facet plane, which is at most the distance to
  /// Z), zero on the boundary.
  double radius = 0.0;
  /// Unit normal h of the supporting plane that decides `radius`: the point offset + radius·h lies on
  /// the boundary of Z. Zero when the columns span fewer than three dimensions and the offset lies in
  /// their span.
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  /// Numerical rank of the columns (3 for a polytope with interior).
  int rank = 0;
  /// Number of candidate normals ±h_ij that were tested.
  int normals_tested = 0;
};

/// Numerical tolerances of the inscribed-ball computation.
struct InscribedBallOptions {
  /// A pair (c_i, c_j) with |c_i × c_j| ≤ parallel_tolerance · |c_i| |c_j| is treated as parallel and
  /// gives no normal; also the relative singular-value threshold of the rank test.
  double parallel_tolerance = 1e-9;
};

/// The support function of Z in direction h: max_{λ ∈ [0, λ_max]^n} hᵀ Σ_k λ_k c_k
/// = Σ_k max(0, λ_max hᵀc_k) (the first term of d_ij in the paper).
/// @param columns 3×n generators c_k (n ≥ 0)
/// @param lambda_max_n largest thrust of one rotor [N], ≥ 0
/// @param direction any direction (not normalised here)
double zonotope_support(const Eigen::Matrix3Xd& columns, double lambda_max_n, const Eigen::Vector3d& direction);

/// Radius of the largest ball centred at `offset` inside Z (the paper's f_min = min_ij d^f_ij and
/// τ_min = min_ij d^τ_ij).
///
/// Every facet of a zonotope in ℝ³ is normal to c_i × c_j for some non-parallel pair, so the radius is
/// min over the normals h = ±(c_i × c_j)/|c_i × c_j| of zonotope_support(h) − hᵀ·offset. Unlike the
/// paper's d_ij, which takes an absolute value of that difference for one orientation, both orientations
/// are tested and the difference keeps its sign, so an offset outside Z gives a negative radius.
/// Columns that span fewer than three dimensions give a flat Z with no interior: the radius is then 0
/// when the offset lies in their span (the flat polygon itself is not checked) and minus the distance
/// of the offset to that span otherwise.
/// @throws std::invalid_argument when λ_max is negative or not finite, a column or the offset is not
///         finite, or a tolerance is not in [0, 1).
InscribedBall inscribed_ball(const Eigen::Matrix3Xd& columns, double lambda_max_n, const Eigen::Vector3d& offset,
                             const InscribedBallOptions& options = {});

/// Guaranteed minimum control force and torque of one rigid body (unit or assembled).
struct GuaranteedWrench {
  /// Ball in force space [N] around the hover force (0, 0, m g) of {CoG}: radius = f_min
  /// (equation:f_min; the paper assumes roll and pitch near zero, so gravity lies along −z of {CoG}).
  InscribedBall force;
  /// Ball in torque space [N m] around zero torque: radius = τ_min.
  InscribedBall torque;

  /// f_min [N] (signed, see InscribedBall::radius).
  [[nodiscard]] double force_n() const { return force.radius; }
  /// τ_min [N m] (signed).
  [[nodiscard]] double torque_nm() const { return torque.radius; }
};

/// f_min and τ_min of a body of mass m [kg] carried by `rotors` (in its {CoG} frame): the force columns
/// are Q_tran = (u_1 … u_n), the torque columns Q_rot = (v_1 … v_n) with or without the rotors' counter
/// torque σ s_i u_i, both scaled by λ_max of the configuration.
/// @throws std::invalid_argument for m ≤ 0, g ≤ 0 or either not finite.
GuaranteedWrench guaranteed_wrench(const RotorConfiguration& rotors, double mass_kg, CounterTorque counter_torque,
                                   double gravity_mps2 = kGravity_mps2, const InscribedBallOptions& options = {});

}  // namespace trady
