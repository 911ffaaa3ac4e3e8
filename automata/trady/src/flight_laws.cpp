#include "trady/robot/flight_laws.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "trady/dynamics/constants.hpp"

namespace trady {

namespace {

UnderActuatedGains with_attitude_period(UnderActuatedGains gains, double attitude_period_s) {
  gains.attitude_period_s = attitude_period_s;
  return gains;
}

}  // namespace

UnitFlightLaw::UnitFlightLaw(const UnderActuatedModel& model, UnderActuatedGains gains, double position_period_s,
                             double attitude_period_s)
    : controller_(model, with_attitude_period(std::move(gains), attitude_period_s), position_period_s) {
  const double ratio = position_period_s / attitude_period_s;
  ticks_per_position_update_ = std::lround(ratio);
  if (!(attitude_period_s > 0.0) || ticks_per_position_update_ < 1 ||
      std::abs(ratio - static_cast<double>(ticks_per_position_update_)) > 1e-9 * ratio) {
    throw std::invalid_argument("UnitFlightLaw: the position period " + std::to_string(position_period_s) +
                                " s must be a whole multiple of the attitude period " +
                                std::to_string(attitude_period_s) + " s");
  }
}

void UnitFlightLaw::initialize(const EstimatedState&, const FlightTarget&) {
  controller_.reset();
  ticks_ = 0;
  controller_.set_position_integral_term(Eigen::Vector3d(0.0, 0.0, controller_.model().gravity_mps2));
}

void UnitFlightLaw::compute(double, const EstimatedState& measured, const FlightTarget& target,
                            Eigen::Ref<Eigen::VectorXd> thrusts_n) {
  if (ticks_++ % ticks_per_position_update_ == 0) {
    (void)controller_.update_position(measured,
                                      UnderActuatedTarget{target.position_m, target.velocity_mps, target.yaw_rad});
  }
  const UnderActuatedOutput out = controller_.update_attitude(measured);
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
