#include "trady/verification/campaign.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>

#include "trady/automata/text_format.hpp"
#include "trady/robot/mission.hpp"
#include "trady/robot/mission_report.hpp"
#include "trady/verification/random_keys.hpp"

namespace trady {
namespace {

namespace loc = mission_location;
using Clock = std::chrono::steady_clock;

void require(bool condition, const std::string& message) {
  if (!condition) throw std::invalid_argument(message);
}

void check_range(const UniformRange& r, const std::string& name) {
  require(std::isfinite(r.lo) && std::isfinite(r.hi), "campaign ranges: " + name + " must be finite (got [" +
                                                          format_number(r.lo) + ", " + format_number(r.hi) + "])");
  require(r.lo >= 0.0 && r.lo <= r.hi, "campaign ranges: " + name + " must satisfy 0 ≤ lo ≤ hi (got [" +
                                           format_number(r.lo) + ", " + format_number(r.hi) + "])");
}

void check_half_width(double w, const std::string& name) {
  require(std::isfinite(w) && w >= 0.0,
          "campaign ranges: " + name + " must be a finite half-width ≥ 0 (got " + format_number(w) + ")");
}

// Whether base ± the model-error half-widths stays within MissionConfig's ranges, with a message
// naming the scenario key and the half-width to reduce.
void check_model_error_reach(const MissionConfig& base, const CampaignRanges& r) {
  for (const auto& [unit, cfg] : {std::pair<const char*, const UnitConfig*>{"female", &base.female},
                                  std::pair<const char*, const UnitConfig*>{"male", &base.male}}) {
    const std::string key = std::string("units.") + unit + ".";
    require(cfg->mass_scale - r.mass_scale_half_width > 0.0,
            "campaign ranges: " + key + "mass_scale = " + format_number(cfg->mass_scale) + " − " +
                format_number(r.mass_scale_half_width) + " can reach 0; reduce mass_scale_half_width");
    require(cfg->inertia_scale - r.inertia_scale_half_width > 0.0,
            "campaign ranges: " + key + "inertia_scale = " + format_number(cfg->inertia_scale) + " − " +
                format_number(r.inertia_scale_half_width) + " can reach 0; reduce inertia_scale_half_width");
    for (int i = 0; i < 4; ++i) {
      const double e = cfg->efficiency[i];
      require(e - r.efficiency_half_width > 0.0 && e + r.efficiency_half_width <= 2.0,
              "campaign ranges: " + key + "efficiency[" + std::to_string(i) + "] = " + format_number(e) + " ± " +
                  format_number(r.efficiency_half_width) + " leaves (0, 2]; reduce efficiency_half_width");
    }
  }
}

void check_options(const MissionConfig& base, const CampaignOptions& options) {
  require(options.runs >= 1, "campaign: runs must be ≥ 1 (got " + std::to_string(options.runs) + ")");
  require(options.jobs >= 0,
          "campaign: jobs must be ≥ 0 (0 = one per hardware thread; got " + std::to_string(options.jobs) + ")");
  require(std::isfinite(options.output_period_s) && options.output_period_s > 0.0,
          "campaign: output_period_s must be > 0 (got " + format_number(options.output_period_s) + ")");
  options.ranges.validate();
  try {
    base.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("campaign: the base scenario is invalid: ") + e.what());
  }
  check_model_error_reach(base, options.ranges);
}

std::optional<double> max_excursion(const MissionSummary& s, bool to_assembled) {
  std::optional<double> result;
  for (const SwitchSummary& w : s.switches) {
    if (w.to_assembled != to_assembled) continue;
    result = std::max(result.value_or(0.0), w.altitude_excursion_m);
  }
  return result;
}

RunRecord record_of(long index, const MissionConfig& config, const DrawnParameters& drawn, const MissionRun& run) {
  const MissionSummary s = summarize(run);
  RunRecord r;
  r.index = index;
  r.seed = config.seed;
  r.parameters = drawn;
  r.outcome = s.outcome;
  r.abort_cause = s.abort_cause;
  r.status = std::string(to_string(s.status));
  r.last_location = s.visits.empty() ? std::string() : s.visits.back().location;
  if ((s.outcome == loc::kAbort || s.outcome == loc::kAbortDocked) && s.visits.size() >= 2) {
    r.abort_from = s.visits[s.visits.size() - 2].location;
  }
  r.assembled = std::any_of(s.visits.begin(), s.visits.end(),
                            [](const LocationVisit& v) { return v.location == loc::kToAssembled; });
  r.disassembled = r.assembled && s.outcome == "complete";
  r.docking_duration_s = s.docking_duration_s;
  r.alignment_retries = s.alignment_retries;
  r.docking_retries = s.docking_retries;
  r.docking_switch_excursion_m = max_excursion(s, true);
  r.undocking_switch_excursion_m = max_excursion(s, false);
  r.simulated_s = s.simulated_s;
  r.wall_time_s = run.wall_time_s;
  return r;
}

// The first failure of the workers, by run index (so that the message does not depend on timing).
struct WorkerFailure {
  long index = std::numeric_limits<long>::max();
  std::uint64_t seed = 0;
  bool invalid_argument = false;
  std::string message;
};

}  // namespace

