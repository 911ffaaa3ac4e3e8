#pragma once
// Monte Carlo campaigns over the TRADY assembly/disassembly mission: many runs of one base
// scenario, each with its own randomly drawn start offset, disturbance levels and model error, run
// in parallel, summarised per run.
//
// Reproducibility: run i of a campaign draws its parameters and its mission seed from a generator
// keyed by (campaign seed, i) alone (splitmix64), and a mission is deterministic for its
// configuration. So a run's record does not depend on the number of threads, on the order in which
// runs finish, or on which other runs are in the campaign: a shard [first, first + count) holds
// exactly the records of those indices in the full campaign (run_campaign_shard(), merge_shards()).

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "trady/robot/mission_config.hpp"
#include "trady/verification/random_keys.hpp"

namespace trady {

/// A closed interval [lo, hi] for a uniform draw (lo = hi draws the constant).
struct UniformRange {
  double lo = 0.0;
  double hi = 0.0;
};

/// The ranges each run draws from, uniformly and independently.
struct CampaignRanges {
  /// The male's start position is the scenario's plus an offset in the box ±half-widths [m] ({W}).
  Eigen::Vector3d male_offset_half_width_m = Eigen::Vector3d(0.1, 0.1, 0.05);
  /// Multiplies σ of the scenario's gust (both units; its mean is kept) (≥ 0).
  UniformRange gust_sigma_scale{0.5, 1.5};
  /// Multiplies the scale of the scenario's sensor noise (≥ 0).
  UniformRange noise_scale{0.5, 1.5};
  /// Model error, per unit, added to the scenario's value: mass_scale ± this (≥ 0) …
  double mass_scale_half_width = 0.03;
  /// … inertia_scale ± this (≥ 0) …
  double inertia_scale_half_width = 0.05;
  /// … and each rotor's efficiency ± this, independently per rotor (≥ 0).
  double efficiency_half_width = 0.03;
  /// Multiplies the downwash interaction's gain_n (≥ 0).
  UniformRange interaction_gain_scale{0.5, 1.5};

  /// @throws std::invalid_argument naming the field when a half-width is negative or non-finite,
  ///         or a range has lo > hi or lo < 0.
  void validate() const;
};

/// What one run drew, as the values that went into its configuration.
struct DrawnParameters {
  Eigen::Vector3d male_offset_m = Eigen::Vector3d::Zero();  ///< added to the male's start position [m]
  double gust_sigma_scale = 1.0;
  double noise_scale = 1.0;        ///< factor on the scenario's noise scale
  double female_mass_scale = 1.0;  ///< the female's mass_scale as run (scenario's + drawn deviation)
  double male_mass_scale = 1.0;
  double female_inertia_scale = 1.0;
  double male_inertia_scale = 1.0;
  Eigen::Vector4d female_efficiency = Eigen::Vector4d::Ones();  ///< as run
  Eigen::Vector4d male_efficiency = Eigen::Vector4d::Ones();
  double interaction_gain_scale = 1.0;
};

struct CampaignOptions {
  long runs = 100;  ///< size of the campaign (≥ 1)
  std::uint64_t seed = 1;
  /// Worker threads (≥ 0; 0 = one per hardware thread). Never more than the runs to do.
  int jobs = 1;
  CampaignRanges ranges;
  /// Trace sample period of the campaign's runs [s] (> 0). The trace is only used to measure the
  /// altitude excursions after the switches and is dropped after each run; 0.05 s resolves the
  /// ≈ 3 s settling after a switch while keeping a run's trace below about 1 MB.
  double output_period_s = 0.05;
  /// Called after each finished run with the runs done so far and the shard's total, from the
  /// worker threads but never concurrently (under a lock), `done` increasing by one per call.
  /// Should return quickly.
  std::function<void(long done, long total)> progress;
  /// Asked before each run starts (from the worker threads); once it returns true no new run
  /// starts, the runs in progress finish, and the result holds the finished runs (interrupted).
  std::function<bool()> stop_requested;
};

/// One run of a campaign.
struct RunRecord {
  long index = 0;
  std::uint64_t seed = 0;  ///< the mission's config.seed
  DrawnParameters parameters;
  /// MissionSummary::outcome: "complete", "abort", "abort_docked" or "incomplete".
  std::string outcome;
  std::string abort_cause;                   ///< label of the hazard edge (aborts only), e.g. "snag"
  std::string abort_from;                    ///< the location the abort left (aborts only)
  std::string last_location;                 ///< where the run ended
  std::string status;                        ///< the simulator's status ("completed" unless it failed)
  bool assembled = false;                    ///< reached to_assembled (the probe was captured)
  bool disassembled = false;                 ///< assembled and reached complete
  std::optional<double> docking_duration_s;  ///< assemble command → capture [s]
  int alignment_retries = 0;                 ///< approach → standby (¬#1)
  int docking_retries = 0;                   ///< docking → approach (¬#2)
  /// Largest |z − z_target| of the mean altitude within 5 s after the unit → assembled switch [m].
  std::optional<double> docking_switch_excursion_m;
  /// The same after the assembled → unit switch [m].
  std::optional<double> undocking_switch_excursion_m;
  double simulated_s = 0.0;
  double wall_time_s = 0.0;  ///< this run's own time (machine-dependent) [s]

