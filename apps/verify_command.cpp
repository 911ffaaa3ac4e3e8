#include "verify_command.hpp"

#include <optional>

#include "model_commands.hpp"
#include "trady/automata/atomic_file.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <climits>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "campaign_mpi.hpp"
#include "campaign_plots.hpp"
#include "interrupts.hpp"
#include "mission_outputs.hpp"
#include "simulate_command.hpp"
#include "text_table.hpp"
#include "trady/automata/text_format.hpp"
#include "trady/verification/campaign.hpp"
#include "trady/verification/campaign_report.hpp"
#include "trady/verification/graph_checks.hpp"
#include "trady/verification/property_check.hpp"
#include "trady/verification/property_suite.hpp"

namespace trady::cli {
namespace {

namespace fs = std::filesystem;
using Align = TextTable::Align;
using Clock = std::chrono::steady_clock;

constexpr double kBarPeriod_s = 0.25;     // the progress bar is redrawn at most this often
constexpr long kLogProgressPercent = 10;  // progress lines: one every 10 % of the runs
constexpr int kBarWidth = 20;             // characters between the brackets

std::string percent(double rate) { return format_fixed(100.0 * rate, 1) + " %"; }

std::string interval_text(const BinomialInterval& i) {
  return "[" + format_fixed(i.lower, 3) + ", " + format_fixed(i.upper, 3) + "]";
}

std::string fraction(long k, long n) { return std::to_string(k) + "/" + std::to_string(n); }

std::string duration_text(double s) {
  if (s < 60.0) return format_fixed(s, 0) + " s";
  return std::to_string(static_cast<long>(s) / 60) + " min " + std::to_string(static_cast<long>(s) % 60) + " s";
}

// "45s", "2m05s", "1h02m".
std::string eta_text(double s) {
  const long total = std::lround(std::max(0.0, s));
  char buffer[32];
  if (total < 60) {
    std::snprintf(buffer, sizeof buffer, "%lds", total);
  } else if (total < 3600) {
    std::snprintf(buffer, sizeof buffer, "%ldm%02lds", total / 60, total % 60);
  } else {
    std::snprintf(buffer, sizeof buffer, "%ldh%02ldm", total / 3600, (total % 3600) / 60);
  }
  return buffer;
}

std::string rate_text(double runs_per_s) { return format_fixed(runs_per_s, runs_per_s < 1.0 ? 2 : 1); }

// Progress of a campaign on stderr, called by the campaign under its lock. As a bar (on a terminal,
// or with --progress bar): one line rewritten in place (\r) at most every 0.25 s and at the end,
//   [########............] 412/1000 runs  41 %  4.7 runs/s  ETA 2m05s
// As lines (otherwise): a line every 10 % of the runs.
class ProgressPrinter {
 public:
  ProgressPrinter(std::ostream& err, bool bar) : err_(err), bar_(bar), start_(Clock::now()) {}
  ~ProgressPrinter() {
    if (open_line_) err_ << '\n' << std::flush;
  }
  ProgressPrinter(const ProgressPrinter&) = delete;
  ProgressPrinter& operator=(const ProgressPrinter&) = delete;

  void operator()(long done, long total) {
    const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
    if (bar_) {
      if (done < total && elapsed - last_print_s_ < kBarPeriod_s) return;
      last_print_s_ = elapsed;
      err_ << '\r' << progress_bar_line(done, total, elapsed) << "\x1b[K" << std::flush;
      open_line_ = true;
    } else {
      const long percent_done = done * 100 / total;
      if (percent_done < next_percent_ && done < total) return;
      next_percent_ = (percent_done / kLogProgressPercent + 1) * kLogProgressPercent;
      err_ << line(done, total, elapsed) << '\n' << std::flush;
    }
  }

 private:
  static std::string line(long done, long total, double elapsed_s) {
    const double rate = elapsed_s > 0.0 ? static_cast<double>(done) / elapsed_s : 0.0;
    std::string text = "verify: " + std::to_string(done) + "/" + std::to_string(total) + " runs (" +
                       std::to_string(done * 100 / total) + " %), " + format_fixed(rate, 2) + " runs/s";
    if (done < total && rate > 0.0) {
      text += ", about " + duration_text(static_cast<double>(total - done) / rate) + " left";
    } else if (done == total) {
      text += ", " + duration_text(elapsed_s);
    }
    return text;
  }

