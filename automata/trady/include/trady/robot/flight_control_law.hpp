#pragma once
// The interface between the closed-loop flight simulation and a sampled flight controller.

#include <memory>

#include <Eigen/Core>

#include "trady/controllers/flight_state.hpp"

namespace trady {

/// What a flight controller is asked to reach at one control tick.
struct FlightTarget {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();    ///< desired CoG position in {W} [m]
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();  ///< desired CoG velocity in {W} [m/s]
  double yaw_rad = 0.0;                                    ///< desired yaw [rad]
};

/// A sampled flight control law: at each tick, thrust commands from the measured state and the
/// target. Implementations keep their own memory (integrators); the closed loop gives every run its
/// own clone, so one prototype can drive many runs in parallel.
class FlightControlLaw {
 public:
  virtual ~FlightControlLaw() = default;

  /// Number of rotors commanded (dim of the thrust vector).
  [[nodiscard]] virtual int rotor_count() const = 0;
  /// Called once before the first tick: e.g. preload the integral terms with the hover thrust, as
  /// if the body had taken off (the paper compensates gravity with the integral terms alone).
  virtual void initialize(const EstimatedState& measured, const FlightTarget& target) = 0;
  /// Thrust commands [N] (dim rotor_count()) for this tick.
  virtual void compute(double t, const EstimatedState& measured, const FlightTarget& target,
                       Eigen::Ref<Eigen::VectorXd> thrusts_n) = 0;
  /// A copy with the same configuration and memory.
  [[nodiscard]] virtual std::unique_ptr<FlightControlLaw> clone() const = 0;
};

}  // namespace trady
