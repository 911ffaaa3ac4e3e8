#include "trady/verification/campaign_report.hpp"

#include "trady/automata/atomic_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <map>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <utility>

#include <nlohmann/json.hpp>

#include "trady/automata/text_format.hpp"
#include "trady/scenarios/scenario.hpp"

namespace trady {
namespace {

namespace fs = std::filesystem;

std::string fixed(double value, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, value);
  return buffer;
}

std::string percent(double rate) { return fixed(100.0 * rate, 1) + " %"; }

std::string interval_text(const BinomialInterval& i) {
  return "[" + fixed(i.lower, 4) + ", " + fixed(i.upper, 4) + "]";
}

std::string fraction(long k, long n) { return std::to_string(k) + "/" + std::to_string(n); }

std::string range_text(const UniformRange& r) { return "[" + format_number(r.lo) + ", " + format_number(r.hi) + "]"; }

// --- report ------------------------------------------------------------------------------------

DistributionSummary summary_of(const std::vector<RunRecord>& records,
                               const std::function<std::optional<double>(const RunRecord&)>& value) {
  std::vector<double> values;
  for (const RunRecord& r : records) {
    if (const std::optional<double> v = value(r)) values.push_back(*v);
  }
  return summarize_distribution(values);
}

std::vector<FailureGroup> failure_groups(const std::vector<RunRecord>& records) {
  std::map<std::pair<std::string, std::string>, FailureGroup> groups;
  for (const RunRecord& r : records) {
    if (r.outcome == "complete") continue;
    const std::string phase = r.assembled ? "disassembly" : "assembly";
    const std::string cause = r.failure_cause();
    FailureGroup& g = groups[{phase, cause}];
    g.phase = phase;
    g.cause = cause;
    ++g.count;
    g.runs.push_back(r.index);
    if (!r.abort_from.empty() && std::find(g.from.begin(), g.from.end(), r.abort_from) == g.from.end()) {
      g.from.push_back(r.abort_from);
    }
  }
  std::vector<FailureGroup> out;
  for (auto& [key, g] : groups) out.push_back(std::move(g));
  std::stable_sort(out.begin(), out.end(), [](const FailureGroup& a, const FailureGroup& b) {
    return a.count > b.count;  // ties keep the map's (phase, cause) order
  });
  return out;
}

// --- JSON --------------------------------------------------------------------------------------

nlohmann::json json_of(const BinomialInterval& i) {
  return {{"lower", i.lower}, {"upper", i.upper}, {"confidence", i.confidence}};
}

nlohmann::json json_of(const RateEstimate& r) {
  return {{"successes", r.successes},
          {"trials", r.trials},
          {"rate", r.rate()},
          {"wilson", json_of(r.wilson)},
          {"clopper_pearson", json_of(r.clopper_pearson)}};
}

nlohmann::json json_of(const DistributionSummary& s) {
  if (s.count == 0) return {{"count", 0}};
  return {{"count", s.count}, {"min", s.min}, {"median", s.median}, {"p90", s.p90}, {"max", s.max}, {"mean", s.mean}};
}

nlohmann::json json_of(const PaperComparison& p) {
  return {{"quantity", p.quantity},
          {"paper_successes", p.paper_successes},
          {"paper_trials", p.paper_trials},
          {"paper_clopper_pearson", json_of(p.comparison.theirs)},
          {"ours_clopper_pearson", json_of(p.comparison.ours)},
          {"intervals_overlap", p.comparison.intervals_overlap},
          {"fisher_p_value", p.comparison.fisher_p_value},
          {"consistent", p.comparison.consistent}};
}

nlohmann::json json_of(const UniformRange& r) { return nlohmann::json::array({r.lo, r.hi}); }

nlohmann::json json_of(const CampaignRanges& r) {
  return {{"male_offset_half_width_m",
           {r.male_offset_half_width_m.x(), r.male_offset_half_width_m.y(), r.male_offset_half_width_m.z()}},
          {"gust_sigma_scale", json_of(r.gust_sigma_scale)},
          {"noise_scale", json_of(r.noise_scale)},
          {"mass_scale_half_width", r.mass_scale_half_width},
          {"inertia_scale_half_width", r.inertia_scale_half_width},
          {"efficiency_half_width", r.efficiency_half_width},
          {"interaction_gain_scale", json_of(r.interaction_gain_scale)}};
}

std::string optional_cell(const std::optional<double>& v) { return v ? format_number(*v) : std::string(); }

// --- markdown ----------------------------------------------------------------------------------

std::string distribution_cells(const DistributionSummary& s, int digits) {
  if (s.count == 0) return "— | — | — | — | —";
  return fixed(s.min, digits) + " | " + fixed(s.median, digits) + " | " + fixed(s.p90, digits) + " | " +
         fixed(s.max, digits) + " | " + fixed(s.mean, digits);
}

std::string run_list(const std::vector<long>& runs, std::size_t shown) {
  std::string text;
  for (std::size_t i = 0; i < runs.size() && i < shown; ++i) text += (i ? ", " : "") + std::to_string(runs[i]);
  if (runs.size() > shown) text += ", …";
  return text;
}

// Where each binned parameter lives in a run's draw and in the campaign's ranges.
struct ParameterFields {
  const char* name;   // runs.csv's column
  const char* label;  // report.md's
  double DrawnParameters::*value;
  UniformRange CampaignRanges::*range;
};

const ParameterFields& fields_of(CampaignParameter parameter) {
  static const ParameterFields fields[] = {
      {"gust_sigma_scale", "gust σ scale", &DrawnParameters::gust_sigma_scale, &CampaignRanges::gust_sigma_scale},
      {"noise_scale", "sensor-noise scale", &DrawnParameters::noise_scale, &CampaignRanges::noise_scale},
      {"interaction_gain_scale", "downwash gain scale", &DrawnParameters::interaction_gain_scale,
       &CampaignRanges::interaction_gain_scale}};
  return fields[static_cast<int>(parameter)];
}

}  // namespace