  std::ostream& err_;
  bool bar_;
  Clock::time_point start_;
  double last_print_s_ = -1e9;
  long next_percent_ = kLogProgressPercent;
  bool open_line_ = false;
};

std::string distribution_row_text(const DistributionSummary& s, int digits) {
  if (s.count == 0) return "—";
  return format_fixed(s.min, digits) + " / " + format_fixed(s.median, digits) + " / " + format_fixed(s.p90, digits) +
         " / " + format_fixed(s.max, digits);
}

void print_report(std::ostream& out, const CampaignReport& r, const std::string& source) {
  out << "campaign: " << r.runs << " runs of '" << r.scenario << "' ("
      << (source.empty() ? std::string("embedded default scenario") : source) << "), campaign seed " << r.seed
      << "\n\n";

  out << "success rates (95 % intervals):\n";
  TextTable rates({"quantity", "k/n", "rate", "Wilson", "Clopper–Pearson", "paper"},
                  {Align::kLeft, Align::kRight, Align::kRight, Align::kRight, Align::kRight, Align::kRight});
  auto rate_row = [&](const std::string& name, const RateEstimate& e, const std::string& paper) {
    rates.add_row({name, fraction(e.successes, e.trials), e.trials > 0 ? percent(e.rate()) : "—",
                   interval_text(e.wilson), interval_text(e.clopper_pearson), paper});
  };
  rate_row("assembly (captured)", r.assembly, fraction(kPaperAssemblySuccesses, kPaperTrials));
  rate_row("disassembly (of the captured)", r.disassembly, fraction(kPaperDisassemblySuccesses, kPaperTrials));
  rate_row("whole mission", r.mission, "");
  rates.print(out);

  out << "\nconsistency with the paper (Clopper–Pearson 95 % intervals overlap; Fisher's exact test):\n";
  TextTable paper(
      {"quantity", "paper", "paper interval", "ours", "our interval", "Fisher p", "consistent"},
      {Align::kLeft, Align::kRight, Align::kRight, Align::kRight, Align::kRight, Align::kRight, Align::kLeft});
  for (const PaperComparison* p : {&r.paper_assembly, &r.paper_disassembly}) {
    const RateEstimate& ours = p == &r.paper_assembly ? r.assembly : r.disassembly;
    paper.add_row({p->quantity, fraction(p->paper_successes, p->paper_trials), interval_text(p->comparison.theirs),
                   fraction(ours.successes, ours.trials), interval_text(p->comparison.ours),
                   format_fixed(p->comparison.fisher_p_value, 3),
                   ours.trials == 0           ? "— (no data)"
                   : p->comparison.consistent ? "yes"
                                              : "no"});
  }
  paper.print(out);

  out << "\nis P(assembly) ≥ " << format_fixed(r.theta, 2) << "? " << sprt_conclusion(r) << "\n"
      << "  SPRT H0: P ≤ " << format_fixed(r.sprt.p0, 2) << " vs H1: P ≥ " << format_fixed(r.sprt.p1, 2)
      << ", log-likelihood ratio " << format_fixed(r.sprt.log_likelihood_ratio, 3) << " after " << r.sprt.runs_used
      << " runs (thresholds " << format_fixed(r.sprt.lower_threshold, 3) << ", "
      << format_fixed(r.sprt.upper_threshold, 3) << ")\n";

  out << "\ndistributions (min / median / p90 / max):\n";
  TextTable dist({"quantity", "runs", "min / median / p90 / max", "mean", "paper"},
                 {Align::kLeft, Align::kRight, Align::kRight, Align::kRight, Align::kLeft});
  auto dist_row = [&](const std::string& name, const DistributionSummary& s, int digits,
                      const std::string& paper_text) {
    dist.add_row({name, std::to_string(s.count), distribution_row_text(s, digits),
                  s.count ? format_fixed(s.mean, digits) : "—", paper_text});
  };
  dist_row("docking time [s]", r.docking_time_s, 2,
           "3–15 s (" + fraction(r.docking_within_paper_range, r.docking_time_s.count) + " of ours inside)");
  dist_row("excursion after unit → assembled [m]", r.docking_switch_excursion_m, 3,
           "rise ≈ " + format_fixed(kPaperDockingRise_m, 3) + " m");
  dist_row("excursion after assembled → unit [m]", r.undocking_switch_excursion_m, 3, "safe");
  dist_row("alignment retries (¬#1)", r.alignment_retries, 1, "");
  dist_row("docking retries (¬#2)", r.docking_retries, 1, "");
  dist.print(out);

  if (r.failures.empty()) {
    out << "\nfailures: none\n";
  } else {
    out << "\nfailures by cause:\n";
    TextTable failures({"phase", "cause", "runs", "share", "aborted from", "run indices"},
                       {Align::kLeft, Align::kLeft, Align::kRight, Align::kRight, Align::kLeft, Align::kLeft});
    for (const FailureGroup& g : r.failures) {
      std::vector<std::string> shown;
      for (std::size_t i = 0; i < g.runs.size() && i < 8; ++i) shown.push_back(std::to_string(g.runs[i]));
      if (g.runs.size() > 8) shown.emplace_back("…");
      failures.add_row({g.phase, g.cause, std::to_string(g.count),
                        percent(static_cast<double>(g.count) / static_cast<double>(r.runs)), join(g.from, ", ", "—"),
                        join(shown)});
    }
    failures.print(out);
  }

  out << "\nthroughput: " << r.runs << " runs in " << format_fixed(r.wall_time_s, 1) << " s on " << r.jobs
      << (r.jobs == 1 ? " thread" : " threads") << ": " << format_fixed(r.runs_per_second, 2) << " runs/s ("
      << format_fixed(r.mean_run_wall_s, 3) << " s per run on one thread)\n";
}

// A multi-line value indented under its heading.
std::string indented(const std::string& text, const std::string& indent) {
  std::string out;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);)
    out += (out.empty() ? "" : "\n") + (line.empty() ? "" : indent + line);
  return out;
}

