#pragma once
// Falsification: search the disturbances and model errors of a mission for the worst case of a
// specification, by minimising the specification's robustness (> 0 satisfied, < 0 violated) with a
// derivative-free NLopt optimiser. Every evaluation is one deterministic mission run, so the worst
// case found is a scenario that replays exactly.

#include <cstdint>
#include <string>
#include <vector>

#include "trady/robot/mission.hpp"

namespace trady {

/// What must hold.
enum class FalsificationSpec {
  /// After each controller switch, |z − z_target| of the units' mean altitude ≤ limit within 5 s
  /// (robustness: limit − the largest excursion over the switches, in metres; a run without a switch
  /// scores −limit, i.e. it never docked).
  kAltitudeAfterSwitch,
  /// No snag: while the probe is at or inside the drogue's mouth, its true lateral error stays within
  /// the capture radius (robustness: min over those trace samples of capture radius − ρ, in metres;
  /// +capture radius when the probe never reaches the mouth).
  kNoSnag,
};

/// "altitude" or "no_snag".
[[nodiscard]] std::string to_string(FalsificationSpec spec);
/// @throws std::invalid_argument naming the known specifications.
[[nodiscard]] FalsificationSpec falsification_spec_from_string(const std::string& name);

/// The search space. Each evaluation sets, on top of the base scenario: a lateral push on the male
/// (start time, direction in the horizontal plane, magnitude, for push_ticks control ticks) as a
/// scenario input, the male's start offset (y, z), and each unit's mass scale.
struct FalsificationSpace {
  double push_earliest_s = 4.0;
  double push_latest_s = 14.0;
  double push_max_n = 3.0;          ///< |F| ∈ [0, push_max_n] [N]
  long push_ticks = 60;             ///< duration in 5 ms control ticks
  double offset_max_m = 0.05;       ///< male start offset in y and z ∈ ±offset_max_m [m]
  double mass_scale_spread = 0.05;  ///< each unit's mass_scale ∈ base ± spread
};

struct FalsificationOptions {
  FalsificationSpec spec = FalsificationSpec::kAltitudeAfterSwitch;
  double altitude_limit_m = 0.1;  ///< kAltitudeAfterSwitch
  int evaluations = 60;           ///< mission runs in all (≥ 2)
  int restarts = 3;               ///< the budget is split over this many local searches (≥ 1)
  std::uint64_t seed = 1;         ///< draws the local searches' starting points
  FalsificationSpace space;
};

/// The parameter vector of one evaluation, in natural units.
struct FalsificationPoint {
  double push_time_s = 0.0;
  double push_direction_rad = 0.0;  ///< 0: +y of {W}
  double push_magnitude_n = 0.0;
  double offset_y_m = 0.0;
  double offset_z_m = 0.0;
  double female_mass_scale = 1.0;
  double male_mass_scale = 1.0;
};

struct FalsificationResult {
  double nominal_robustness = 0.0;  ///< of the base scenario itself
  double best_robustness = 0.0;     ///< the smallest found
  FalsificationPoint best;
  MissionConfig worst_case;  ///< the base scenario with `best` applied: replays to best_robustness
  int evaluations = 0;
  std::vector<double> history;  ///< robustness of every evaluation, in order
  [[nodiscard]] bool falsified() const { return best_robustness < 0.0; }
};

/// The robustness of `spec` on a finished run.
[[nodiscard]] double specification_robustness(FalsificationSpec spec, const MissionRun& run,
                                              double altitude_limit_m = 0.1);

/// The base scenario with a point applied.
[[nodiscard]] MissionConfig apply_falsification_point(const MissionConfig& base, const FalsificationSpace& space,
                                                      const FalsificationPoint& point);

/// Minimises the robustness over the space with NLopt's COBYLA from `restarts` seeded starting
/// points (the first is the space's centre), `evaluations` mission runs in all.
/// @throws std::invalid_argument for an invalid budget or space.
[[nodiscard]] FalsificationResult falsify(const MissionConfig& base, const FalsificationOptions& options);

}  // namespace trady
