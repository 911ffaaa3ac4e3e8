#include "trady/controllers/saturation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace trady {

SaturationReport saturate(Eigen::Ref<Eigen::VectorXd> thrusts_n, double max_thrust_n) {
  if (!(max_thrust_n > 0.0) || !std::isfinite(max_thrust_n)) {
    throw std::invalid_argument("saturate: the thrust limit must be finite and > 0 N, got " +
                                std::to_string(max_thrust_n));
  }
  SaturationReport report;
  for (Eigen::Index i = 0; i < thrusts_n.size(); ++i) {
    const double wanted = thrusts_n[i];
    const double given = std::clamp(wanted, 0.0, max_thrust_n);
    const double clip = std::abs(wanted - given);
    thrusts_n[i] = given;
    if (clip > 0.0) ++report.clipped_rotors;
    report.max_clip_n = std::max(report.max_clip_n, clip);
    report.total_clip_n += clip;
  }
  return report;
}

}  // namespace trady
