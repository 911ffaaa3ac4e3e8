#include "trady/robot/flight_laws.hpp"

#include "trady/dynamics/constants.hpp"

namespace trady {

UnitFlightLaw::UnitFlightLaw(const UnderActuatedModel& model, const UnderActuatedGains& gains, double period_s)
    : controller_(model, gains, period_s) {}

void UnitFlightLaw::initialize(const EstimatedState&, const FlightTarget&) {
  controller_.reset();
  controller_.set_position_integral_term(Eigen::Vector3d(0.0, 0.0, controller_.model().gravity_mps2));
}

void UnitFlightLaw::compute(double, const EstimatedState& measured, const FlightTarget& target,
                            Eigen::Ref<Eigen::VectorXd> thrusts_n) {
  const UnderActuatedOutput out =
      controller_.update(measured, UnderActuatedTarget{target.position_m, target.velocity_mps, target.yaw_rad});
  if (out.clipped_rotors > 0) ++clipped_cycles_;
  thrusts_n = out.thrusts_n;
}

std::unique_ptr<FlightControlLaw> UnitFlightLaw::clone() const { return std::make_unique<UnitFlightLaw>(*this); }

AssembledFlightLaw::AssembledFlightLaw(const FullyActuatedModel& model, const FullyActuatedGains& gains,
                                       double period_s)
    : copies_{FullyActuatedController(model, gains, period_s, RotorSlice::trady_unit(0)),
              FullyActuatedController(model, gains, period_s, RotorSlice::trady_unit(1))} {}

void AssembledFlightLaw::initialize(const EstimatedState&, const FlightTarget&) {
  for (auto& copy : copies_) {
    copy.reset();
    ControllerIntegrals hover;
    hover.position_accel_mps2 = Eigen::Vector3d(0.0, 0.0, kGravity_mps2);
    copy.import_integrals(hover);
  }
}

void AssembledFlightLaw::compute(double, const EstimatedState& measured, const FlightTarget& target,
                                 Eigen::Ref<Eigen::VectorXd> thrusts_n) {
  const FullyActuatedTarget t{target.position_m, target.velocity_mps, Eigen::Vector3d(0.0, 0.0, target.yaw_rad)};
  bool clipped = false;
  for (std::size_t u = 0; u < copies_.size(); ++u) {
    const FullyActuatedOutput out = copies_[u].update(measured, t);
    thrusts_n.segment(copies_[u].first_rotor(), copies_[u].rotor_count()) = out.thrusts_n;
    clipped = clipped || out.clipped_rotors > 0;
  }
  if (clipped) ++clipped_cycles_;
}

std::unique_ptr<FlightControlLaw> AssembledFlightLaw::clone() const {
  return std::make_unique<AssembledFlightLaw>(*this);
}

}  // namespace trady