std::string to_string(CampaignParameter parameter) { return fields_of(parameter).name; }

RatesByParameter assembly_rate_by_parameter(const CampaignResult& result, CampaignParameter parameter, int bins) {
  if (bins < 1) {
    throw std::invalid_argument("assembly_rate_by_parameter: bins must be ≥ 1 (got " + std::to_string(bins) + ")");
  }
  RatesByParameter out;
  out.parameter = parameter;
  const ParameterFields& fields = fields_of(parameter);
  out.range = result.ranges.*fields.range;
  const double lo = out.range.lo;
  const double span = out.range.hi - out.range.lo;
  if (!(span > 0.0)) bins = 1;
  std::vector<long> runs(static_cast<std::size_t>(bins), 0);
  std::vector<long> captured(static_cast<std::size_t>(bins), 0);
  for (const RunRecord& r : result.records) {
    const double v = r.parameters.*fields.value;
    const long k = span > 0.0 ? static_cast<long>(std::floor((v - lo) / span * bins)) : 0;
    const auto bin = static_cast<std::size_t>(std::clamp<long>(k, 0, bins - 1));
    ++runs[bin];
    captured[bin] += r.assembled ? 1 : 0;
  }
  for (int b = 0; b < bins; ++b) {
    RateBin bin;
    bin.lo = lo + span * b / bins;
    bin.hi = b + 1 == bins ? out.range.hi : lo + span * (b + 1) / bins;
    bin.assembly = estimate_rate(captured[static_cast<std::size_t>(b)], runs[static_cast<std::size_t>(b)]);
    out.bins.push_back(bin);
  }
  return out;
}

int report_bin_count(long runs) { return static_cast<int>(std::min<long>(5, std::max<long>(1, runs / 20))); }

RateEstimate estimate_rate(long successes, long trials, double confidence) {
  RateEstimate r;
  r.successes = successes;
  r.trials = trials;
  r.wilson = wilson_interval(successes, trials, confidence);
  r.clopper_pearson = clopper_pearson_interval(successes, trials, confidence);
  return r;
}

