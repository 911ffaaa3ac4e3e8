#include "trady/dynamics/interaction_force.hpp"

#include <cmath>
#include <stdexcept>

namespace trady {

void validate(const InteractionParameters& parameters) {
  if (!std::isfinite(parameters.scale) || !std::isfinite(parameters.gain_n)) {
    throw std::invalid_argument("InteractionParameters: scale and gain_n [N] must be finite");
  }
  if (!(parameters.range_m > 0.0) || !std::isfinite(parameters.range_m)) {
    throw std::invalid_argument("InteractionParameters: range_m must be a finite value > 0 [m]");
  }
  if (!(parameters.softening_m > 0.0) || !std::isfinite(parameters.softening_m)) {
    throw std::invalid_argument("InteractionParameters: softening_m must be a finite value > 0 [m]");
  }
}

Eigen::Vector3d interaction_force(const InteractionParameters& parameters, const Eigen::Vector3d& relative_position_m) {
  if (!parameters.enabled) {
    return Eigen::Vector3d::Zero();
  }
  const double distance_squared = relative_position_m.squaredNorm();
  const double range_squared = parameters.range_m * parameters.range_m;
  if (!(distance_squared < range_squared)) {
    return Eigen::Vector3d::Zero();
  }
  const double falloff = 1.0 - distance_squared / range_squared;
  const double radial = falloff * falloff;
  const double cosine_below =
      -relative_position_m.z() / std::sqrt(distance_squared + parameters.softening_m * parameters.softening_m);
  const double cone = 0.25 * (1.0 + cosine_below) * (1.0 + cosine_below);
  return {0.0, 0.0, -parameters.scale * parameters.gain_n * radial * cone};
}

}  // namespace trady
