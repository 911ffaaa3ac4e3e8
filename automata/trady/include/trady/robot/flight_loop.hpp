#pragma once
// A closed-loop flight simulation of one rigid multirotor (a TRADY unit or the assembled pair) as
// a one-location hybrid automaton: continuous rigid-body and motor dynamics integrated by CVODE,
// the controller as a periodic time event (40 Hz) with zero-order hold on the thrust commands.

#include <functional>
#include <memory>
#include <string>

#include "trady/automata/hybrid_automaton.hpp"
#include "trady/dynamics/gust.hpp"
#include "trady/dynamics/motor_model.hpp"
#include "trady/dynamics/newton_euler.hpp"
#include "trady/dynamics/rotor_configuration.hpp"
#include "trady/dynamics/sensor_noise.hpp"
#include "trady/robot/flight_control_law.hpp"

namespace trady {

/// The desired trajectory: target at time t [s].
using FlightReference = std::function<FlightTarget(double t)>;

/// Everything a closed-loop flight needs. The plant is the truth (mass, inertia, rotor geometry,
/// motor efficiencies); the controller carries its own, possibly different, model.
struct FlightLoopConfig {
  std::string name = "flight";
  RigidBodyParameters body;  ///< the true mass properties (inertia about the CoG, body frame)
  RotorConfiguration rotors = RotorConfiguration::trady_unit();  ///< true geometry, about the CoG
  MotorParameters motors;                                        ///< lag, λ_max, per-rotor efficiency (model error)
  GustParameters gust;                                           ///< wind force in {W}, stepped at the control period
  SensorNoiseParameters noise;                                   ///< measurement noise seen by the controller
  double control_period_s = 0.025;                               ///< 40 Hz (FACTS)
  RigidBodyStateVector initial_state = RigidBodyStateVector::Zero();  ///< r, v, q, ω (13)
  /// Initial actual thrust of every rotor [N] (dim n); empty: each carries m g / (n cos α_i).
  Eigen::VectorXd initial_thrusts_n;
  FlightReference reference;
  std::shared_ptr<const FlightControlLaw> controller;  ///< prototype, cloned for every run
};

/// Layout of the flight automaton's vectors.
///   state x:    [0, 13) rigid body (RigidBodyState layout), [13, 13 + n) actual rotor thrusts λ [N]
///   discrete d: [0, n) commanded thrusts λ_cmd [N] (held between ticks), [n, n + 3) gust force {W} [N]
struct FlightLayout {
  static constexpr int kThrusts = RigidBodyState::kSize;
  static int state_size(int rotors) { return RigidBodyState::kSize + rotors; }
  static int gust(int rotors) { return rotors; }
};

/// The one-location automaton "flying".
/// @throws std::invalid_argument naming the field for a missing controller or reference, a
///         controller whose rotor count differs from the plant's, a non-positive period, or
///         invalid motor, gust or noise parameters.
HybridAutomaton make_flight_loop(const FlightLoopConfig& config);

/// What a controller receives from a (measured) rigid-body state: position, velocity, the
/// normalised attitude and the body rate.
EstimatedState estimated_state(const RigidBodyStateVector& measured);

/// The body-frame wrench the plant feels from actual thrusts λ (efficiency and counter torque
/// included), for post-processing a trace.
Wrench delivered_wrench(const FlightLoopConfig& config, const Eigen::Ref<const Eigen::VectorXd>& thrusts_n);

}  // namespace trady
