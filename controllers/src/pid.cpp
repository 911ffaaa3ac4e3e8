#include "trady/controllers/pid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace trady {
namespace {

void require_non_negative(const Eigen::VectorXd& v, const char* name) {
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i]) || v[i] < 0.0) {
      throw std::invalid_argument(std::string("VectorPid: gain ") + name + "[" + std::to_string(i) +
                                  "] = " + std::to_string(v[i]) + "; gains must be finite and ≥ 0");
    }
  }
}

PidVector limit_or_infinity(const std::optional<Eigen::VectorXd>& limit, Eigen::Index axes, const char* name) {
  if (!limit) return PidVector::Constant(axes, std::numeric_limits<double>::infinity());
  if (limit->size() != axes) {
    throw std::invalid_argument(std::string("VectorPid: ") + name + " has " + std::to_string(limit->size()) +
                                " entries but the gains have " + std::to_string(axes) + "; give one per axis");
  }
  for (Eigen::Index i = 0; i < axes; ++i) {
    if (!((*limit)[i] > 0.0)) {  // rejects NaN as well
      throw std::invalid_argument(std::string("VectorPid: ") + name + "[" + std::to_string(i) +
                                  "] must be > 0 (leave the limit empty for none)");
    }
  }
  return *limit;
}

}  // namespace

PidGains PidGains::uniform(int axes, double kp, double ki, double kd) {
  PidGains gains;
  gains.kp = Eigen::VectorXd::Constant(axes, kp);
  gains.ki = Eigen::VectorXd::Constant(axes, ki);
  gains.kd = Eigen::VectorXd::Constant(axes, kd);
  return gains;
}

VectorPid::VectorPid(const PidGains& gains, double period_s) : period_s_(period_s) {
  const Eigen::Index axes = gains.kp.size();
  if (axes == 0 || axes > kMaxPidAxes) {
    throw std::invalid_argument("VectorPid: kp has " + std::to_string(axes) + " entries; give between 1 and " +
                                std::to_string(kMaxPidAxes) + " axes");
  }
  if (gains.ki.size() != axes || gains.kd.size() != axes) {
    throw std::invalid_argument("VectorPid: kp, ki and kd must have the same size (got " + std::to_string(axes) + ", " +
                                std::to_string(gains.ki.size()) + ", " + std::to_string(gains.kd.size()) + ")");
  }
  if (!(period_s > 0.0) || !std::isfinite(period_s)) {
    throw std::invalid_argument("VectorPid: the control period must be a finite number of seconds > 0 (got " +
                                std::to_string(period_s) + ")");
  }
  require_non_negative(gains.kp, "kp");
  require_non_negative(gains.ki, "ki");
  require_non_negative(gains.kd, "kd");
  kp_ = gains.kp;
  ki_ = gains.ki;
  kd_ = gains.kd;
  integral_limit_ = limit_or_infinity(gains.integral_limit, axes, "integral_limit");
  output_limit_ = limit_or_infinity(gains.output_limit, axes, "output_limit");
  integral_term_ = PidVector::Zero(axes);
  previous_error_ = PidVector::Zero(axes);
}

void VectorPid::check_size(const Eigen::Ref<const Eigen::VectorXd>& v, const char* what) const {
  if (v.size() != axes()) {
    throw std::invalid_argument(std::string("VectorPid: ") + what + " has " + std::to_string(v.size()) +
                                " entries; this controller has " + std::to_string(axes()) + " axes");
  }
}

PidVector VectorPid::update(const Eigen::Ref<const Eigen::VectorXd>& error,
                            const Eigen::Ref<const Eigen::VectorXd>& error_rate) {
  check_size(error, "the error");
  check_size(error_rate, "the error rate");
  PidVector output(axes());
  for (int i = 0; i < axes(); ++i) {
    const double proportional_and_derivative = kp_[i] * error[i] + kd_[i] * error_rate[i];
    const double increment = ki_[i] * error[i] * period_s_;
    const double candidate = std::clamp(integral_term_[i] + increment, -integral_limit_[i], integral_limit_[i]);
    const double unsaturated = proportional_and_derivative + candidate;
    // Conditional integration: no further growth while the output is pushed past its limit.
    const bool winding_up = std::abs(unsaturated) > output_limit_[i] && increment * unsaturated > 0.0;
    if (!winding_up) integral_term_[i] = candidate;
    output[i] = std::clamp(proportional_and_derivative + integral_term_[i], -output_limit_[i], output_limit_[i]);
  }
  previous_error_ = error;
  has_previous_error_ = true;
  return output;
}

PidVector VectorPid::update(const Eigen::Ref<const Eigen::VectorXd>& error) {
  check_size(error, "the error");
  PidVector rate = PidVector::Zero(axes());
  if (has_previous_error_) rate = (error - previous_error_) / period_s_;
  return update(error, rate);
}

void VectorPid::set_integral_term(const Eigen::Ref<const Eigen::VectorXd>& term) {
  check_size(term, "the integral term");
  if (!term.allFinite()) throw std::invalid_argument("VectorPid: the integral term must be finite");
  integral_term_ = term.cwiseMax(-integral_limit_).cwiseMin(integral_limit_);
}

void VectorPid::reset() {
  integral_term_.setZero();
  previous_error_.setZero();
  has_previous_error_ = false;
}

}  // namespace trady