CampaignReport make_report(const CampaignResult& result, double theta) {
  if (result.records.empty()) throw std::invalid_argument("make_report: the campaign result holds no runs");
  const std::vector<RunRecord>& records = result.records;
  CampaignReport r;
  r.scenario = result.base.name;
  r.scenario_yaml = to_yaml(result.base);
  r.seed = result.seed;
  r.runs = static_cast<long>(records.size());
  r.first = records.front().index;
  r.campaign_runs = result.runs;
  r.ranges = result.ranges;
  r.output_period_s = result.output_period_s;

  long assembled = 0;
  long disassembled = 0;
  long complete = 0;
  std::vector<bool> captures;
  captures.reserve(records.size());
  for (const RunRecord& run : records) {
    assembled += run.assembled ? 1 : 0;
    disassembled += run.disassembled ? 1 : 0;
    complete += run.outcome == "complete" ? 1 : 0;
    captures.push_back(run.assembled);
  }
  r.assembly = estimate_rate(assembled, r.runs);
  r.disassembly = estimate_rate(disassembled, assembled);
  r.mission = estimate_rate(complete, r.runs);

  r.paper_assembly = {"assembly", kPaperAssemblySuccesses, kPaperTrials,
                      compare_rates(kPaperAssemblySuccesses, kPaperTrials, assembled, r.runs, kReportConfidence)};
  r.paper_disassembly = {
      "disassembly", kPaperDisassemblySuccesses, kPaperTrials,
      compare_rates(kPaperDisassemblySuccesses, kPaperTrials, disassembled, assembled, kReportConfidence)};

  r.theta = theta;
  r.sprt_delta = kReportSprtDelta;
  r.sprt = sprt_at_least(captures, theta, kReportSprtDelta, kReportSprtAlpha, kReportSprtBeta);

  for (const RunRecord& run : records) {
    if (!run.docking_duration_s) continue;
    r.docking_times_s.push_back(*run.docking_duration_s);
    if (*run.docking_duration_s >= kPaperDockingMin_s && *run.docking_duration_s <= kPaperDockingMax_s) {
      ++r.docking_within_paper_range;
    }
  }
  r.docking_time_s = summarize_distribution(r.docking_times_s);
  r.docking_switch_excursion_m = summary_of(records, [](const RunRecord& x) { return x.docking_switch_excursion_m; });
  r.undocking_switch_excursion_m =
      summary_of(records, [](const RunRecord& x) { return x.undocking_switch_excursion_m; });
  r.alignment_retries = summary_of(
      records, [](const RunRecord& x) { return std::optional<double>(static_cast<double>(x.alignment_retries)); });
  r.docking_retries = summary_of(
      records, [](const RunRecord& x) { return std::optional<double>(static_cast<double>(x.docking_retries)); });
  r.failures = failure_groups(records);
  for (CampaignParameter p :
       {CampaignParameter::kGustSigmaScale, CampaignParameter::kNoiseScale, CampaignParameter::kInteractionGainScale}) {
    r.assembly_by_parameter.push_back(assembly_rate_by_parameter(result, p, report_bin_count(r.runs)));
  }

  r.jobs = result.jobs;
  r.wall_time_s = result.wall_time_s;
  r.runs_per_second = result.runs_per_second();
  double run_wall = 0.0;
  for (const RunRecord& run : records) run_wall += run.wall_time_s;
  r.mean_run_wall_s = run_wall / static_cast<double>(records.size());
  return r;
}

std::string sprt_conclusion(const CampaignReport& report) {
  const SprtResult& s = report.sprt;
  const std::string errors =
      "(α = " + fixed(s.alpha, 2) + ", β = " + fixed(s.beta, 2) + ", δ = " + fixed(report.sprt_delta, 2) + ")";
  switch (s.decision) {
    case SprtDecision::kAcceptH1:
      return "yes — H1: P ≥ " + fixed(s.p1, 2) + " accepted after " + std::to_string(s.runs_used) + " runs " + errors;
    case SprtDecision::kAcceptH0:
      return "no — H0: P ≤ " + fixed(s.p0, 2) + " accepted after " + std::to_string(s.runs_used) + " runs " + errors;
    case SprtDecision::kUndecided:
      break;
  }
  return "undecided after all " + std::to_string(s.runs_used) + " runs " + errors +
         ": the rate is near θ or the campaign is too short; run more";
}

