#pragma once
// Controller models built from the dynamics library's unit and assembled models.

#include "trady/controllers/fully_actuated_controller.hpp"
#include "trady/controllers/under_actuated_controller.hpp"
#include "trady/dynamics/assembly.hpp"
#include "trady/dynamics/static_thrust.hpp"

namespace trady {

/// The under-actuated model of one unit: mass and inertia of its body, its rotors about the CoG,
/// and λ_s, R_C, Q'_tran, Q'_rot from static_hover() (equation:force_condition … equation:final2).
/// Defaults: the torque-free least-norm λ_s (the paper's derivation assumes Q_rot λ_s = 0) and a
/// Q_rot that includes the rotors' counter torque σ s_i u_i, which the real unit produces and which
/// contributes to its yaw authority.
/// @throws std::invalid_argument if the unit has other than 4 rotors, or from static_hover() /
/// validate(); and if the resulting λ_s is not strictly positive (the unit could not hover on it).
UnderActuatedModel under_actuated_model(const UnitModel& unit,
                                        StaticThrustMethod method = StaticThrustMethod::kLeastNorm,
                                        CounterTorque counter_torque = CounterTorque::kInclude,
                                        double gravity_mps2 = kGravity_mps2);

/// The fully-actuated model of the docked pair: its mass, inertia about the pair's CoG and the
/// 8-rotor Q (female rotors 0–3, male rotors 4–7), with or without the counter torque.
/// @throws std::invalid_argument if the pair has more than kMaxRotors rotors.
FullyActuatedModel fully_actuated_model(const AssembledModel& assembled,
                                        CounterTorque counter_torque = CounterTorque::kInclude);

}  // namespace trady
