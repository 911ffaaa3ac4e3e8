#pragma once
// Which integral terms survive a switch between the under- and the fully-actuated controller.
//
// The paper compensates gravity and model errors with the integral terms alone and carries only
// them over at a switch (sec. System Switching). Exchanged here in controller-independent units:
//
// - position: the position PID's integral term Ki∫e_r in {W} [m/s²]. Both controllers form
//   f_des = m (Kp e + Ki∫e + Kd ė) from it (equation:des_f), so it holds gravity: at hover its z
//   entry is g·(true mass / model mass). Carried over by default — without it the body would drop
//   until the new integral wound up. Kept as an acceleration, it scales with the new model's mass:
//   a unit's 1.1 kg × a becomes the assembled 2.2 kg × a, the weight of both units.
// - attitude: the torque [N·m] the attitude integral commands, in the {CoG} frame of the exporting
//   body. The under-actuated LQI stores ∫e (torque Q'_rot K_I ∫e); the fully-actuated PID stores an
//   angular acceleration (torque I·Ki∫e). NOT carried over by default: it estimates a torque bias
//   about the old centre of mass (a unit's CoG offset, propeller differences), and at docking the
//   centre of mass moves by 0.2 m and each unit sees only its own half of the new bias, so the old
//   value is an estimate of a different quantity. The thrust transition (equation:trans_lambda)
//   absorbs the resulting step. Enable it for studies; a rotation between the two body frames is
//   then applied (the male unit is yawed by π in the assembled frame).
//
// Two rules (CarryOverRule). `kOurs` is the above. `kMakers` is the switch as the TRADY makers
// coded it: only the z position integral carries, as the error integral ∫e_z [m·s] clamped at ≥ 0,
// so the new I term is ki_new,z ∫e_z (no mass rescaling: both controllers command accelerations,
// and the makers' z i gains are equal, 2.0); x, y and the attitude integrals restart at zero.

#include <Eigen/Core>

namespace trady {

/// Integral terms in controller-independent units (see the file comment).
struct ControllerIntegrals {
  Eigen::Vector3d position_accel_mps2 = Eigen::Vector3d::Zero();  ///< Ki∫e_r in {W} [m/s²]
  Eigen::Vector3d attitude_torque_nm = Eigen::Vector3d::Zero();   ///< in the exporter's {CoG} [N·m]
  /// The exporter's position Ki (≥ 0) [1/s³], so that a rule can recover ∫e_r = term / Ki.
  Eigen::Vector3d position_ki = Eigen::Vector3d::Zero();
};

/// How the integrals cross a switch (see the file comment).
enum class CarryOverRule {
  kOurs,    ///< the position term as an acceleration (all axes), the attitude torque if enabled
  kMakers,  ///< only ∫e_z [m·s], clamped ≥ 0, times the new z gain
};

/// The scenario names of the rules: "ours", "makers".
[[nodiscard]] const char* to_string(CarryOverRule rule);

/// What carries over at a switch.
struct CarryOverPolicy {
  bool position = true;   ///< kOurs: the gravity-compensating position integral
  bool attitude = false;  ///< kOurs: the attitude integral's torque (see the file comment)
  CarryOverRule rule = CarryOverRule::kOurs;
};

/// The integrals the new controller should import. kOurs: the exported ones, with the terms the
/// policy drops set to zero, and the attitude torque rotated into the new body frame by
/// `rotation_old_to_new_body` (maps old {CoG} vectors into new {CoG} vectors; rotations only).
/// kMakers: the z term importer_ki_z · max(0, term_z / exporter_ki_z) (0 where the exporter's
/// Ki_z is 0), everything else zero. `importer_position_ki` is the importer's position Ki.
ControllerIntegrals carry_over(const ControllerIntegrals& exported, const CarryOverPolicy& policy = {},
                               const Eigen::Matrix3d& rotation_old_to_new_body = Eigen::Matrix3d::Identity(),
                               const Eigen::Vector3d& importer_position_ki = Eigen::Vector3d::Zero());

}  // namespace trady