std::string report_markdown(const CampaignReport& r, const std::string& command_line,
                            const std::vector<ReportFigure>& figures) {
  std::ostringstream o;
  o << "# Monte Carlo campaign: " << r.scenario << "\n\n";
  if (!command_line.empty()) o << "```\n" << command_line << "\n```\n\n";
  o << r.runs << " runs";
  if (r.runs != r.campaign_runs) {
    o << " (indices " << r.first << "–" << r.first + r.runs - 1 << " of a campaign of " << r.campaign_runs << ")";
  }
  o << ", campaign seed " << r.seed
    << ". Each run flies the base scenario with its own draw (uniform, independent) of the parameters below "
       "and its own mission seed, both derived from (campaign seed, run index) alone: a run's result does not "
       "depend on the number of threads.\n\n";

  o << "| drawn parameter | range |\n|---|---|\n";
  const Eigen::Vector3d& w = r.ranges.male_offset_half_width_m;
  o << "| male start offset [m] | ±(" << format_number(w.x()) << ", " << format_number(w.y()) << ", "
    << format_number(w.z()) << ") around the scenario's |\n";
  o << "| gust σ scale | " << range_text(r.ranges.gust_sigma_scale) << " × the scenario's σ |\n";
  o << "| sensor-noise scale | " << range_text(r.ranges.noise_scale) << " × the scenario's |\n";
  o << "| mass_scale (each unit) | scenario's ± " << format_number(r.ranges.mass_scale_half_width) << " |\n";
  o << "| inertia_scale (each unit) | scenario's ± " << format_number(r.ranges.inertia_scale_half_width) << " |\n";
  o << "| rotor efficiency (each rotor) | scenario's ± " << format_number(r.ranges.efficiency_half_width) << " |\n";
  o << "| downwash gain scale | " << range_text(r.ranges.interaction_gain_scale) << " × the scenario's |\n\n";

  o << "## Success rates\n\n";
  o << "| quantity | successes / trials | rate | Wilson 95 % | Clopper–Pearson 95 % | paper |\n"
       "|---|---|---|---|---|---|\n";
  auto rate_row = [&](const char* name, const RateEstimate& e, const std::string& paper) {
    o << "| " << name << " | " << fraction(e.successes, e.trials) << " | " << (e.trials > 0 ? percent(e.rate()) : "—")
      << " | " << interval_text(e.wilson) << " | " << interval_text(e.clopper_pearson) << " | " << paper << " |\n";
  };
  rate_row("assembly (probe captured)", r.assembly,
           fraction(kPaperAssemblySuccesses, kPaperTrials) + " (" +
               percent(static_cast<double>(kPaperAssemblySuccesses) / kPaperTrials) + ")");
  rate_row("disassembly (complete, of the captured runs)", r.disassembly,
           fraction(kPaperDisassemblySuccesses, kPaperTrials));
  rate_row("whole mission (complete)", r.mission, "");
  o << "\n";

  o << "## Consistency with the paper\n\n"
       "Consistent = the two 95 % Clopper–Pearson intervals overlap; Fisher's exact two-sided p-value of the "
       "2×2 table (paper vs campaign, success vs failure) is given beside it.\n\n";
  o << "| quantity | paper | paper CP 95 % | campaign | campaign CP 95 % | overlap | Fisher p | consistent |\n"
       "|---|---|---|---|---|---|---|---|\n";
  for (const PaperComparison* p : {&r.paper_assembly, &r.paper_disassembly}) {
    const RateEstimate& ours = p == &r.paper_assembly ? r.assembly : r.disassembly;
    o << "| " << p->quantity << " | " << fraction(p->paper_successes, p->paper_trials) << " | "
      << interval_text(p->comparison.theirs) << " | " << fraction(ours.successes, ours.trials) << " | "
      << interval_text(p->comparison.ours) << " | " << (p->comparison.intervals_overlap ? "yes" : "no") << " | "
      << fixed(p->comparison.fisher_p_value, 3) << " | "
      << (ours.trials == 0           ? "— (no data)"
          : p->comparison.consistent ? "yes"
                                     : "no")
      << " |\n";
  }
  o << "\n";

  o << "## Is P(assembly) ≥ " << fixed(r.theta, 2) << "?\n\n";
  o << "Wald's sequential probability ratio test on the runs' capture outcomes in index order: H0: P ≤ "
    << fixed(r.sprt.p0, 2) << " against H1: P ≥ " << fixed(r.sprt.p1, 2) << " (θ = " << fixed(r.theta, 2)
    << " ± δ = " << fixed(r.sprt_delta, 2) << "), error probabilities α = " << fixed(r.sprt.alpha, 2)
    << " and β = " << fixed(r.sprt.beta, 2) << ".\n\n";
  o << "**" << sprt_conclusion(r) << "** — log-likelihood ratio " << fixed(r.sprt.log_likelihood_ratio, 3) << " after "
    << r.sprt.runs_used << " runs (" << r.sprt.successes_used << " captured), thresholds "
    << fixed(r.sprt.lower_threshold, 3) << " (accept H0) and " << fixed(r.sprt.upper_threshold, 3)
    << " (accept H1).\n\n";

  o << "## Docking time\n\n"
       "From the assemble command to capture, over the captured runs. Quantiles interpolate linearly between "
       "order statistics (Hyndman & Fan type 7, as R and NumPy).\n\n";
  o << "| runs | min [s] | median [s] | p90 [s] | max [s] | mean [s] | within the paper's 3–15 s |\n"
       "|---|---|---|---|---|---|---|\n";
  o << "| " << r.docking_time_s.count << " | " << distribution_cells(r.docking_time_s, 2) << " | "
    << fraction(r.docking_within_paper_range, r.docking_time_s.count) << " |\n\n";

  o << "## Altitude excursion after the switches\n\n"
       "Largest |z − z_target| of the mean altitude within 5 s after each controller switch (trace sampled every "
    << format_number(r.output_period_s) << " s).\n\n";
  o << "| switch | runs | min [m] | median [m] | p90 [m] | max [m] | mean [m] | paper |\n"
       "|---|---|---|---|---|---|---|---|\n";
  o << "| unit → assembled | " << r.docking_switch_excursion_m.count << " | "
    << distribution_cells(r.docking_switch_excursion_m, 3) << " | rise ≈ " << fixed(kPaperDockingRise_m, 3) << " |\n";
  o << "| assembled → unit | " << r.undocking_switch_excursion_m.count << " | "
    << distribution_cells(r.undocking_switch_excursion_m, 3) << " | safe |\n\n";

  o << "## Retries\n\n| retry | min | median | p90 | max | mean |\n|---|---|---|---|---|---|\n";
  o << "| alignment (approach → standby, ¬#1) | " << distribution_cells(r.alignment_retries, 1) << " |\n";
  o << "| docking (docking → approach, ¬#2) | " << distribution_cells(r.docking_retries, 1) << " |\n\n";

  o << "## Assembly success by disturbance level\n\n"
       "The runs binned by a drawn parameter (equal widths over its range; a bin holds [lo, hi), the last "
       "[lo, hi]); 95 % Wilson intervals.\n\n";
  for (const RatesByParameter& p : r.assembly_by_parameter) {
    o << "| " << fields_of(p.parameter).label << " | captured / runs | rate | Wilson 95 % |\n|---|---|---|---|\n";
    for (const RateBin& b : p.bins) {
      o << "| [" << fixed(b.lo, 2) << ", " << fixed(b.hi, 2) << (&b == &p.bins.back() ? "]" : ")") << " | "
        << fraction(b.assembly.successes, b.assembly.trials) << " | "
        << (b.assembly.trials > 0 ? percent(b.assembly.rate()) : "—") << " | "
        << (b.assembly.trials > 0 ? interval_text(b.assembly.wilson) : "—") << " |\n";
    }
    o << "\n";
  }

  o << "## Failures by cause\n\n";
  if (r.failures.empty()) {
    o << "None: every run completed.\n";
  } else {
    o << "| phase | cause | runs | share | aborted from | run indices |\n|---|---|---|---|---|---|\n";
    for (const FailureGroup& g : r.failures) {
      std::string from;
      for (std::size_t i = 0; i < g.from.size(); ++i) from += (i ? ", " : "") + g.from[i];
      o << "| " << g.phase << " | " << g.cause << " | " << g.count << " | "
        << percent(static_cast<double>(g.count) / static_cast<double>(r.runs)) << " | " << (from.empty() ? "—" : from)
        << " | " << run_list(g.runs, 10) << " |\n";
    }
  }
  if (!figures.empty()) {
    o << "\n## Figures\n\n";
    for (const ReportFigure& f : figures) o << "![" << f.caption << "](" << f.file << ")\n\n";
  }
  return o.str();
}