std::string reproduce_command(const VerifyCommandOptions& options, PropertyGroup group) {
  std::string line = "trady verify --properties --property " + to_string(group) + " --cases " +
                     std::to_string(options.cases) + " --seed " + std::to_string(options.seed);
  if (!options.scenario_path.empty()) line += " " + shell_quoted(options.scenario_path);
  return line;
}

// Each property of the chosen groups through check_property(), reported as rc::check does.
int run_properties_mode(const VerifyCommandOptions& options, std::ostream& out) {
  if (options.cases < 1 || options.cases > INT_MAX) {
    throw std::invalid_argument("--cases must be between 1 and " + std::to_string(INT_MAX) + " (got " +
                                std::to_string(options.cases) + ")");
  }
  std::vector<PropertyGroup> groups;
  try {
    groups = property_groups_from_string(options.property);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("--property: ") + e.what());
  }
  MissionPropertySuiteOptions suite;
  suite.config = load_mission_config(options.scenario_path, ScenarioOverrides{});
  if (!options.output_directory.empty()) {
    prepare_output_directory(options.output_directory);
    suite.stateful_failure_file = fs::path(options.output_directory) / "stateful_failure.yaml";
  }
  const std::vector<MissionProperty> properties = mission_property_suite(groups, suite);
  out << "properties of mission '" << suite.config.name << "': " << properties.size()
      << (properties.size() == 1 ? " property (" : " properties (") << options.property << "), " << options.cases
      << " cases each, seed " << options.seed << '\n'
      << std::flush;

  long failed = 0;
  for (const MissionProperty& p : properties) {
    out << "\n- " << to_string(p.group) << ": " << p.name << '\n' << std::flush;
    PropertyCheckOptions check;
    check.seed = options.seed;
    check.cases = static_cast<int>(options.cases);
    check.max_size = p.max_size;
    const auto start = Clock::now();
    const PropertyCheckResult r = check_property(p.run_case, check);
    const double elapsed_s = std::chrono::duration<double>(Clock::now() - start).count();
    if (r.passed()) {
      out << "OK, passed " << r.cases_passed << " tests (" << format_fixed(elapsed_s, 1) << " s)\n";
      for (const auto& [tags, count] : r.classes) {
        out << "  " << format_fixed(100.0 * count / std::max(1, r.cases_passed), 2) << "% - " << tags << '\n';
      }
      continue;
    }
    ++failed;
    if (r.verdict == PropertyCheckResult::Verdict::kFailed) {
      out << "Falsifiable after " << r.cases_passed + 1 << " tests and " << r.shrinks << " shrinks\n\n"
          << "shrunk counterexample:\n";
      for (const auto& [type, value] : r.counterexample) {
        out << indented(value.empty() ? std::string("(empty)") : value, "    ") << '\n';
      }
      out << "\n" << indented(r.message, "  ") << '\n';
      if (p.group == PropertyGroup::kStateful) {
        out << "the shrunk sequence is written as a scenario: trady simulate "
            << shell_quoted(suite.stateful_failure_file.string()) << '\n';
      }
    } else {
      out << to_string(r.verdict) << " after " << r.cases_passed << " tests: " << r.message << '\n';
    }
    out << "\nreproduce: " << reproduce_command(options, p.group) << '\n';
  }
  const long passed = static_cast<long>(properties.size()) - failed;
  out << '\n'
      << passed << " of " << properties.size() << (properties.size() == 1 ? " property passed" : " properties passed")
      << (failed > 0 ? ", " + std::to_string(failed) + " failed" : std::string()) << '\n';
  return failed > 0 ? 1 : 0;
}

