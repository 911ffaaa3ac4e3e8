#include "verify_command.hpp"

#include <unistd.h>

#include <sys/wait.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "campaign_mpi.hpp"
#include "mission_outputs.hpp"
#include "mission_plots.hpp"
#include "simulate_command.hpp"
#include "text_table.hpp"
#include "trady/verification/campaign.hpp"
#include "trady/verification/campaign_report.hpp"
#include "trady/verification/graph_checks.hpp"
#include "trady/verification/mission_properties.hpp"

#include <rapidcheck.h>

namespace trady::cli {
namespace {

namespace fs = std::filesystem;
using Align = TextTable::Align;
using Clock = std::chrono::steady_clock;

constexpr double kTerminalProgressPeriod_s = 2.0;  // at most one update this often on a terminal
constexpr long kLogProgressPercent = 10;           // otherwise a line every 10 % of the runs

constexpr const char* kReportMarkdownFile = "report.md";
constexpr const char* kReportJsonFile = "report.json";
constexpr const char* kRunsCsvFile = "runs.csv";

std::string general(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%g", value);
  return buffer;
}

std::string percent(double rate) { return format_fixed(100.0 * rate, 1) + " %"; }

std::string interval_text(const BinomialInterval& i) {
  return "[" + format_fixed(i.lower, 3) + ", " + format_fixed(i.upper, 3) + "]";
}

std::string fraction(long k, long n) { return std::to_string(k) + "/" + std::to_string(n); }

std::string duration_text(double s) {
  if (s < 60.0) return format_fixed(s, 0) + " s";
  return std::to_string(static_cast<long>(s) / 60) + " min " + std::to_string(static_cast<long>(s) % 60) + " s";
}

// A single-quoted word for /bin/sh.
std::string shell_quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// Progress of a campaign on stderr: on a terminal one line updated in place at most every 2 s
// (and at the end); otherwise a line every 10 % of the runs. Called by the campaign under its lock.
class ProgressPrinter {
 public:
  ProgressPrinter(std::ostream& err, bool terminal) : err_(err), terminal_(terminal), start_(Clock::now()) {}
  ~ProgressPrinter() {
    if (open_line_) err_ << '\n' << std::flush;
  }
  ProgressPrinter(const ProgressPrinter&) = delete;
  ProgressPrinter& operator=(const ProgressPrinter&) = delete;