void CampaignRanges::validate() const {
  for (int k = 0; k < 3; ++k) {
    check_half_width(male_offset_half_width_m[k], "male_offset_half_width_m[" + std::to_string(k) + "]");
  }
  check_range(gust_sigma_scale, "gust_sigma_scale");
  check_range(noise_scale, "noise_scale");
  check_half_width(mass_scale_half_width, "mass_scale_half_width");
  check_half_width(inertia_scale_half_width, "inertia_scale_half_width");
  check_half_width(efficiency_half_width, "efficiency_half_width");
  check_range(interaction_gain_scale, "interaction_gain_scale");
}

std::string RunRecord::failure_cause() const {
  if (outcome == "complete") return {};
  if (outcome == loc::kAbort || outcome == loc::kAbortDocked) {
    return abort_cause.empty() ? std::string("abort: unknown cause") : abort_cause;
  }
  std::string cause = "incomplete: " + (last_location.empty() ? std::string("?") : last_location);
  if (status != "completed") cause += " (" + status + ")";
  return cause;
}

double CampaignResult::runs_per_second() const {
  return wall_time_s > 0.0 ? static_cast<double>(records.size()) / wall_time_s : 0.0;
}

MissionConfig campaign_run_config(const MissionConfig& base, const CampaignOptions& options, long index,
                                  DrawnParameters* drawn) {
  require(index >= 0, "campaign_run_config: index must be ≥ 0 (got " + std::to_string(index) + ")");
  const CampaignRanges& r = options.ranges;
  r.validate();
  SplitMix64 g(campaign_run_key(options.seed, index));
  MissionConfig c = base;
  // The order of the draws is part of the campaign's definition: append new ones at the end.
  c.seed = g.next();
  DrawnParameters d;
  for (int k = 0; k < 3; ++k) d.male_offset_m[k] = g.symmetric(r.male_offset_half_width_m[k]);
  d.gust_sigma_scale = g.uniform(r.gust_sigma_scale.lo, r.gust_sigma_scale.hi);
  d.noise_scale = g.uniform(r.noise_scale.lo, r.noise_scale.hi);
  d.female_mass_scale = base.female.mass_scale + g.symmetric(r.mass_scale_half_width);
  d.male_mass_scale = base.male.mass_scale + g.symmetric(r.mass_scale_half_width);
  d.female_inertia_scale = base.female.inertia_scale + g.symmetric(r.inertia_scale_half_width);
  d.male_inertia_scale = base.male.inertia_scale + g.symmetric(r.inertia_scale_half_width);
  for (int i = 0; i < 4; ++i) d.female_efficiency[i] = base.female.efficiency[i] + g.symmetric(r.efficiency_half_width);
  for (int i = 0; i < 4; ++i) d.male_efficiency[i] = base.male.efficiency[i] + g.symmetric(r.efficiency_half_width);
  d.interaction_gain_scale = g.uniform(r.interaction_gain_scale.lo, r.interaction_gain_scale.hi);

  c.male.start_position_m += d.male_offset_m;
  c.disturbances.gust.sigma_n *= d.gust_sigma_scale;
  c.disturbances.noise.scale *= d.noise_scale;
  c.female.mass_scale = d.female_mass_scale;
  c.male.mass_scale = d.male_mass_scale;
  c.female.inertia_scale = d.female_inertia_scale;
  c.male.inertia_scale = d.male_inertia_scale;
  c.female.efficiency = d.female_efficiency;
  c.male.efficiency = d.male_efficiency;
  c.disturbances.interaction.gain_n *= d.interaction_gain_scale;
  c.output_period_s = options.output_period_s;
  try {
    c.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("campaign run " + std::to_string(index) +
                                ": the drawn configuration is invalid (narrow the campaign ranges): " + e.what());
  }
  if (drawn != nullptr) *drawn = d;
  return c;
}

CampaignResult run_campaign(const MissionConfig& base, const CampaignOptions& options) {
  return run_campaign_shard(base, options, 0, options.runs);
}