int run_campaign_mode(const VerifyCommandOptions& options, std::ostream& out, std::ostream& err) {
  const long runs = *options.runs;
  if (runs < 1) throw std::invalid_argument("--runs must be at least 1 (got " + std::to_string(runs) + ")");
  if (options.jobs < 0) {
    throw std::invalid_argument("--jobs must be ≥ 0 (0: one per hardware thread; got " + std::to_string(options.jobs) +
                                ")");
  }
  if (!(options.theta - kReportSprtDelta > 0.0 && options.theta + kReportSprtDelta < 1.0)) {
    throw std::invalid_argument("--theta must be in (" + format_number(kReportSprtDelta) + ", " +
                                format_number(1.0 - kReportSprtDelta) + ") (the SPRT tests θ ± " +
                                format_number(kReportSprtDelta) + "; got " + format_number(options.theta) + ")");
  }
  ScenarioOverrides overrides;
  overrides.end_time_s = options.end_time_s;
  const MissionConfig base = load_mission_config(options.scenario_path, overrides);
  // The report replaces --out as a whole at the end (StagedDirectory). Under MPI every rank would
  // take the lock, so there the directory is only checked and rank 0 writes into it directly.
  std::optional<StagedDirectory> staged;
  if (!options.output_directory.empty()) {
    if (options.mpi) {
      prepare_output_directory(options.output_directory);
    } else {
      staged.emplace(options.output_directory);
    }
  }

  CampaignOptions campaign;
  campaign.runs = runs;
  campaign.seed = options.seed;
  campaign.jobs = options.jobs;
  std::optional<ProgressPrinter> printer;
  if (!options.quiet) {
    const bool bar =
        options.progress == "bar" || (options.progress == "auto" && &err == &std::cerr && ::isatty(STDERR_FILENO) == 1);
    printer.emplace(err, bar);
    campaign.progress = [&printer](long done, long total) { (*printer)(done, total); };
  }
  CampaignResult result;
  if (options.mpi) {
    std::optional<CampaignResult> merged = run_campaign_mpi(base, campaign);
    if (!merged) return 0;  // not rank 0: rank 0 reports
    result = std::move(*merged);
  } else {
    const InterruptRequests interrupts;  // Ctrl-C: no new run starts; the finished ones are reported
    campaign.stop_requested = [] { return InterruptRequests::requested(); };
    result = run_campaign(base, campaign);
  }
  printer.reset();  // ends an open terminal line
  int code = 0;
  if (result.interrupted) {
    err << "trady: interrupted: " << result.records.size() << " of " << result.runs
        << " runs finished; the report and runs.csv cover those\n";
    if (result.records.empty()) return kExitInterrupted;  // nothing to report; --out is left as it was
    code = kExitInterrupted;
  }
  const CampaignReport report = make_report(result, options.theta);
  print_report(out, report, options.scenario_path);

  if (!options.output_directory.empty()) {
    const fs::path dir = staged ? staged->path() : fs::path(options.output_directory);
    write_runs_csv(result, dir / kRunsCsvFile);
    write_report_json(report, dir / kReportJsonFile);
    (void)write_campaign_tables(dir.string(), report);
    // The figures first, so that report.md links exactly the images that were drawn.
    std::vector<ReportFigure> figures;
    if (!options.no_plots) {
      const PlotOutcome plots = render_campaign_plots(dir.string(), report);
      if (plots.rendered) {
        figures = campaign_figures(report);
      } else {
        err << "trady: warning: " << plots.warning << '\n';
      }
    }
    write_report_markdown(report, dir / kReportMarkdownFile, campaign_command_line(options), figures);
    out << "\nwrote " << kReportMarkdownFile << ", " << kReportJsonFile << ", " << kRunsCsvFile << " and the tables "
        << kSuccessByGustCsv << ", " << kSuccessByNoiseCsv << ", " << kSuccessByDownwashCsv << ", " << kDockingTimesCsv
        << " to " << options.output_directory << '\n';
    if (!figures.empty()) {
      std::vector<std::string> names;
      for (const ReportFigure& f : figures) names.push_back(fs::path(f.file).stem().string());
      out << "wrote the figures " << join(names) << " (.png, .svg) and " << kCampaignPlotScript
          << "; report.md links them\n";
    }
    if (staged) staged->commit();
  }
  return code;
}

}  // namespace