  void operator()(long done, long total) {
    const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
    if (terminal_) {
      if (done < total && elapsed - last_print_s_ < kTerminalProgressPeriod_s) return;
      last_print_s_ = elapsed;
      err_ << '\r' << line(done, total, elapsed) << "\x1b[K" << std::flush;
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
  bool terminal_;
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

// A bin width from 0.1, 0.2, 0.5, 1, 2, 5, … giving at most 30 bins over the range.
double bin_width(double span) {
  for (double scale = 0.1;; scale *= 10.0) {
    for (double m : {1.0, 2.0, 5.0}) {
      if (span / (m * scale) <= 30.0) return m * scale;
    }
  }
}

std::string docking_plot_script(const CampaignReport& r) {
  std::ostringstream gp;
  const double lo = std::min(r.docking_time_s.min, kPaperDockingMin_s);
  const double hi = std::max(r.docking_time_s.max, kPaperDockingMax_s);
  const double width = bin_width(hi - lo);
  std::map<long, long> bins;  // as gnuplot's bin() below
  for (double t : r.docking_times_s) ++bins[static_cast<long>(std::floor(t / width))];
  long tallest = 0;
  for (const auto& [bin, count] : bins) tallest = std::max(tallest, count);
  gp << "# Docking-time histogram of the campaign (" << r.runs << " runs of '" << r.scenario << "', seed " << r.seed
     << "), written by `trady verify`.\n"
     << "# Edit and re-run in this directory:  gnuplot docking_times.gp\n"
     << "set encoding utf8\n"
     << "$times << EOD\n";
  for (double t : r.docking_times_s) gp << general(t) << '\n';
  gp << "EOD\n"
     << "binwidth = " << general(width) << "\n"
     << "bin(x) = binwidth * floor(x / binwidth) + binwidth / 2.0\n"
     << "set style fill solid 0.6 border -1\n"
     << "set boxwidth binwidth * 0.95\n"
     << "set grid ytics\n"
     << "set xrange [" << general(width * std::floor(lo / width) - width) << ":"
     << general(width * std::ceil(hi / width) + width) << "]\n"
     << "set yrange [0:*]\n"
     << "set offsets 0, 0, graph 0.08, 0\n"
     << (tallest <= 10 ? "set ytics 1\n" : "") << "set xlabel 'docking time, assemble command → capture [s]'\n"
     << "set ylabel 'runs'\n"
     << "set title \"" << r.docking_time_s.count << " captured runs of " << r.runs
     << "; dashed lines: the paper's 3–15 s\" noenhanced\n"
     << "set arrow 1 from " << kPaperDockingMin_s << ", graph 0 to " << kPaperDockingMin_s
     << ", graph 1 nohead dt 2 lw 2 lc rgb 'gray30'\n"
     << "set arrow 2 from " << kPaperDockingMax_s << ", graph 0 to " << kPaperDockingMax_s
     << ", graph 1 nohead dt 2 lw 2 lc rgb 'gray30'\n"
     << "do for [format in \"png svg\"] {\n"
     << "  if (format eq \"png\") { set terminal pngcairo size 900,500 noenhanced font 'Sans,10' }"
        " else { set terminal svg size 900,500 dynamic noenhanced background rgb 'white' font 'Sans,10' }\n"
     << "  set output 'docking_times.'.format\n"
     << "  plot $times using (bin($1)):(1.0) smooth freq with boxes lc rgb '#4a7ebb' notitle\n"
     << "  set output\n"
     << "}\n";
  return gp.str();
}

// Writes docking_times.gp and runs gnuplot on it; returns a warning (empty when the images were made).
std::string render_docking_plot(const std::string& directory, const CampaignReport& r) {
  if (r.docking_time_s.count == 0) return "no run was captured: docking-time histogram skipped";
  const fs::path dir(directory);
  write_file_atomically((dir / "docking_times.gp").string(), docking_plot_script(r));
  const std::optional<std::string> gnuplot = find_gnuplot();
  if (!gnuplot) {
    return "gnuplot not found on PATH; histogram skipped (install gnuplot and run `gnuplot docking_times.gp` in " +
           dir.string() + ")";
  }
  const std::string command = "cd " + shell_quoted(dir.string()) + " && " + shell_quoted(*gnuplot) +
                              " docking_times.gp > docking_times.log 2>&1";
  const int status = std::system(command.c_str());
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    return "gnuplot failed on " + (dir / "docking_times.gp").string() + "; see " + (dir / "docking_times.log").string();
  }
  std::error_code ec;
  if (fs::file_size(dir / "docking_times.log", ec) == 0 && !ec) fs::remove(dir / "docking_times.log", ec);
  for (const char* ext : {".png", ".svg"}) {
    if (!fs::exists(dir / (std::string("docking_times") + ext), ec)) {
      return "gnuplot did not write docking_times" + std::string(ext);
    }
  }
  return {};
}

int run_campaign_mode(const VerifyCommandOptions& options, std::ostream& out, std::ostream& err) {
  const long runs = *options.runs;
  if (runs < 1) throw std::invalid_argument("--runs must be at least 1 (got " + std::to_string(runs) + ")");
  if (options.jobs < 0) {
    throw std::invalid_argument("--jobs must be ≥ 0 (0: one per hardware thread; got " + std::to_string(options.jobs) +
                                ")");
  }
  if (!(options.theta - kReportSprtDelta > 0.0 && options.theta + kReportSprtDelta < 1.0)) {
    throw std::invalid_argument("--theta must be in (" + general(kReportSprtDelta) + ", " +
                                general(1.0 - kReportSprtDelta) + ") (the SPRT tests θ ± " + general(kReportSprtDelta) +
                                "; got " + general(options.theta) + ")");
  }
  ScenarioOverrides overrides;
  overrides.end_time_s = options.end_time_s;
  const MissionConfig base = load_mission_config(options.scenario_path, overrides);
  if (!options.output_directory.empty()) prepare_output_directory(options.output_directory);

  CampaignOptions campaign;
  campaign.runs = runs;
  campaign.seed = options.seed;
  campaign.jobs = options.jobs;
  std::optional<ProgressPrinter> printer;
  if (!options.quiet) {
    printer.emplace(err, &err == &std::cerr && ::isatty(STDERR_FILENO) == 1);
    campaign.progress = [&printer](long done, long total) { (*printer)(done, total); };
  }
  CampaignResult result;
  if (options.mpi) {
    std::optional<CampaignResult> merged = run_campaign_mpi(base, campaign);
    if (!merged) return 0;  // not rank 0: rank 0 reports
    result = std::move(*merged);
  } else {
    result = run_campaign(base, campaign);
  }
  printer.reset();  // ends an open terminal line
  const CampaignReport report = make_report(result, options.theta);
  print_report(out, report, options.scenario_path);

  if (!options.output_directory.empty()) {
    const fs::path dir(options.output_directory);
    write_runs_csv(result, dir / kRunsCsvFile);
    write_report_json(report, dir / kReportJsonFile);
    write_report_markdown(report, dir / kReportMarkdownFile, campaign_command_line(options));
    out << "\nwrote " << kReportMarkdownFile << ", " << kReportJsonFile << " and " << kRunsCsvFile << " to "
        << options.output_directory << '\n';
    if (!options.no_plots) {
      const std::string warning = render_docking_plot(options.output_directory, report);
      if (warning.empty()) {
        out << "wrote the docking-time histogram (docking_times.png, .svg) and docking_times.gp\n";
      } else {
        err << "trady: warning: " << warning << '\n';
      }
    }
  }
  return 0;
}

}  // namespace

std::string campaign_command_line(const VerifyCommandOptions& options) {
  std::string line =
      "trady verify --runs " + std::to_string(options.runs.value_or(0)) + " --seed " + std::to_string(options.seed);
  if (options.theta != VerifyCommandOptions{}.theta) line += " --theta " + general(options.theta);
  if (options.end_time_s) line += " --end-time " + general(*options.end_time_s);
  if (!options.scenario_path.empty()) line += " " + options.scenario_path;
  return line;
}

CLI::App* add_verify_command(CLI::App& app, VerifyCommandOptions& options) {
  CLI::App* sub = app.add_subcommand("verify", "Verify the TRADY mission: Monte Carlo campaigns (--runs N)");
  sub->add_option("SCENARIO", options.scenario_path,
                  "Scenario file (YAML; see `trady scenario show`); default: the embedded default scenario")
      ->type_name("");
  sub->add_flag("--graph", options.graph,
                "Check the discrete graph of the scenario's automaton (Boost.Graph): every location reachable, no "
                "deadlock but the terminal locations, every cycle left by a timeout, Abort reachable");
  sub->add_flag("--properties", options.properties,
                "Run the stateful property of the mission (random command sequences; FSM invariants after every "
                "command; failures shrunk and written as a scenario)");
  sub->add_option("--cases", options.cases, "--properties: number of random command sequences")->capture_default_str();
  CLI::Option_group* campaign = sub->add_option_group("campaign", "Monte Carlo campaign (mode: --runs N)");
  campaign
      ->add_option_function<long>(
          "--runs", [&options](const long& n) { options.runs = n; },
          "Run a Monte Carlo campaign of N missions, each with its own drawn start offset, disturbance levels "
          "and model error")
      ->type_name("N");
  campaign->add_option("--seed", options.seed, "Campaign seed: every run's draw and mission seed derive from it")
      ->capture_default_str()
      ->type_name("S");
  campaign
      ->add_option("--jobs", options.jobs,
                   "Worker threads (0: one per hardware thread); the results do not depend on it")
      ->capture_default_str()
      ->type_name("J");
  campaign->add_option("--theta", options.theta, "The SPRT's question: is P(assembly) ≥ θ? (δ = 0.05, α = β = 0.05)")
      ->capture_default_str()
      ->type_name("θ");
  campaign
      ->add_option_function<double>(
          "--end-time", [&options](const double& t) { options.end_time_s = t; },
          "End time of every run [s] (default: the scenario's); a run still flying then counts as incomplete")
      ->type_name("S");
  campaign
      ->add_option("--out", options.output_directory,
                   "Write report.md, report.json, runs.csv and the docking-time histogram into this directory "
                   "(created if missing)")
      ->type_name("DIR");
  campaign->add_flag("--mpi", options.mpi,
                     "Shard the runs across the ranks of `mpirun -np K trady verify …`; rank 0 prints and writes the "
                     "same report as one process (needs a build with MPI)");
  campaign->add_flag("--quiet", options.quiet, "No progress lines on stderr");
  campaign->add_flag("--no-plots", options.no_plots, "With --out: do not run gnuplot");
  sub->footer(
      "A mode is required: --graph prints the graph checks (exit 1 if one fails); --runs N runs a Monte Carlo campaign "
      "around the scenario and reports assembly and\n"
      "disassembly success with Wilson and Clopper–Pearson 95 % intervals, their consistency with the paper's\n"
      "13/15 and 15/15, an SPRT for P(assembly) ≥ θ, docking times and failures by cause.\n"
      "Exit codes: 0 the verification ran (whatever the success rate); 2 a usage error, a bad scenario or an\n"
      "unwritable output directory.");
  return sub;
}

int run_verify_command(const VerifyCommandOptions& options, std::ostream& out, std::ostream& err) {
  if (options.graph) {
    const MissionConfig config = load_mission_config(options.scenario_path, ScenarioOverrides{});
    const GraphCheckReport report = check_graph(make_mission(config));
    out << "graph checks of the mission automaton of '" << config.name << "':\n" << format_graph_check_table(report);
    if (!options.runs) return report.all_passed() ? 0 : 1;
  }
  if (options.properties) {
    if (options.cases < 1)
      throw std::invalid_argument("--cases must be at least 1 (got " + std::to_string(options.cases) + ")");
    MissionPropertyOptions p;
    p.config = load_mission_config(options.scenario_path, ScenarioOverrides{});
    if (!options.output_directory.empty()) {
      prepare_output_directory(options.output_directory);
      p.failure_file = fs::path(options.output_directory) / "stateful_failure.yaml";
    }
    // RapidCheck reads its configuration once, from RC_PARAMS; a value in the environment wins.
    const std::string params = "max_success=" + std::to_string(options.cases) +
                               " max_size=30 seed=" + std::to_string(options.seed) + " verbose_progress=0";
    ::setenv("RC_PARAMS", params.c_str(), /*overwrite=*/0);
    out << "stateful property of mission '" << p.config.name << "' (" << options.cases << " cases, seed "
        << options.seed << "; RapidCheck reports on stderr)\n";
    const bool passed =
        rc::check("mission invariants under random commands", [p] { mission_property_case(make_mission, p); });
    out << (passed ? "passed" : "FAILED — shrunk sequence written to " + p.failure_file.string()) << '\n';
    if (!passed || !options.runs) return passed ? 0 : 1;
  }
  if (options.runs) return run_campaign_mode(options, out, err);
  throw std::invalid_argument(
      "verify needs a mode: --graph for the graph checks, --properties for the stateful property, --runs N for a "
      "Monte Carlo campaign of N missions (see trady "
      "verify --help)");
}

}  // namespace trady::cli
