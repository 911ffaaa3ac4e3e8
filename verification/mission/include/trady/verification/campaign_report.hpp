#pragma once
// What a Monte Carlo campaign amounts to: assembly and disassembly success rates with confidence
// intervals, their consistency with the paper's 13/15 and 15/15, a sequential test of
// "P(assembly) ≥ θ", the docking-time distribution, the altitude excursions after the switches,
// assembly success by drawn disturbance level, failures by cause and throughput; and its files:
// report.md, report.json, runs.csv and the tables of success by level (rates_by_parameter_csv).

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "trady/verification/campaign.hpp"
#include "trady/verification/statistics.hpp"

namespace trady {

/// The paper's trials (sec. Experiment): 13 of 15 assemblies, 15 of 15 disassemblies, docking in 3–15 s.
/// The files of a campaign's result directory.
inline constexpr const char* kReportMarkdownFile = "report.md";
inline constexpr const char* kReportJsonFile = "report.json";
inline constexpr const char* kRunsCsvFile = "runs.csv";

inline constexpr long kPaperTrials = 15;
inline constexpr long kPaperAssemblySuccesses = 13;
inline constexpr long kPaperDisassemblySuccesses = 15;
inline constexpr double kPaperDockingMin_s = 3.0;
inline constexpr double kPaperDockingMax_s = 15.0;
/// The paper's rise after the docking switch with the thrust transition [m].
inline constexpr double kPaperDockingRise_m = 0.065;

/// Level of every interval in the report, the SPRT's error probabilities and indifference half-width.
inline constexpr double kReportConfidence = 0.95;
inline constexpr double kReportSprtAlpha = 0.05;
inline constexpr double kReportSprtBeta = 0.05;
inline constexpr double kReportSprtDelta = 0.05;

/// k successes in n trials with both 95 % intervals.
struct RateEstimate {
  long successes = 0;
  long trials = 0;
  BinomialInterval wilson;
  BinomialInterval clopper_pearson;
  /// k / n (0 for n = 0).
  [[nodiscard]] double rate() const {
    return trials > 0 ? static_cast<double>(successes) / static_cast<double>(trials) : 0.0;
  }
};

/// RateEstimate with Wilson and Clopper–Pearson intervals at `confidence`.
/// @throws std::invalid_argument as wilson_interval().
RateEstimate estimate_rate(long successes, long trials, double confidence = kReportConfidence);

/// A published k/n against ours.
struct PaperComparison {
  std::string quantity;  ///< "assembly" or "disassembly"
  long paper_successes = 0;
  long paper_trials = 0;
  RateComparison comparison;  ///< Clopper–Pearson intervals, overlap (= consistent) and Fisher's p
};

/// Failed runs that share a phase and a cause.
struct FailureGroup {
  /// "assembly" (never captured) or "disassembly" (captured, then did not complete).
  std::string phase;
  std::string cause;  ///< RunRecord::failure_cause()
  long count = 0;
  std::vector<long> runs;         ///< their indices, ascending
  std::vector<std::string> from;  ///< the locations aborts left, each once, in order of appearance
};

/// A drawn parameter that assembly success is binned by (the names are runs.csv's columns).
enum class CampaignParameter {
  kGustSigmaScale,        ///< "gust_sigma_scale"
  kNoiseScale,            ///< "noise_scale" (sensor noise)
  kInteractionGainScale,  ///< "interaction_gain_scale" (downwash)
};

/// The runs.csv column name above.
[[nodiscard]] std::string to_string(CampaignParameter parameter);

/// Assembly success of the runs whose drawn value lies in [lo, hi) ([lo, hi] for the last bin).
struct RateBin {
  double lo = 0.0;
  double hi = 0.0;
  RateEstimate assembly;  ///< captured / runs in the bin, with both 95 % intervals
};

struct RatesByParameter {
  CampaignParameter parameter = CampaignParameter::kGustSigmaScale;
  UniformRange range;         ///< the campaign's range of the parameter
  std::vector<RateBin> bins;  ///< equal widths over `range`, in order
};

/// Bins the records over the parameter's campaign range in `bins` equal widths (one bin when the
/// range has zero width); a value on an inner edge goes to the upper bin, the range's top to the last.
/// @throws std::invalid_argument for bins < 1.
[[nodiscard]] RatesByParameter assembly_rate_by_parameter(const CampaignResult& result, CampaignParameter parameter,
                                                          int bins);

/// The report's bin count for `runs` runs: min(5, max(1, runs / 20)), i.e. 20 runs or more per bin on
/// average, at most 5 bins.
[[nodiscard]] int report_bin_count(long runs);

struct CampaignReport {
  std::string scenario;       ///< the base scenario's name
  std::string scenario_yaml;  ///< the base scenario, as a scenario file
  std::uint64_t seed = 1;
  long runs = 0;           ///< runs in this report
  long first = 0;          ///< lowest run index
  long campaign_runs = 0;  ///< size of the whole campaign (> runs for a shard)
  CampaignRanges ranges;
  double output_period_s = 0.05;

