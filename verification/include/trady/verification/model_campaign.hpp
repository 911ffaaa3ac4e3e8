#pragma once
// Verification of any model against STL specs: Monte Carlo campaigns (each spec's success rate with
// Wilson and Clopper–Pearson intervals, and an optional SPRT) and falsification (minimising a
// spec's robustness over the parameters and input draws with NLopt).
//
// What varies between runs is a CampaignPlan: per declared parameter a distribution (by default
// uniform over its declared range), and inputs added to every run's timeline at drawn times with
// drawn arguments. Run i draws from a generator keyed by (seed, i) alone, so its record does not
// depend on the number of threads, the order runs finish in, or the other runs of the campaign.

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "trady/automata/model.hpp"
#include "trady/automata/trace.hpp"
#include "trady/verification/random_keys.hpp"
#include "trady/verification/statistics.hpp"

namespace trady {

/// How one value is drawn. Every draw is also kept within the declared range of what it draws.
struct Distribution {
  enum class Kind {
    kFixed,    ///< always a
    kUniform,  ///< uniform on [a, b]
    kNormal,   ///< mean a, standard deviation b, truncated to the declared range (redrawn outside it)
  };
  Kind kind = Kind::kUniform;
  double a = 0.0;
  double b = 0.0;

  static Distribution fixed(double value) { return {Kind::kFixed, value, value}; }
  static Distribution uniform(double lo, double hi) { return {Kind::kUniform, lo, hi}; }
  static Distribution normal(double mean, double sd) { return {Kind::kNormal, mean, sd}; }