std::string report_json(const CampaignReport& r) {
  nlohmann::json j;
  j["scenario"] = r.scenario;
  j["seed"] = r.seed;
  j["runs"] = r.runs;
  j["first"] = r.first;
  j["campaign_runs"] = r.campaign_runs;
  j["ranges"] = json_of(r.ranges);
  j["output_period_s"] = r.output_period_s;
  j["assembly"] = json_of(r.assembly);
  j["disassembly"] = json_of(r.disassembly);
  j["mission"] = json_of(r.mission);
  j["paper"] = {{"assembly", json_of(r.paper_assembly)},
                {"disassembly", json_of(r.paper_disassembly)},
                {"docking_time_s", {kPaperDockingMin_s, kPaperDockingMax_s}}};
  j["sprt"] = {{"question", "P(assembly) >= theta"},
               {"theta", r.theta},
               {"delta", r.sprt_delta},
               {"p0", r.sprt.p0},
               {"p1", r.sprt.p1},
               {"alpha", r.sprt.alpha},
               {"beta", r.sprt.beta},
               {"decision", std::string(to_string(r.sprt.decision))},
               {"conclusion", sprt_conclusion(r)},
               {"log_likelihood_ratio", r.sprt.log_likelihood_ratio},
               {"lower_threshold", r.sprt.lower_threshold},
               {"upper_threshold", r.sprt.upper_threshold},
               {"runs_used", r.sprt.runs_used},
               {"successes_used", r.sprt.successes_used}};
  j["docking_time_s"] = json_of(r.docking_time_s);
  j["docking_time_s"]["within_paper_range"] = r.docking_within_paper_range;
  j["docking_switch_excursion_m"] = json_of(r.docking_switch_excursion_m);
  j["undocking_switch_excursion_m"] = json_of(r.undocking_switch_excursion_m);
  j["alignment_retries"] = json_of(r.alignment_retries);
  j["docking_retries"] = json_of(r.docking_retries);
  j["quantile_definition"] = "linear interpolation between order statistics (Hyndman & Fan type 7)";
  j["failures"] = nlohmann::json::array();
  for (const FailureGroup& g : r.failures) {
    j["failures"].push_back(
        {{"phase", g.phase}, {"cause", g.cause}, {"count", g.count}, {"runs", g.runs}, {"from", g.from}});
  }
  j["assembly_by_parameter"] = nlohmann::json::array();
  for (const RatesByParameter& p : r.assembly_by_parameter) {
    nlohmann::json bins = nlohmann::json::array();
    for (const RateBin& b : p.bins) bins.push_back({{"lo", b.lo}, {"hi", b.hi}, {"assembly", json_of(b.assembly)}});
    j["assembly_by_parameter"].push_back(
        {{"parameter", to_string(p.parameter)}, {"range", json_of(p.range)}, {"bins", bins}});
  }
  j["timing"] = {{"jobs", r.jobs},
                 {"wall_time_s", r.wall_time_s},
                 {"runs_per_second", r.runs_per_second},
                 {"mean_run_wall_s", r.mean_run_wall_s}};
  j["scenario_yaml"] = r.scenario_yaml;
  return j.dump(2) + '\n';
}