std::string progress_bar_line(long done, long total, double elapsed_s) {
  const long shown_total = std::max(1L, total);
  const long filled = std::clamp(done * kBarWidth / shown_total, 0L, static_cast<long>(kBarWidth));
  const double rate = elapsed_s > 0.0 ? static_cast<double>(done) / elapsed_s : 0.0;
  std::string text = "[" + std::string(static_cast<std::size_t>(filled), '#') +
                     std::string(static_cast<std::size_t>(kBarWidth - filled), '.') + "] " + std::to_string(done) +
                     "/" + std::to_string(total) + " runs  " + std::to_string(done * 100 / shown_total) + " %  " +
                     rate_text(rate) + " runs/s";
  if (done >= total) return text + "  in " + eta_text(elapsed_s);
  if (rate > 0.0) return text + "  ETA " + eta_text(static_cast<double>(total - done) / rate);
  return text;
}

std::string campaign_command_line(const VerifyCommandOptions& options) {
  std::string line =
      "trady verify --runs " + std::to_string(options.runs.value_or(0)) + " --seed " + std::to_string(options.seed);
  if (options.theta != VerifyCommandOptions{}.theta) line += " --theta " + format_number(options.theta);
  if (options.end_time_s) line += " --end-time " + format_number(*options.end_time_s);
  if (!options.scenario_path.empty()) line += " " + options.scenario_path;
  return line;
}

CLI::App* add_verify_command(CLI::App& app, VerifyCommandOptions& options) {
  CLI::App* sub = app.add_subcommand(
      "verify", "Verify the TRADY mission: graph checks (--graph), properties (--properties), Monte Carlo (--runs N)");
  sub->add_option("SCENARIO", options.scenario_path,
                  "Scenario file (YAML; see `trady scenario show`), or a model (" + join(command_models().names()) +
                      "); default: the embedded default scenario")
      ->type_name("");
  CLI::Option_group* model = sub->add_option_group("model", "Specs of a model (with MODEL)");
  model->add_option("--spec", options.specs, "An STL formula every run must satisfy (repeatable), e.g. 'G(h >= 0)'")
      ->type_name("FORMULA");
  model->add_option("--spec-file", options.spec_file, "A file of STL formulas, one per line ('#' starts a comment)")
      ->type_name("FILE");
  model
      ->add_option("--plan", options.plan_path,
                   "What a campaign draws (YAML: parameters and inputs with distributions); default: every "
                   "parameter uniform over its declared range")
      ->type_name("FILE");
  model->add_option("--max-inputs", options.max_inputs, "--properties: the longest generated input timeline")
      ->capture_default_str()
      ->type_name("N");
  sub->add_flag("--graph", options.graph,
                "Check the discrete graph of the scenario's automaton (Boost.Graph): every location reachable, no "
                "deadlock but the terminal locations, every cycle left by a timeout, Abort reachable");
  CLI::Option_group* properties =
      sub->add_option_group("properties", "Randomized properties with shrinking (mode: --properties)");
  properties->add_flag("--properties", options.properties,
                       "Check the mission's properties on random cases (RapidCheck); a failure is shrunk and printed "
                       "with the command that reproduces it");
  properties
      ->add_option("--property", options.property,
                   "guard (the guard algebra of #1 and #2), determinism (one outcome per location and state), "
                   "contract (the switching contracts), stateful (random command sequences), or all")
      ->capture_default_str()
      ->type_name("GROUP");
  properties->add_option("--cases", options.cases, "Cases per property (a stateful or contract case is a mission)")
      ->capture_default_str()
      ->type_name("N");
  CLI::Option_group* campaign = sub->add_option_group("campaign", "Monte Carlo campaign (mode: --runs N)");
  campaign
      ->add_option_function<long>(
          "--runs", [&options](const long& n) { options.runs = n; },
          "Run a Monte Carlo campaign of N missions, each with its own drawn start offset, disturbance levels "
          "and model error")
      ->type_name("N");
  campaign
      ->add_option("--seed", options.seed,
                   "Seed: every run's draw and mission seed derive from it (--runs); RapidCheck's seed (--properties)")
      ->capture_default_str()
      ->type_name("S");
  campaign
      ->add_option("--jobs", options.jobs,
                   "Worker threads (0: one per hardware thread); the results do not depend on it")
      ->capture_default_str()
      ->type_name("J");
  campaign
      ->add_option_function<double>(
          "--theta",
          [&options](const double& theta) {
            options.theta = theta;
            options.theta_given = true;
          },
          "The SPRT's question: is P(assembly) ≥ θ? (δ = 0.05, α = β = 0.05); for a model: is P(spec holds) ≥ θ? "
          "(default 0.85 for the mission, no SPRT for a model)")
      ->type_name("θ");
  campaign
      ->add_option_function<double>(
          "--end-time", [&options](const double& t) { options.end_time_s = t; },
          "End time of every run [s] (default: the scenario's); a run still flying then counts as incomplete")
      ->type_name("S");
  campaign
      ->add_option("--out", options.output_directory,
                   "--runs: write report.md, report.json, runs.csv, the tables of success by disturbance level and "
                   "docking times, and their plots; --properties: the stateful property's shrunk failure "
                   "(created if missing)")
      ->type_name("DIR");
  campaign->add_flag("--mpi", options.mpi,
                     "Shard the runs across the ranks of `mpirun -np K trady verify …`; rank 0 prints and writes the "
                     "same report as one process (needs a build with MPI)");
  campaign
      ->add_option("--progress", options.progress,
                   "auto: a progress bar when stderr is a terminal, else a line every 10 %; bar; lines")
      ->check(CLI::IsMember({"auto", "bar", "lines"}))
      ->capture_default_str();
  campaign->add_flag("--quiet", options.quiet, "No progress on stderr");
  campaign->add_flag("--no-plots", options.no_plots, "With --out: do not run gnuplot (the tables are still written)");
  sub->footer(
      "A mode is required: --graph prints the graph checks (exit 1 if one fails); --properties checks the\n"
      "properties (exit 1 if one fails, with its shrunk counterexample and the command that reproduces it);\n"
      "--runs N runs a Monte Carlo campaign around the scenario and reports assembly and disassembly success\n"
      "with Wilson and Clopper–Pearson 95 % intervals, their consistency with the paper's 13/15 and 15/15, an\n"
      "SPRT for P(assembly) ≥ θ, success by disturbance level, docking times and failures by cause.\n"
      "Exit codes: 0 the verification ran (a campaign: whatever the success rate); 1 a graph check or a property\n"
      "failed; 2 a usage error, a bad scenario or an unwritable output directory.");
  return sub;
}