  /// A value within [lo, hi].
  [[nodiscard]] double draw(SplitMix64& g, double lo, double hi) const;
  /// The interval a falsifier searches: [a, b] for uniform, [a, a] for fixed, the declared range
  /// for normal (all clipped to [lo, hi]).
  [[nodiscard]] std::pair<double, double> search_range(double lo, double hi) const;
  /// "fixed(1)", "uniform(0, 2)", "normal(9.81, 0.1)" (what a plan file writes).
  [[nodiscard]] std::string to_string() const;
  /// @throws std::invalid_argument naming `what` when the distribution cannot draw within [lo, hi].
  void check(const std::string& what, double lo, double hi) const;
};

/// An input added to every run at a drawn time with drawn arguments.
struct InputDraw {
  std::string input;
  Distribution time_s = Distribution::fixed(0.0);
  /// By argument name; an argument not named is drawn uniformly over its declared range.
  std::map<std::string, Distribution> arguments;
};

struct CampaignPlan {
  /// By parameter name; a parameter not named is drawn uniformly over its declared range (a
  /// parameter with min = max is its default).
  std::map<std::string, Distribution> parameters;
  std::vector<InputDraw> inputs;
  /// @throws std::invalid_argument for a parameter, input or argument the model does not declare
  /// (the nearest and the known names listed) or a distribution outside its range.
  void check(const Model& model) const;
};

/// One run's draws: what `trady simulate` needs to replay it.
struct RunDraw {
  ParameterValues parameters;
  InputTimeline inputs;    ///< added to the model's base inputs
  std::uint64_t seed = 0;  ///< the run's random streams (ExecutionContext::initial)
};

/// The draws of run `index` of a campaign with `seed`.
[[nodiscard]] RunDraw draw_run(const Model& model, const CampaignPlan& plan, std::uint64_t seed, long index);

/// A spec on one run.
struct SpecOutcome {
  double robustness = 0.0;
  bool satisfied = false;
  double witness_time_s = 0.0;
};

/// One run of a model: its draws, how it ended, and each spec on it.
struct ModelRun {
  RunDraw draw;
  SimulationResult result;            ///< the trace is kept only where the caller asked for it
  std::vector<SpecOutcome> outcomes;  ///< one per spec, in order
};

/// Simulates the model at the draw and evaluates the specs (texts, bound to this run's automaton).
/// @throws SpecError for a spec that does not bind; std::invalid_argument for bad draws.
[[nodiscard]] ModelRun run_model(const Model& model, const RunDraw& draw, const std::vector<std::string>& specs,
                                 std::optional<double> end_time_s = std::nullopt, bool keep_trace = false);

struct ModelRunRecord {
  long index = 0;
  RunDraw draw;
  RunStatus status = RunStatus::kCompleted;
  std::string message;
  double final_time_s = 0.0;
  std::size_t jumps = 0;
  std::vector<SpecOutcome> outcomes;
  double wall_time_s = 0.0;  ///< machine-dependent
};

struct SpecSummary {
  std::string spec;
  long satisfied = 0;
  long runs = 0;
  BinomialInterval wilson;
  BinomialInterval clopper_pearson;
  double worst_robustness = 0.0;
  long worst_run = -1;
  std::optional<SprtResult> sprt;  ///< when the options ask for one
};

struct SprtOptions {
  double theta = 0.9;  ///< "is P(spec holds) ≥ θ?"
  double delta = 0.05;
  double alpha = 0.05;
  double beta = 0.05;
};

struct ModelCampaignOptions {
  long runs = 100;
  std::uint64_t seed = 1;
  int jobs = 1;  ///< worker threads (0 = one per hardware thread)
  double confidence = 0.95;
  std::optional<double> end_time_s;  ///< otherwise the model's options at each draw
  std::optional<SprtOptions> sprt;
  /// After each finished run (under a lock, `done` increasing by one per call).
  std::function<void(long done, long total)> progress;
  /// Checked before each run starts: when it returns true no further run starts (an interrupt);
  /// the result then holds the runs that finished, in index order, and `interrupted` is set.
  std::function<bool()> stop_requested;
};

struct ModelCampaignResult {
  std::string model;
  std::vector<std::string> specs;
  std::uint64_t seed = 1;
  long runs = 0;                        ///< asked for
  std::vector<ModelRunRecord> records;  ///< by index (only finished runs when interrupted)
  std::vector<SpecSummary> summaries;   ///< one per spec
  bool interrupted = false;
  double wall_time_s = 0.0;
};

/// Runs indices [0, options.runs) on options.jobs threads.
/// @throws SpecError for a spec that does not bind to the model; std::invalid_argument for bad
/// options or a bad plan.
[[nodiscard]] ModelCampaignResult run_model_campaign(const Model& model, const std::vector<std::string>& specs,
                                                     const CampaignPlan& plan, const ModelCampaignOptions& options);

struct ModelFalsificationOptions {
  int evaluations = 100;       ///< model runs in all (≥ 2)
  double global_share = 0.75;  ///< of them for GN_CRS2_LM; the rest polish the best with LN_COBYLA
  std::uint64_t seed = 1;
  std::optional<double> end_time_s;
  /// After a counterexample is found: the smallest value of this dimension (one of
  /// ModelFalsificationResult::dimensions) that still violates the spec, the others held at the
  /// counterexample's values, by bisection between the dimension's lower end and the
  /// counterexample (it assumes one crossing on that segment; `boundary_evaluations` runs).
  std::optional<std::string> minimise_dimension;
  int boundary_evaluations = 40;
};

/// The boundary of the violation along one dimension (ModelFalsificationOptions::minimise_dimension).
struct ViolationBoundary {
  std::string dimension;
  double violating = 0.0;  ///< the smallest value found that violates
  double holding = 0.0;  ///< the largest value found below it that satisfies (= violating when the lower end violates)
  RunDraw draw;          ///< the run at `violating`
  double robustness = 0.0;  ///< there
  int evaluations = 0;
};

struct ModelFalsificationResult {
  std::string spec;
  double nominal_robustness = 0.0;  ///< at the plan's centre (defaults, fixed values, mid-ranges)
  double best_robustness = 0.0;     ///< the lowest found (< 0: a counterexample)
  RunDraw best;                     ///< where
  int evaluations = 0;
  int global_evaluations = 0;
  std::vector<std::string> dimensions;        ///< what was searched: parameter names, "input[k].time_s", arguments
  std::vector<double> history;                ///< robustness per evaluation
  std::optional<ViolationBoundary> boundary;  ///< when asked for and a counterexample was found
};

/// Minimises the spec's robustness over every searchable value of the plan (parameters with a
/// range, input times and arguments with a range): CRS2-LM (seeded), then COBYLA from the best.
/// @throws as run_model_campaign(); std::invalid_argument if nothing can be searched.
[[nodiscard]] ModelFalsificationResult falsify_model(const Model& model, const std::string& spec,
                                                     const CampaignPlan& plan,
                                                     const ModelFalsificationOptions& options);

}  // namespace trady
