#include "trady/controllers/thrust_transition.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace trady {

ThrustTransition::ThrustTransition(const ThrustTransitionOptions& options) : options_(options) {
  if (!(options.rate_per_cycle > 0.0) || !std::isfinite(options.rate_per_cycle)) {
    throw std::invalid_argument(
        "ThrustTransition: rate_per_cycle (a in W = 1 − 1/(a k + 1)) must be finite and > 0, "
        "got " +
        std::to_string(options.rate_per_cycle) + "; the paper uses 0.9");
  }
}

double ThrustTransition::weight(double cycles, double rate_per_cycle) {
  if (!(cycles >= 0.0)) return 0.0;
  return 1.0 - 1.0 / (rate_per_cycle * cycles + 1.0);
}

void ThrustTransition::start(const Eigen::Ref<const Eigen::VectorXd>& thrusts_before_switch_n) {
  if (!thrusts_before_switch_n.allFinite()) {
    throw std::invalid_argument("ThrustTransition::start: the thrusts before the switch must be finite");
  }
  start(thrusts_before_switch_n.cwiseAbs().sum());
}

void ThrustTransition::start(double total_thrust_before_switch_n) {
  if (!(total_thrust_before_switch_n >= 0.0) || !std::isfinite(total_thrust_before_switch_n)) {
    throw std::invalid_argument("ThrustTransition::start: the total thrust before the switch must be finite and ≥ 0 N");
  }
  frozen_total_n_ = total_thrust_before_switch_n;
  cycles_ = 0;
  active_ = true;
}

double ThrustTransition::blended_total(double new_total_n) const {
  if (!active()) return new_total_n;
  const double w = current_weight();
  return w * new_total_n + (1.0 - w) * frozen_total_n_;
}

ThrustVector ThrustTransition::apply(const Eigen::Ref<const Eigen::VectorXd>& new_thrusts_n) {
  if (!new_thrusts_n.allFinite()) {
    throw std::invalid_argument("ThrustTransition::apply: the new controller's thrusts must be finite");
  }
  if (new_thrusts_n.size() > kMaxRotors) {
    throw std::invalid_argument("ThrustTransition::apply: " + std::to_string(new_thrusts_n.size()) +
                                " thrusts given; at most " + std::to_string(kMaxRotors) + " rotors are supported");
  }
  ThrustVector out = new_thrusts_n;
  if (!active()) return out;
  const double new_total = new_thrusts_n.cwiseAbs().sum();
  if (new_total > 0.0) out *= blended_total(new_total) / new_total;
  ++cycles_;
  return out;
}

}  // namespace trady
