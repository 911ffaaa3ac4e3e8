#include "trady/controllers/integral_carry_over.hpp"

#include <algorithm>

namespace trady {

const char* to_string(CarryOverRule rule) { return rule == CarryOverRule::kMakers ? "makers" : "ours"; }

ControllerIntegrals carry_over(const ControllerIntegrals& exported, const CarryOverPolicy& policy,
                               const Eigen::Matrix3d& rotation_old_to_new_body,
                               const Eigen::Vector3d& importer_position_ki) {
  ControllerIntegrals imported;
  imported.position_ki = importer_position_ki;
  if (policy.rule == CarryOverRule::kMakers) {
    const double ki_old = exported.position_ki.z();
    const double error_integral_m_s = ki_old > 0.0 ? std::max(0.0, exported.position_accel_mps2.z() / ki_old) : 0.0;
    imported.position_accel_mps2.z() = importer_position_ki.z() * error_integral_m_s;
    return imported;
  }
  if (policy.position) imported.position_accel_mps2 = exported.position_accel_mps2;
  if (policy.attitude) imported.attitude_torque_nm = rotation_old_to_new_body * exported.attitude_torque_nm;
  return imported;
}

}  // namespace trady