CampaignResult run_campaign_shard(const MissionConfig& base, const CampaignOptions& options, long first, long count) {
  check_options(base, options);
  require(first >= 0, "campaign shard: first must be ≥ 0 (got " + std::to_string(first) + ")");
  require(count >= 1, "campaign shard: count must be ≥ 1 (got " + std::to_string(count) + ")");
  require(first <= options.runs - count, "campaign shard: [first, first + count) = [" + std::to_string(first) + ", " +
                                             std::to_string(first + count) + ") exceeds the campaign's " +
                                             std::to_string(options.runs) + " runs");
  int jobs = options.jobs;
  if (jobs == 0) jobs = static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
  jobs = static_cast<int>(std::min<long>(jobs, count));

  CampaignResult result;
  result.base = base;
  result.seed = options.seed;
  result.runs = options.runs;
  result.first = first;
  result.jobs = jobs;
  result.ranges = options.ranges;
  result.output_period_s = options.output_period_s;
  result.records.resize(static_cast<std::size_t>(count));
  std::vector<char> finished(static_cast<std::size_t>(count), 0);

  std::atomic<long> next{0};
  std::atomic<bool> stop{false};
  std::atomic<bool> interrupted{false};
  std::mutex lock;  // guards `done`, `failure` and the progress callback
  long done = 0;
  WorkerFailure failure;

  auto worker = [&]() {
    for (;;) {
      if (stop.load()) return;
      if (options.stop_requested && options.stop_requested()) {
        interrupted.store(true);
        stop.store(true);
        return;
      }
      const long k = next.fetch_add(1);
      if (k >= count) return;
      const long index = first + k;
      std::uint64_t seed = 0;
      try {
        DrawnParameters drawn;
        const MissionConfig config = campaign_run_config(base, options, index, &drawn);
        seed = config.seed;
        RunRecord record;
        {
          // The run (with its trace) lives only in this scope: a campaign keeps records only.
          const MissionRun run = run_mission(config);
          record = record_of(index, config, drawn, run);
        }
        result.records[static_cast<std::size_t>(k)] = std::move(record);
        finished[static_cast<std::size_t>(k)] = 1;
        const std::lock_guard<std::mutex> guard(lock);
        ++done;
        if (options.progress) options.progress(done, count);
      } catch (const std::exception& e) {
        const std::lock_guard<std::mutex> guard(lock);
        if (index < failure.index) {
          failure = WorkerFailure{index, seed, dynamic_cast<const std::invalid_argument*>(&e) != nullptr, e.what()};
        }
        stop.store(true);
        return;
      }
    }
  };

  const auto start = Clock::now();
  {
    std::vector<std::jthread> threads;
    threads.reserve(static_cast<std::size_t>(jobs));
    for (int j = 0; j < jobs; ++j) threads.emplace_back(worker);
  }  // jthreads join here
  result.wall_time_s = std::chrono::duration<double>(Clock::now() - start).count();

  if (failure.index != std::numeric_limits<long>::max()) {
    const std::string message = "campaign run " + std::to_string(failure.index) + " (mission seed " +
                                std::to_string(failure.seed) + ") failed: " + failure.message;
    if (failure.invalid_argument) throw std::invalid_argument(message);
    throw std::runtime_error(message);
  }
  if (interrupted.load()) {
    result.interrupted = true;
    std::vector<RunRecord> kept;
    for (std::size_t k = 0; k < finished.size(); ++k) {
      if (finished[k]) kept.push_back(std::move(result.records[k]));
    }
    result.records = std::move(kept);
  }
  return result;
}

CampaignResult merge_shards(std::vector<CampaignResult> shards) {
  require(!shards.empty(), "merge_shards: no shards to merge");
  CampaignResult merged = shards.front();
  merged.records.clear();
  merged.jobs = 0;
  merged.wall_time_s = 0.0;
  std::set<long> seen;
  for (CampaignResult& shard : shards) {
    require(shard.seed == merged.seed && shard.runs == merged.runs,
            "merge_shards: the shards come from different campaigns (seed " + std::to_string(shard.seed) + " vs " +
                std::to_string(merged.seed) + ", runs " + std::to_string(shard.runs) + " vs " +
                std::to_string(merged.runs) + ")");
    merged.jobs += shard.jobs;
    merged.wall_time_s = std::max(merged.wall_time_s, shard.wall_time_s);
    for (RunRecord& r : shard.records) {
      require(seen.insert(r.index).second,
              "merge_shards: run " + std::to_string(r.index) + " is in more than one shard");
      merged.records.push_back(std::move(r));
    }
  }
  std::sort(merged.records.begin(), merged.records.end(),
            [](const RunRecord& a, const RunRecord& b) { return a.index < b.index; });
  merged.first = merged.records.front().index;
  return merged;
}

}  // namespace trady
