#pragma once
// Measurement noise of a motion-capture system and an IMU, applied to a rigid-body state.

#include <Eigen/Core>
#include <random>

#include "trady/dynamics/newton_euler.hpp"

namespace trady {

/// Zero-mean Gaussian noise levels (standard deviations, per axis), all multiplied by `scale`.
/// Defaults: a room-scale motion-capture system (sub-millimetre position, a few milliradians of
/// attitude) and a MEMS gyro; plausible values, not from the paper.
struct SensorNoiseParameters {
  bool enabled = false;
  double scale = 1.0;
  double position_sigma_m = 0.0005;        ///< motion capture, each axis of r [m]
  double velocity_sigma_mps = 0.005;       ///< velocity estimate (differenced positions) [m/s]
  double attitude_sigma_rad = 0.003;       ///< motion capture, each axis of a small body-frame rotation [rad]
  double angular_rate_sigma_radps = 0.01;  ///< IMU gyro, each axis of ω [rad/s]
};

/// @throws std::invalid_argument for a negative or non-finite σ or scale.
void validate(const SensorNoiseParameters& parameters);

/// The measured version of a true state (13 entries, RigidBodyState layout):
/// r + n_r, v + n_v, q ⊗ exp(n_θ) (renormalised), ω + n_ω, with n ~ N(0, (scale σ)² I).
/// Returns the true state unchanged when disabled (the engine is then not advanced).
/// @throws std::invalid_argument when x does not have 13 entries.
RigidBodyStateVector corrupt_measurement(const SensorNoiseParameters& parameters,
                                         const Eigen::Ref<const Eigen::VectorXd>& x, std::mt19937_64& engine);

}  // namespace trady
