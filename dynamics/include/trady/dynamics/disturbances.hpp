#pragma once
// All disturbance models of a run in one parameter set.

#include "trady/dynamics/gust.hpp"
#include "trady/dynamics/interaction_force.hpp"
#include "trady/dynamics/sensor_noise.hpp"

namespace trady {

/// The disturbance switches and levels of one simulation run; each part has its own `enabled` flag
/// and `scale`. All off by default.
struct DisturbanceParameters {
  GustParameters gust;
  SensorNoiseParameters sensor_noise;
  InteractionParameters interaction;
};

/// validate() of every part. @throws std::invalid_argument naming the part.
void validate(const DisturbanceParameters& parameters);

}  // namespace trady
