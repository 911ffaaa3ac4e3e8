#pragma once
// What the flight controllers read from the state estimator.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace trady {

/// The estimated rigid-body state of the controlled body (a unit, or the assembled pair).
struct EstimatedState {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();          ///< CoG position in {W} [m]
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();        ///< CoG velocity in {W} [m/s]
  Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity();  ///< maps {CoG} vectors to {W} (unit)
  Eigen::Vector3d body_rate_radps = Eigen::Vector3d::Zero();     ///< ω in {CoG} [rad/s]
};

}  // namespace trady
