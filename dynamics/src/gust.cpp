#include "trady/dynamics/gust.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace trady {

void validate(const GustParameters& parameters) {
  if (!std::isfinite(parameters.scale) || !parameters.mean_n.allFinite()) {
    throw std::invalid_argument("GustParameters: scale and mean_n must be finite");
  }
  if (!parameters.sigma_n.allFinite() || (parameters.sigma_n.array() < 0.0).any()) {
    throw std::invalid_argument("GustParameters: sigma_n must be finite and >= 0 on every axis [N]");
  }
  if (!(parameters.correlation_time_s > 0.0) || !std::isfinite(parameters.correlation_time_s)) {
    throw std::invalid_argument("GustParameters: correlation_time_s must be a finite value > 0 [s], got " +
                                std::to_string(parameters.correlation_time_s));
  }
}

GustProcess::GustProcess(GustParameters parameters) : parameters_(std::move(parameters)) {
  validate(parameters_);
  value_n_ = parameters_.mean_n;
}

void GustProcess::reset(std::mt19937_64& engine) {
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int k = 0; k < 3; ++k) {
    value_n_[k] = parameters_.mean_n[k] + parameters_.sigma_n[k] * normal(engine);
  }
}

void GustProcess::step(double dt_s, std::mt19937_64& engine) {
  if (!(dt_s >= 0.0) || !std::isfinite(dt_s)) {
    throw std::invalid_argument("GustProcess::step: the step must be a finite value >= 0 [s], got " +
                                std::to_string(dt_s));
  }
  const double phi = std::exp(-dt_s / parameters_.correlation_time_s);
  const double innovation = std::sqrt(std::max(0.0, 1.0 - phi * phi));
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int k = 0; k < 3; ++k) {
    const double mean = parameters_.mean_n[k];
    value_n_[k] = mean + phi * (value_n_[k] - mean) + parameters_.sigma_n[k] * innovation * normal(engine);
  }
}

Eigen::Vector3d GustProcess::force_n() const {
  return parameters_.enabled ? Eigen::Vector3d(parameters_.scale * value_n_) : Eigen::Vector3d::Zero();
}

}  // namespace trady
