#pragma once
// The paper's two flight controllers behind the FlightControlLaw interface.

#include <array>
#include <memory>

#include "trady/controllers/fully_actuated_controller.hpp"
#include "trady/controllers/under_actuated_controller.hpp"
#include "trady/robot/flight_control_law.hpp"

namespace trady {

/// One unit in the unitary state: UnderActuatedController (position PID, target roll/pitch,
/// λ_z along λ_s, LQI attitude). Targets are for the {C} frame. As on the robot, the position loop
/// runs at position_period_s (40 Hz) and the attitude loop at every tick (attitude_period_s).
class UnitFlightLaw final : public FlightControlLaw {
 public:
  /// @throws std::invalid_argument unless position_period_s is a whole multiple of attitude_period_s.
  UnitFlightLaw(const UnderActuatedModel& model, UnderActuatedGains gains, double position_period_s,
                double attitude_period_s);

  [[nodiscard]] int rotor_count() const override { return kUnitRotors; }
  /// Preloads the position integral with the hover acceleration (0, 0, g): the unit has taken off.
  void initialize(const EstimatedState& measured, const FlightTarget& target) override;
  void compute(double t, const EstimatedState& measured, const FlightTarget& target,
               Eigen::Ref<Eigen::VectorXd> thrusts_n) override;
  [[nodiscard]] std::unique_ptr<FlightControlLaw> clone() const override;

  [[nodiscard]] const UnderActuatedController& controller() const { return controller_; }
  /// Cycles in which at least one rotor command was clipped.
  [[nodiscard]] long clipped_cycles() const { return clipped_cycles_; }

 private:
  UnderActuatedController controller_;
  long ticks_per_position_update_ = 1;
  long ticks_ = 0;
  long clipped_cycles_ = 0;
};

/// The docked pair: two copies of FullyActuatedController, each with the whole assembled model,
/// each driving only its own unit's four rotors (the paper's distributed control: the units do not
/// talk to each other). The copies see the same estimate, so together they equal the full
/// allocation λ = Q⁺ (f; τ) (equation:Qinv).
class AssembledFlightLaw final : public FlightControlLaw {
 public:
  AssembledFlightLaw(const FullyActuatedModel& model, const FullyActuatedGains& gains, double period_s);

  [[nodiscard]] int rotor_count() const override { return 2 * kUnitRotors; }
  /// Preloads both copies' position integrals with the hover acceleration (0, 0, g).
  void initialize(const EstimatedState& measured, const FlightTarget& target) override;
  void compute(double t, const EstimatedState& measured, const FlightTarget& target,
               Eigen::Ref<Eigen::VectorXd> thrusts_n) override;
  [[nodiscard]] std::unique_ptr<FlightControlLaw> clone() const override;

  [[nodiscard]] long clipped_cycles() const { return clipped_cycles_; }

 private:
  std::array<FullyActuatedController, 2> copies_;
  long clipped_cycles_ = 0;
};

}  // namespace trady