  RateEstimate assembly;     ///< captured, over all runs
  RateEstimate disassembly;  ///< complete, over the runs that were captured
  RateEstimate mission;      ///< complete, over all runs

  PaperComparison paper_assembly;     ///< 13/15 against ours
  PaperComparison paper_disassembly;  ///< 15/15 against ours

  /// "Is P(assembly) ≥ θ?": sprt_at_least() on the runs' capture outcomes in index order with
  /// δ = kReportSprtDelta, α = kReportSprtAlpha, β = kReportSprtBeta.
  double theta = 0.85;
  double sprt_delta = kReportSprtDelta;
  SprtResult sprt;

  std::vector<double> docking_times_s;  ///< of the captured runs, by index [s]
  DistributionSummary docking_time_s;
  long docking_within_paper_range = 0;               ///< captured runs with a docking time in [3, 15] s
  DistributionSummary docking_switch_excursion_m;    ///< unit → assembled switch [m]
  DistributionSummary undocking_switch_excursion_m;  ///< assembled → unit switch [m]
  DistributionSummary alignment_retries;
  DistributionSummary docking_retries;

  std::vector<FailureGroup> failures;  ///< most frequent first, then by phase and cause

  /// Assembly success by gust σ scale, sensor-noise scale and downwash gain scale, in that order,
  /// with report_bin_count(runs) bins each.
  std::vector<RatesByParameter> assembly_by_parameter;

  // Machine-dependent figures (report.json and the terminal only, never report.md).
  int jobs = 1;
  double wall_time_s = 0.0;
  double runs_per_second = 0.0;
  double mean_run_wall_s = 0.0;  ///< mean of the runs' own wall times [s]
};

/// The report of a campaign (or a shard, or merged shards).
/// @throws std::invalid_argument for a result without records, or θ ± kReportSprtDelta outside (0, 1).
CampaignReport make_report(const CampaignResult& result, double theta = 0.85);

/// "yes", "no" or "undecided", with the hypothesis accepted and the runs it took, e.g.
/// "yes — H1: P ≥ 0.90 accepted after 26 runs (α = β = 0.05, δ = 0.05)".
std::string sprt_conclusion(const CampaignReport& report);

/// An image report.md links (relative to report.md's directory).
struct ReportFigure {
  std::string file;     ///< e.g. "success_by_downwash.png"
  std::string caption;  ///< alt text and caption
};

/// report.md: the tables of the report and `command_line` (as given by the caller), with figures
/// that depend only on the campaign (no timing), so the file is the same on every machine and for
/// every number of threads; `figures` (if any) are linked in a last section.
std::string report_markdown(const CampaignReport& report, const std::string& command_line = "",
                            const std::vector<ReportFigure>& figures = {});
/// report.json: everything in the report, the timing and the base scenario as YAML.
std::string report_json(const CampaignReport& report);
/// runs.csv: one row per run with its drawn parameters and its outcome (empty cells for missing values).
std::string runs_csv(const CampaignResult& result);
/// One row per bin: bin_lo,bin_hi,bin_centre,runs,captured,rate,wilson_lower,wilson_upper,
/// clopper_pearson_lower,clopper_pearson_upper (rate and intervals "nan" for an empty bin).
std::string rates_by_parameter_csv(const RatesByParameter& rates);

/// Each writer creates the parent directory if missing, writes `.name.tmp` beside `path` and
/// renames it into place (never a half-written file).
/// @throws std::runtime_error naming the path and the reason when it cannot be written.
void write_report_markdown(const CampaignReport& report, const std::filesystem::path& path,
                           const std::string& command_line = "", const std::vector<ReportFigure>& figures = {});
void write_report_json(const CampaignReport& report, const std::filesystem::path& path);
void write_runs_csv(const CampaignResult& result, const std::filesystem::path& path);
void write_rates_by_parameter_csv(const RatesByParameter& rates, const std::filesystem::path& path);

}  // namespace trady
