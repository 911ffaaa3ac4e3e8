#pragma once
// Falsification: search the disturbances and model errors of a mission for the worst case of a
// specification, by minimising the specification's robustness (> 0 satisfied, < 0 violated) with
// derivative-free NLopt optimisers: local COBYLA searches from seeded starting points, or a global
// search (controlled random search, CRS2 with local mutation) polished by COBYLA. Every evaluation
// is one deterministic mission run, so the worst case found is a scenario that replays exactly.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "trady/robot/mission.hpp"
#include "trady/verification/campaign.hpp"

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

/// How the space is searched.
enum class FalsificationMethod {
  /// NLopt LN_COBYLA from `restarts` starting points (the centre of the space, then seeded draws).
  kLocal,
  /// NLopt GN_CRS2_LM (controlled random search with local mutation, seeded, from a population
  /// that includes the centre) over global_share of the evaluations, then LN_COBYLA from the best
  /// point found over the rest.
  kGlobal,
};

/// "local" or "global".
[[nodiscard]] std::string to_string(FalsificationMethod method);
/// @throws std::invalid_argument naming the known methods.
[[nodiscard]] FalsificationMethod falsification_method_from_string(const std::string& name);

/// The search space. Each evaluation sets, on top of the base scenario: a lateral push on the male
/// (start time, direction in the horizontal plane, magnitude, for push_ticks control ticks) as a
/// scenario input, the male's start offset (y, z), each unit's mass scale, the level of the random
/// gust (its σ, both units) and the strength of the downwash between the units (its gain), the last
/// two as factors on the scenario's own values.
struct FalsificationSpace {
  double push_earliest_s = 4.0;
  double push_latest_s = 14.0;
  double push_max_n = 3.0;          ///< |F| ∈ [0, push_max_n] [N]
  long push_ticks = 60;             ///< duration in 5 ms control ticks
  double offset_max_m = 0.05;       ///< male start offset in y and z ∈ ±offset_max_m [m]
  double mass_scale_spread = 0.05;  ///< each unit's mass_scale ∈ base ± spread
  /// disturbances.gust.sigma_n = the scenario's × a factor in this range (0 ≤ lo ≤ hi; [1, 1] keeps it).
  UniformRange gust_sigma_scale{0.5, 1.5};
  /// disturbances.interaction.gain_n = the scenario's × a factor in this range (0 ≤ lo ≤ hi).
  UniformRange interaction_gain_scale{0.5, 1.5};
};

struct FalsificationOptions {
  FalsificationSpec spec = FalsificationSpec::kAltitudeAfterSwitch;
  double altitude_limit_m = 0.1;  ///< kAltitudeAfterSwitch
  FalsificationMethod method = FalsificationMethod::kLocal;
  int evaluations = 60;  ///< mission runs in all (≥ 2), the nominal scenario's own run not counted
  int restarts = 3;      ///< kLocal: the budget is split over this many local searches (≥ 1)
  /// kGlobal: the share of `evaluations` for the global search, in (0, 1]; the rest polishes (at
  /// least n + 1 = 10 evaluations go to the global search when the budget allows).
  double global_share = 0.75;
  std::uint64_t seed = 1;  ///< draws the starting points (kLocal) or seeds NLopt's generator (kGlobal)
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
  double gust_sigma_scale = 1.0;        ///< factor on the scenario's gust σ
  double interaction_gain_scale = 1.0;  ///< factor on the scenario's downwash gain
};

struct FalsificationResult {
  double nominal_robustness = 0.0;  ///< of the base scenario itself
  double best_robustness = 0.0;     ///< the smallest found
  FalsificationPoint best;
  MissionConfig worst_case;  ///< the base scenario with `best` applied: replays to best_robustness
  int evaluations = 0;
  int global_evaluations = 0;   ///< kGlobal: those of the global search (the first ones)
  std::vector<double> history;  ///< robustness of every evaluation, in order
  [[nodiscard]] bool falsified() const { return best_robustness < 0.0; }
};

/// The robustness of `spec` on a finished run.
[[nodiscard]] double specification_robustness(FalsificationSpec spec, const MissionRun& run,
                                              double altitude_limit_m = 0.1);

/// The base scenario with a point applied.
[[nodiscard]] MissionConfig apply_falsification_point(const MissionConfig& base, const FalsificationSpace& space,
                                                      const FalsificationPoint& point);

/// Minimises the robustness over the space with options.method, `evaluations` mission runs in all.
/// Every configuration evaluated (and worst_case) starts from `base`; a configuration's scenario YAML
/// (to_yaml, parse_scenario) reads back bit for bit, so worst_case's YAML replays to best_robustness
/// exactly.
/// @throws std::invalid_argument for an invalid budget, share or space, or a base scenario that does
///         not validate.
[[nodiscard]] FalsificationResult falsify(const MissionConfig& base, const FalsificationOptions& options);

/// What a specification reads on a run, sample by sample, to plot the worst case.
struct SpecificationTrace {
  FalsificationSpec spec = FalsificationSpec::kAltitudeAfterSwitch;
  /// kAltitudeAfterSwitch: the allowed |error| [m]; kNoSnag: the capture radius [m].
  double limit = 0.0;
  std::vector<double> time_s;
  std::vector<std::string> locations;  ///< the location of each sample
  /// kAltitudeAfterSwitch: the units' mean altitude − its target (the female's start altitude) [m];
  /// kNoSnag: the probe's true lateral error ρ in approach and docking [m] (NaN elsewhere).
  std::vector<double> signal;
  /// Whether the specification reads the sample: inside a switch window (kAltitudeAfterSwitch), or
  /// with the probe at or inside the drogue's mouth (kNoSnag).
  std::vector<bool> checked;
  std::vector<double> female_z_error_m;  ///< z − z_start of each unit [m]
  std::vector<double> male_z_error_m;
  std::vector<double> switch_times_s;                ///< the controller switches [s]
  std::vector<std::pair<double, double>> windows_s;  ///< kAltitudeAfterSwitch: [switch, switch + 5 s] [s]
  /// limit − the largest |signal| (kAltitudeAfterSwitch) or ρ (kNoSnag) over the checked samples;
  /// computed from these samples, it equals specification_robustness() on the same run.
  double robustness = 0.0;
};

/// The samples of `run` that `spec` reads: output samples of the trace (and, for kNoSnag, the
/// state just before a snag).
[[nodiscard]] SpecificationTrace specification_trace(FalsificationSpec spec, const MissionRun& run,
                                                     double altitude_limit_m = 0.1);

}  // namespace trady
