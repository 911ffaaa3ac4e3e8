#pragma once
// Euler-angle attitude helpers shared by the flight controllers.
//
// Convention: Z-Y-X Tait–Bryan angles, R = R_z(yaw) R_y(pitch) R_x(roll), mapping body vectors to
// world vectors. The paper calls roll θ and pitch φ (equation:theta, equation:phi); here they are
// named roll and pitch and stored as (roll, pitch, yaw) [rad].

#include <Eigen/Core>

namespace trady {

/// (roll, pitch, yaw) [rad] of a rotation matrix; pitch ∈ [−π/2, π/2], roll and yaw ∈ (−π, π].
Eigen::Vector3d roll_pitch_yaw(const Eigen::Matrix3d& rotation);

/// R_z(yaw) R_y(pitch) R_x(roll) from (roll, pitch, yaw) [rad].
Eigen::Matrix3d rotation_from_roll_pitch_yaw(const Eigen::Vector3d& roll_pitch_yaw_rad);

/// The angle [rad] wrapped into (−π, π].
double wrap_angle(double angle_rad);

/// target − actual per Euler angle, each wrapped into (−π, π] [rad] (e = α_des − α).
Eigen::Vector3d euler_error(const Eigen::Vector3d& target_roll_pitch_yaw_rad,
                            const Eigen::Vector3d& actual_roll_pitch_yaw_rad);

}  // namespace trady
