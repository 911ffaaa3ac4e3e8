#include "trady/controllers/integral_carry_over.hpp"

namespace trady {

ControllerIntegrals carry_over(const ControllerIntegrals& exported, const CarryOverPolicy& policy,
                               const Eigen::Matrix3d& rotation_old_to_new_body) {
  ControllerIntegrals imported;
  if (policy.position) imported.position_accel_mps2 = exported.position_accel_mps2;
  if (policy.attitude) imported.attitude_torque_nm = rotation_old_to_new_body * exported.attitude_torque_nm;
  return imported;
}

}  // namespace trady
