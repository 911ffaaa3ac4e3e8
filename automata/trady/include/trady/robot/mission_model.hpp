#pragma once
// The TRADY mission as a model: the automaton of a base scenario, indexed by the values a campaign
// varies (the male's start offset, the gust and noise levels, the units' mass scales, the
// downwash's gain), with the scenario's own operator commands as its base input timeline. Specs,
// campaigns, property tests and falsification of the generic API then run on the mission as on
// any model (`trady verify SCENARIO --spec FORMULA --runs N`).

#include "trady/automata/model.hpp"
#include "trady/robot/mission_config.hpp"

namespace trady {

/// Parameters (declared by the automaton, so that specs can read them), with the ranges of the
/// mission's own campaign: male_offset_x_m, male_offset_y_m ∈ [−0.1, 0.1] m and male_offset_z_m ∈
/// [−0.05, 0.05] m (added to the male's start position), gust_sigma_scale, noise_scale and
/// interaction_gain_scale ∈ [0.5, 1.5] (factors on the scenario's gust σ, sensor noise and downwash
/// gain), female_mass_scale and male_mass_scale ∈ the scenario's ± 0.03 (default the scenario's).
/// A run's seed is its noise seed.
/// @throws std::invalid_argument for a base scenario that does not validate.
[[nodiscard]] Model mission_model(const MissionConfig& base, std::string name = "mission");

/// The base scenario with `values` (in the order above) applied.
/// @throws std::invalid_argument when the result does not validate.
[[nodiscard]] MissionConfig mission_model_config(const MissionConfig& base, const ParameterValues& values);

}  // namespace trady