std::string runs_csv(const CampaignResult& result) {
  std::ostringstream o;
  o << "index,seed,outcome,abort_cause,abort_from,last_location,status,assembled,disassembled,"
       "docking_duration_s,alignment_retries,docking_retries,docking_switch_excursion_m,"
       "undocking_switch_excursion_m,simulated_s,wall_time_s,male_offset_x_m,male_offset_y_m,male_offset_z_m,"
       "gust_sigma_scale,noise_scale,female_mass_scale,male_mass_scale,female_inertia_scale,male_inertia_scale";
  for (const char* unit : {"female", "male"}) {
    for (int i = 1; i <= 4; ++i) o << ',' << unit << "_efficiency" << i;
  }
  o << ",interaction_gain_scale\n";
  for (const RunRecord& r : result.records) {
    const DrawnParameters& p = r.parameters;
    o << r.index << ',' << r.seed << ',' << csv_cell(r.outcome) << ',' << csv_cell(r.abort_cause) << ','
      << csv_cell(r.abort_from) << ',' << csv_cell(r.last_location) << ',' << csv_cell(r.status) << ','
      << (r.assembled ? 1 : 0) << ',' << (r.disassembled ? 1 : 0) << ',' << optional_cell(r.docking_duration_s) << ','
      << r.alignment_retries << ',' << r.docking_retries << ',' << optional_cell(r.docking_switch_excursion_m) << ','
      << optional_cell(r.undocking_switch_excursion_m) << ',' << format_number(r.simulated_s) << ','
      << format_number(r.wall_time_s);
    for (int k = 0; k < 3; ++k) o << ',' << format_number(p.male_offset_m[k]);
    for (double v : {p.gust_sigma_scale, p.noise_scale, p.female_mass_scale, p.male_mass_scale, p.female_inertia_scale,
                     p.male_inertia_scale}) {
      o << ',' << format_number(v);
    }
    for (int i = 0; i < 4; ++i) o << ',' << format_number(p.female_efficiency[i]);
    for (int i = 0; i < 4; ++i) o << ',' << format_number(p.male_efficiency[i]);
    o << ',' << format_number(p.interaction_gain_scale) << '\n';
  }
  return o.str();
}

