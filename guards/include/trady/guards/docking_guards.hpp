#pragma once
// Tolerance boxes on a relative pose, as guards: the conditions #1 and #2 of the motion strategy
// (equation:hash_1, equation:hash_2, table:hash_cond), written for any pair of frames.
//
// A box bounds the signed errors of a RelativePose from a target pose, per axis:
//   e_x = x − x*, e_y = y − y*, e_z = z − z*, e_ψ = wrap(ψ − ψ*) ∈ (−π, π],
// and holds when |e_k| ≤ w_k for every bounded axis k (a half-width w_k = +∞ leaves axis k free).
//
// Face margins. Each bounded axis has two faces, upper (e_k ≤ w_k) and lower (−e_k ≤ w_k). Their
// margins are normalised by the half-width, m_k± = (w_k ∓ e_k) / w_k, so that margins of axes with
// different units (metres, radians) can be compared: m = 1 at the target, 0 on the face, −1 one
// half-width beyond it. The robustness of a box is min over faces, i.e. min_k (w_k − |e_k|) / w_k:
// ≥ 0 exactly when the box holds. The Predicate built from a box uses the same margins as its
// conjuncts, so Predicate::robustness equals robustness() here.
//
// Smoothness. Every margin is affine in its error, so for x, y, z it is smooth in the pose and CVODE
// sees clean zero crossings. e_ψ is wrapped and jumps by 2π where ψ − ψ* passes ±π; there the two yaw
// margins jump as well, but one of them is then ≈ −π/w_ψ, so the box predicate cannot become true
// through the jump (a root located there never enables the guard).

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "trady/guards/predicate.hpp"
#include "trady/guards/relative_pose.hpp"
#include "trady/guards/state.hpp"

namespace trady {

/// Extracts the relative pose from whatever state layout an automaton uses. Must be pure.
using RelativePoseAccessor = std::function<RelativePose(double t, ConstStateRef x)>;

/// `accessor`, remembering its last few results per thread: every conjunct of a pose box reads the
/// same pose, and the solver evaluates all of a location's guards at one (t, x), so without this
/// the pose is computed once per conjunct. A hit needs bit-equal t and x; the accessor must be
/// pure (as required above). Each call of memoised() makes an accessor with its own entries.
[[nodiscard]] RelativePoseAccessor memoised(RelativePoseAccessor accessor);

/// One coordinate of a relative pose.
enum class PoseAxis { kX, kY, kZ, kYaw };

/// Which face of a bounded axis: upper (e_k = +w_k) or lower (e_k = −w_k).
enum class BoxSide { kUpper, kLower };

/// A face of a pose box.
struct BoxFace {
  PoseAxis axis = PoseAxis::kX;
  BoxSide side = BoxSide::kUpper;
  friend bool operator==(const BoxFace&, const BoxFace&) = default;
};

/// "x", "y", "z" or "yaw".
[[nodiscard]] std::string to_string(PoseAxis axis);
/// e.g. "y upper".
[[nodiscard]] std::string to_string(const BoxFace& face);

/// An axis-aligned box around a target relative pose (equation:hash_1, equation:hash_2).
struct PoseBox {
  Eigen::Vector3d target_position_m = Eigen::Vector3d::Zero();  ///< (x*, y*, z*) [m]
  double target_yaw_rad = 0.0;                                  ///< ψ* [rad], any finite value
  /// (w_x, w_y, w_z) [m], each in (0, +∞]; +∞ leaves the axis unbounded.
  Eigen::Vector3d half_width_m = Eigen::Vector3d::Constant(1.0);
  /// w_ψ [rad] in (0, π), or +∞ for no yaw bound.
  double yaw_half_width_rad = 1.0;

