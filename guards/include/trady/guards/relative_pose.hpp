#pragma once
// The pose of one frame expressed in another: the quantities the motion-strategy conditions read
// (equation:standby, equation:hash_1, equation:hash_2). Pure functions on Eigen types; nothing here
// knows what the frames belong to.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace trady {

/// A frame's pose in the world frame {W}: origin position [m] and orientation as a unit quaternion
/// q_WA (it maps vectors in the frame into {W}, R_WA = q_WA.toRotationMatrix()).
struct FramePose {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

/// The pose of a frame M relative to a reference frame F, reduced to position and yaw.
struct RelativePose {
  /// ᶠr_m = R_WFᵀ (r_M − r_F): M's origin in F's coordinates [m].
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  /// ᶠψ_m: yaw of R_FM = R_WFᵀ R_WM in the Z-Y-X (yaw-pitch-roll) convention, in (−π, π] [rad].
  double yaw_rad = 0.0;
};

/// Tolerance on ‖q‖ − 1 accepted by relative_pose() before it rejects a quaternion.
inline constexpr double kUnitQuaternionTolerance = 1e-6;

/// The pose of `other` (M) in the frame of `reference` (F): ᶠr_m and ᶠψ_m (equation:standby).
///
/// Both quaternions are normalised before use; they must be unit within kUnitQuaternionTolerance.
/// State vectors integrated by an ODE solver drift off the unit sphere, so an accessor that reads
/// quaternions out of a state should normalise them first. At pitch ±π/2 of R_FM the yaw is not
/// unique; this function then returns atan2 of the (near-zero) entries, as any Z-Y-X extraction does.
/// @throws std::invalid_argument when a position is not finite or a quaternion is not unit.
[[nodiscard]] RelativePose relative_pose(const FramePose& reference, const FramePose& other);

/// The yaw error ψ − ψ_target wrapped into (−π, π] [rad]. For the standby target ᶠψ_m = −π
/// (equation:standby), a male yawed by exactly ±π relative to the female has error 0.
/// @throws std::invalid_argument when an argument is not finite.
[[nodiscard]] double relative_yaw_error(double yaw_rad, double target_yaw_rad);

}  // namespace trady
