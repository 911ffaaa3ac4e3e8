#include "trady/controllers/dynamics_models.hpp"

#include <stdexcept>
#include <string>

namespace trady {

UnderActuatedModel under_actuated_model(const UnitModel& unit, StaticThrustMethod method, CounterTorque counter_torque,
                                        double gravity_mps2) {
  validate(unit.body);
  const RotorConfiguration rotors = unit.rotors_about_center_of_mass();
  if (rotors.size() != kUnitRotors) {
    throw std::invalid_argument("under_actuated_model: a unit needs exactly " + std::to_string(kUnitRotors) +
                                " rotors, this one has " + std::to_string(rotors.size()));
  }
  const StaticHover hover = static_hover(rotors, unit.body.mass_kg, method, counter_torque, gravity_mps2);
  if (!(hover.lambda_s_n.array() > 0.0).all()) {
    throw std::invalid_argument(
        "under_actuated_model: the static thrust λ_s has a rotor at ≤ 0 N; this "
        "configuration cannot hover torque-free (try StaticThrustMethod::kUniform)");
  }
  UnderActuatedModel model;
  model.mass_kg = unit.body.mass_kg;
  model.inertia_kgm2 = unit.body.inertia_kgm2;
  model.rotation_c = hover.rotation_c;
  model.q_tran_c = hover.q_tran_c;
  model.q_rot_c = hover.q_rot_c;
  model.static_thrust_n = hover.lambda_s_n;
  model.max_thrust_n = rotors.max_thrust_n();
  model.gravity_mps2 = gravity_mps2;
  return model;
}

FullyActuatedModel fully_actuated_model(const AssembledModel& assembled, CounterTorque counter_torque) {
  if (assembled.rotors.size() > kMaxRotors) {
    throw std::invalid_argument("fully_actuated_model: " + std::to_string(assembled.rotors.size()) +
                                " rotors exceed the supported " + std::to_string(kMaxRotors));
  }
  FullyActuatedModel model;
  model.mass_kg = assembled.body.mass_kg;
  model.inertia_kgm2 = assembled.body.inertia_kgm2;
  model.allocation = assembled.rotors.allocation(counter_torque);
  model.max_thrust_n = assembled.rotors.max_thrust_n();
  return model;
}

}  // namespace trady