  /// @throws std::invalid_argument naming `name`, the field and its expected range.
  void validate(const std::string& name = "box") const;
  /// True when the axis has a finite half-width.
  [[nodiscard]] bool bounds(PoseAxis axis) const;
  /// w_k for the axis (+∞ when unbounded).
  [[nodiscard]] double half_width(PoseAxis axis) const;
  /// The target value of the axis (x*, y*, z* [m] or ψ* [rad]).
  [[nodiscard]] double target(PoseAxis axis) const;
  /// The signed error e_k of `pose` on the axis; e_ψ is wrapped into (−π, π].
  [[nodiscard]] double error(PoseAxis axis, const RelativePose& pose) const;
  /// The faces of the bounded axes, in the order x, y, z, yaw and upper before lower.
  [[nodiscard]] std::vector<BoxFace> faces() const;
  /// The normalised margin (w_k ∓ e_k) / w_k of a face: ≥ 0 on the inner side of it.
  /// @pre bounds(face.axis)
  [[nodiscard]] double margin(const BoxFace& face, const RelativePose& pose) const;
};

/// The box holds: every face margin is ≥ 0 (|e_k| ≤ w_k on every bounded axis).
[[nodiscard]] bool holds(const PoseBox& box, const RelativePose& pose);
/// min_k (w_k − |e_k|) / w_k over the bounded axes (dimensionless; +∞ for a box with no bound).
/// Its sign agrees with holds(): robustness ≥ 0 ⇔ holds.
[[nodiscard]] double robustness(const PoseBox& box, const RelativePose& pose);
/// The faces whose margin is negative, i.e. the strictly violated bounds, in faces() order.
[[nodiscard]] std::vector<BoxFace> violated_faces(const PoseBox& box, const RelativePose& pose);

/// The box as a guard: one conjunct per face, "(w_k ∓ e_k(t, x)) / w_k ≥ 0", rising as the pose
/// enters the box. `name` prefixes the conjunct names (e.g. "#1").
/// @throws std::invalid_argument for an invalid box or an empty accessor.
[[nodiscard]] Predicate inside_predicate(const PoseBox& box, RelativePoseAccessor accessor, const std::string& name);

/// The negation of the box as a family of guards, one per face: "(±e_k(t, x) − w_k) / w_k ≥ 0",
/// rising as the pose leaves through that face.
///
/// ¬(box) is a disjunction of face violations, which one conjunction (one Predicate) cannot express;
/// an automaton therefore adds one edge per returned Predicate, all with the same target and reset
/// (the paper's back-edges Approach → Standby on ¬#1 and Assembly → Approach on ¬#2). The union of
/// the family is exactly the closure of the outside of the box: on a face both the box and that
/// face's exit hold (margin 0), so give the exit edges their own priority if that instant matters.
/// @throws std::invalid_argument for an invalid box or an empty accessor.
[[nodiscard]] std::vector<Predicate> exit_predicates(const PoseBox& box, RelativePoseAccessor accessor,
                                                     const std::string& name);

/// Why `inner` ⇒ `outer` fails for some pose, or nothing when every pose in `inner` is in `outer`.
///
/// Per axis, with d = |t_inner − t_outer| (wrapped for yaw): the inner interval lies in the outer
/// one iff d + w_inner ≤ w_outer; an axis the outer box leaves unbounded always passes, an axis the
/// inner box leaves unbounded fails when the outer box bounds it. Checked in real arithmetic: with
/// different targets, a pose exactly on a shared face may fall outside `outer` by a rounding error.
/// The message names every failing axis with the numbers involved.
[[nodiscard]] std::optional<std::string> box_inclusion_violation(const PoseBox& inner, const PoseBox& outer,
                                                                 const std::string& inner_name = "inner",
                                                                 const std::string& outer_name = "outer");

/// The two nested boxes of a two-stage docking: a coarse alignment box that is checked around the
/// standby pose (#1, equation:hash_1) and a fine box that is checked around the docked pose (#2,
/// equation:hash_2).
struct DockingTolerances {
  PoseBox alignment;  ///< #1: lateral (y, z) and yaw alignment; x is free
  PoseBox docking;    ///< #2: all four axes, around the docked relative pose

  /// table:hash_cond for the TRADY units with the standby pose of equation:standby:
  /// #1: target (d_st, 0, 0), ψ* = −π; |e_y|, |e_z| ≤ 0.02 m, |e_ψ| ≤ 0.13 rad, x unbounded;
  /// #2: target (docked_offset, 0, 0), ψ* = −π; |e_x| ≤ 0.005 m, |e_y|, |e_z| ≤ 0.01 m,
  ///     |e_ψ| ≤ 0.01 rad.
  /// The paper lists #2's x bound without its centre; #2 is tested while the units dock, so its x
  /// target is the docked distance between the {C} origins along x (`docked_offset_m`, 0.40 m
  /// by default, a modelling choice), not d_st. #1's x target is recorded for reference only.
  /// @throws std::invalid_argument for a non-finite or non-positive distance.
  [[nodiscard]] static DockingTolerances paper(double standby_distance_m = 0.6, double docked_offset_m = 0.40);

  /// Why #2 ⇒ #1 fails (box_inclusion_violation(docking, alignment)), or nothing.
  [[nodiscard]] std::optional<std::string> nesting_violation() const;
  /// Validates both boxes and the nesting #2 ⇒ #1.
  /// @throws std::invalid_argument with the field or the failing axis named.
  void validate() const;
};

}  // namespace trady
