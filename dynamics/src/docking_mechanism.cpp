#include "trady/dynamics/docking_mechanism.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace trady {
namespace {

void require_positive(double value, const char* field, const char* unit) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument(std::string("DockingMechanismParameters: ") + field + " must be a finite value > 0 [" +
                                unit + "], got " + std::to_string(value));
  }
}

// 1 for t ≤ 0, 0 for t ≥ 1, 1 − (3t² − 2t³) between: C¹ with zero slope at both ends.
double falling_smoothstep(double t) {
  const double u = std::clamp(t, 0.0, 1.0);
  return 1.0 - u * u * (3.0 - 2.0 * u);
}

// Width of the band beyond the capture radius over which guidance and magnet fade out [m].
double lateral_band(const DockingMechanismParameters& p) {
  return std::min(0.1 * p.capture_radius_m, p.drogue_radius_m - p.capture_radius_m);
}

// ℓ(ρ): 1 within the capture radius, 0 beyond capture radius + band.
double lateral_fade(const DockingMechanismParameters& p, double lateral_distance_m) {
  return falling_smoothstep((lateral_distance_m - p.capture_radius_m) / lateral_band(p));
}

}  // namespace

void validate(const DockingMechanismParameters& parameters) {
  require_positive(parameters.docked_distance_m, "docked_distance_m", "m");
  require_positive(parameters.drogue_radius_m, "drogue_radius_m", "m");
  require_positive(parameters.capture_radius_m, "capture_radius_m", "m");
  require_positive(parameters.drogue_depth_m, "drogue_depth_m", "m");
  require_positive(parameters.guidance_stiffness_n_per_m, "guidance_stiffness_n_per_m", "N/m");
  require_positive(parameters.guidance_damping_n_s_per_m, "guidance_damping_n_s_per_m", "N s/m");
  require_positive(parameters.magnet_force_n, "magnet_force_n", "N");
  require_positive(parameters.magnet_range_m, "magnet_range_m", "m");
  require_positive(parameters.seat_stiffness_n_per_m, "seat_stiffness_n_per_m", "N/m");
  require_positive(parameters.seat_damping_n_s_per_m, "seat_damping_n_s_per_m", "N s/m");
  require_positive(parameters.seat_damping_depth_m, "seat_damping_depth_m", "m");
  if (!(parameters.capture_radius_m < parameters.drogue_radius_m)) {
    throw std::invalid_argument(
        "DockingMechanismParameters: capture_radius_m (" + std::to_string(parameters.capture_radius_m) +
        " m) must be smaller than drogue_radius_m (" + std::to_string(parameters.drogue_radius_m) + " m)");
  }
}

double docking_gap(const DockingMechanismParameters& parameters, const Eigen::Vector3d& relative_position_m) {
  return relative_position_m.x() - parameters.docked_distance_m;
}

DockingMechanismForces docking_mechanism_forces(const DockingMechanismParameters& parameters,
                                                const Eigen::Vector3d& relative_position_m,
                                                const Eigen::Vector3d& relative_velocity_mps, bool magnet_on) {
  DockingMechanismForces forces;
  const double gap = docking_gap(parameters, relative_position_m);
  const Eigen::Vector2d lateral = relative_position_m.tail<2>();
  const double lateral_weight = lateral_fade(parameters, lateral.norm());

  // Guidance: the cone centres the probe, the more strongly the deeper it is.
  const double depth_weight = falling_smoothstep(gap / parameters.drogue_depth_m);
  const double guidance_weight = depth_weight * lateral_weight;
  if (guidance_weight > 0.0) {
    const Eigen::Vector2d lateral_force =
        -guidance_weight * (parameters.guidance_stiffness_n_per_m * lateral +
                            parameters.guidance_damping_n_s_per_m * relative_velocity_mps.tail<2>());
    forces.guidance_n.tail<2>() = lateral_force;
  }

  // Magnet: a pull towards the seat that falls off quadratically over its range.
  if (magnet_on && gap < parameters.magnet_range_m) {
    const double remaining = gap <= 0.0 ? 1.0 : 1.0 - gap / parameters.magnet_range_m;
    forces.magnet_n.x() = -parameters.magnet_force_n * remaining * remaining * lateral_weight;
  }

  // Seat: a one-sided penalty with damping that ramps in with the penetration (only for a captured probe).
  if (gap < 0.0 && lateral_weight > 0.0) {
    const double penetration = -gap;
    const double damping_weight = std::min(1.0, penetration / parameters.seat_damping_depth_m);
    forces.seat_n.x() = lateral_weight * std::max(0.0, parameters.seat_stiffness_n_per_m * penetration -
                                                           parameters.seat_damping_n_s_per_m * damping_weight *
                                                               relative_velocity_mps.x());
  }
  return forces;
}

Eigen::Vector3d docking_mechanism_force(const DockingMechanismParameters& parameters,
                                        const Eigen::Vector3d& relative_position_m,
                                        const Eigen::Vector3d& relative_velocity_mps, bool magnet_on) {
  return docking_mechanism_forces(parameters, relative_position_m, relative_velocity_mps, magnet_on).total();
}

bool probe_in_drogue(const DockingMechanismParameters& parameters, const Eigen::Vector3d& relative_position_m) {
  return docking_gap(parameters, relative_position_m) < parameters.drogue_depth_m &&
         relative_position_m.tail<2>().norm() <= parameters.capture_radius_m;
}

bool probe_seated(const DockingMechanismParameters& parameters, const Eigen::Vector3d& relative_position_m) {
  return docking_gap(parameters, relative_position_m) <= 0.0 &&
         relative_position_m.tail<2>().norm() <= parameters.capture_radius_m;
}

}  // namespace trady