std::string rates_by_parameter_csv(const RatesByParameter& rates) {
  std::ostringstream o;
  o << "bin_lo,bin_hi,bin_centre,runs,captured,rate,wilson_lower,wilson_upper,clopper_pearson_lower,"
       "clopper_pearson_upper\n";
  for (const RateBin& b : rates.bins) {
    const RateEstimate& e = b.assembly;
    o << format_number(b.lo) << ',' << format_number(b.hi) << ',' << format_number(0.5 * (b.lo + b.hi)) << ','
      << e.trials << ',' << e.successes;
    if (e.trials == 0) {
      o << ",nan,nan,nan,nan,nan\n";
      continue;
    }
    for (double v : {e.rate(), e.wilson.lower, e.wilson.upper, e.clopper_pearson.lower, e.clopper_pearson.upper}) {
      o << ',' << format_number(v);
    }
    o << '\n';
  }
  return o.str();
}

void write_report_markdown(const CampaignReport& report, const std::filesystem::path& path,
                           const std::string& command_line, const std::vector<ReportFigure>& figures) {
  write_file_atomically(path, report_markdown(report, command_line, figures));
}

void write_rates_by_parameter_csv(const RatesByParameter& rates, const std::filesystem::path& path) {
  write_file_atomically(path, rates_by_parameter_csv(rates));
}

void write_report_json(const CampaignReport& report, const std::filesystem::path& path) {
  write_file_atomically(path, report_json(report));
}

void write_runs_csv(const CampaignResult& result, const std::filesystem::path& path) {
  write_file_atomically(path, runs_csv(result));
}

}  // namespace trady