  /// Empty for a complete run; otherwise the abort cause (e.g. "snag"), or "incomplete: <last
  /// location>" (with " (<status>)" when the simulator stopped with a status other than completed).
  [[nodiscard]] std::string failure_cause() const;
};

/// The records of a campaign (or of a shard of one), sorted by index.
struct CampaignResult {
  MissionConfig base;  ///< the scenario the runs were drawn around
  std::uint64_t seed = 1;
  long runs = 0;   ///< size of the whole campaign
  long first = 0;  ///< this result holds indices [first, first + records.size())
  int jobs = 1;    ///< threads used (summed over merged shards)
  CampaignRanges ranges;
  double output_period_s = 0.05;
  /// In index order; after an interrupt only the finished runs (so the indices can have gaps).
  std::vector<RunRecord> records;
  double wall_time_s = 0.0;  ///< elapsed time of the campaign (max over merged shards) [s]
  bool interrupted = false;  ///< stop_requested() ended the campaign before every run started

  /// records.size() / wall_time_s (0 when no time was measured).
  [[nodiscard]] double runs_per_second() const;
};

/// The configuration of run `index`: `base` with the parameters drawn for (options.seed, index),
/// config.seed derived from the same key, and options.output_period_s. `drawn` (optional) receives
/// what was drawn.
/// @throws std::invalid_argument for bad ranges or when the drawn configuration is out of range
///         (MissionConfig::validate()).
MissionConfig campaign_run_config(const MissionConfig& base, const CampaignOptions& options, long index,
                                  DrawnParameters* drawn = nullptr);

/// Runs the whole campaign, indices [0, options.runs), on options.jobs threads.
/// @throws std::invalid_argument for runs < 1, jobs < 0, bad ranges or output period, a base
///         scenario that does not validate, or ranges that take it out of its valid range (e.g.
///         an efficiency above 2); the first exception thrown by a run otherwise.
CampaignResult run_campaign(const MissionConfig& base, const CampaignOptions& options);

/// Runs indices [first, first + count) of the campaign of options.runs runs (options.runs is only
/// checked against the range): the records are those of the same indices in run_campaign().
/// @throws std::invalid_argument for first < 0, count < 1, first + count > options.runs, and as
///         run_campaign().
CampaignResult run_campaign_shard(const MissionConfig& base, const CampaignOptions& options, long first, long count);

/// Joins shards of one campaign (same seed, size and ranges) into one result sorted by index.
/// @throws std::invalid_argument for no shards, shards of different campaigns, or overlapping
///         indices.
CampaignResult merge_shards(std::vector<CampaignResult> shards);

}  // namespace trady