int run_verify_command(const VerifyCommandOptions& options, std::ostream& out, std::ostream& err) {
  const bool with_specs = !options.specs.empty() || !options.spec_file.empty() || !options.plan_path.empty();
  std::optional<Model> scenario;  // a scenario verified against specs: the mission as a model around it
  if (with_specs && model_named(options.scenario_path) == nullptr) scenario = scenario_model(options.scenario_path);
  if (const Model* model = scenario ? &*scenario : model_named(options.scenario_path)) {
    ModelCommandOptions m;
    m.specs = options.specs;
    m.spec_file = options.spec_file;
    m.plan_path = options.plan_path;
    m.output_directory = options.output_directory;
    m.end_time_s = options.end_time_s;
    m.properties = options.properties;
    m.cases = options.cases;
    m.max_inputs = options.max_inputs;
    m.runs = options.runs;
    m.seed = options.seed;
    m.jobs = options.jobs;
    if (options.theta_given) m.theta = options.theta;
    m.quiet = options.quiet;
    if (options.graph) throw std::invalid_argument("for a model, use `trady graph " + model->name + "`");
    return run_model_verify(*model, m, out, err);
  }
  if (options.graph) {
    const MissionConfig config = load_mission_config(options.scenario_path, ScenarioOverrides{});
    const GraphCheckReport report = check_graph(make_mission(config));
    out << "graph checks of the mission automaton of '" << config.name << "':\n" << format_graph_check_table(report);
    if (!options.runs) return report.all_passed() ? 0 : 1;
  }
  if (options.properties) {
    const int status = run_properties_mode(options, out);
    if (status != 0 || !options.runs) return status;
  }
  if (options.runs) return run_campaign_mode(options, out, err);
  throw std::invalid_argument(
      "verify needs a mode: --graph for the graph checks, --properties for the stateful property, --runs N for a "
      "Monte Carlo campaign of N missions (see trady "
      "verify --help)");
}

}  // namespace trady::cli
