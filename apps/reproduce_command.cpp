#include "reproduce_command.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>
#include <optional>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>

#include "experiment_command.hpp"
#include "mission_outputs.hpp"
#include "paper_figures.hpp"
#include "simulate_command.hpp"
#include "text_table.hpp"
#include "trady/automata/atomic_file.hpp"
#include "trady/automata/text_format.hpp"
#include "trady/controllers/rotor_optimizer.hpp"
#include "trady/robot/flight_experiments.hpp"
#include "trady/verification/campaign.hpp"
#include "trady/verification/campaign_report.hpp"

namespace trady::cli {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// One row of the table. `paper` and `trady` are the figures as printed; `comparison` the ratio
// (trady / paper) or difference (trady − paper) where both are numbers.
struct Row {
  std::string group;  // the experiment the row belongs to (one command each)
  std::string quantity;
  std::string paper;
  std::string trady;
  std::string comparison;
  std::string assumptions;
};

struct Group {
  std::string name;
  std::string command;  // the trady command line that shows the same figures
  double wall_s = 0.0;
};

std::string ratio(double ours, double theirs, int digits = 2) {
  return theirs != 0.0 ? format_fixed(ours / theirs, digits) + "×" : std::string("—");
}

std::string difference(double ours, double theirs, int digits, const std::string& unit) {
  const double d = ours - theirs;
  return (d >= 0.0 ? "+" : "") + format_fixed(d, digits) + " " + unit;
}

std::string fraction(long k, long n) { return std::to_string(k) + "/" + std::to_string(n); }

std::string percent_interval(const BinomialInterval& i) {
  return "[" + format_fixed(100.0 * i.lower, 1) + ", " + format_fixed(100.0 * i.upper, 1) + "] %";
}

std::string rate_cell(const RateEstimate& r) {
  return fraction(r.successes, r.trials) + " = " + format_fixed(100.0 * r.rate(), 1) + " % (Wilson " +
         percent_interval(r.wilson) + ")";
}

std::string fisher_cell(const PaperComparison& p) {
  return "Fisher p = " + format_fixed(p.comparison.fisher_p_value, 3) +
         (p.comparison.consistent ? ", intervals overlap" : ", intervals disjoint");
}

// Markdown cells must not hold a bar or a line break.
std::string cell(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '|') {
      out += "\\|";
    } else if (c == '\n' || c == '\r') {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out;
}

class Reproduction {
 public:
  Reproduction(const ReproduceCommandOptions& options, std::ostream& err)
      : options_(options), budget_(ReproduceBudget::of(options.quick)), err_(err) {}

  void rotor_design();
  void flight_experiments();
  void transition(const fs::path& directory);
  void campaigns(const fs::path& directory);

  [[nodiscard]] const std::vector<Row>& rows() const { return rows_; }
  [[nodiscard]] const std::vector<Group>& groups() const { return groups_; }
  [[nodiscard]] const ReproduceBudget& budget() const { return budget_; }
  [[nodiscard]] int failures() const { return failures_; }

 private:
  // Runs `work` as the group `name` and times it.
  void group(const std::string& name, const std::string& command, const std::function<void()>& work) {
    if (!options_.quiet) err_ << "reproduce: " << name << " …\n";
    const auto start = Clock::now();
    current_ = name;
    work();
    groups_.push_back({name, command, std::chrono::duration<double>(Clock::now() - start).count()});
  }
  void row(std::string quantity, std::string paper, std::string trady, std::string comparison,
           std::string assumptions) {
    rows_.push_back({current_, std::move(quantity), std::move(paper), std::move(trady), std::move(comparison),
                     std::move(assumptions)});
  }

  const ReproduceCommandOptions& options_;
  ReproduceBudget budget_;
  std::ostream& err_;
  std::vector<Row> rows_;
  std::vector<Group> groups_;
  std::string current_;
  int failures_ = 0;
};

void Reproduction::rotor_design() {
  const RotorDesignProblem problem;
  const bool counter = problem.counter_torque == CounterTorque::kInclude;
  const std::string torque_note = counter ? "τ with the rotors' counter torque" : "τ without counter torque";
  group("rotor design (table:op_result)", "trady rotors evaluate", [&] {
    using P = PublishedGuaranteedWrenches;
    const RotorDesignEvaluation e = evaluate_rotor_design(problem, published_rotor_angles());
    const double unit_tau = counter ? e.unit_torque_with_counter_torque_nm : e.unit_torque_nm;
    const double assem_tau = counter ? e.assembled_torque_with_counter_torque_nm : e.assembled_torque_nm;
    const std::string published = "the published angles, table:op_param; ";
    row("f_min,unit [N]", format_fixed(P::kUnitForce_n, 2), format_fixed(e.unit_force_n, 3),
        difference(e.unit_force_n, P::kUnitForce_n, 3, "N"), published + "about (0, 0, m g)");
    row("τ_min,unit [N·m]", format_fixed(P::kUnitTorque_nm, 2), format_fixed(unit_tau, 3),
        difference(unit_tau, P::kUnitTorque_nm, 3, "N·m"), published + torque_note);
    row("f_min,assem [N]", format_fixed(P::kAssembledForce_n, 2), format_fixed(e.assembled_force_n, 3),
        difference(e.assembled_force_n, P::kAssembledForce_n, 3, "N"), published + "two units at the docked distance");
    row("τ_min,assem [N·m]", format_fixed(P::kAssembledTorque_nm, 2), format_fixed(assem_tau, 3),
        difference(assem_tau, P::kAssembledTorque_nm, 3, "N·m"), published + torque_note);
  });
  const std::string command = "trady rotors optimize --seed " + std::to_string(options_.seed) + " --evaluations " +
                              std::to_string(budget_.isres_evaluations);
  group("rotor design optimum (ISRES)", command, [&] {
    RotorOptimizerOptions settings;
    settings.seed = static_cast<unsigned>(options_.seed);
    settings.max_evaluations = budget_.isres_evaluations;
    const RotorOptimizationResult r = optimize_rotor_design(problem, settings);
    const RotorDesignEvaluation published = evaluate_rotor_design(problem, published_rotor_angles());
    std::string angles;
    for (int i = 0; i < 4; ++i) {
      angles +=
          (i ? "; " : "") + format_fixed(r.best.angles_rad[i](0), 3) + ", " + format_fixed(r.best.angles_rad[i](1), 3);
    }
    using P = PublishedGuaranteedWrenches;
    const double paper_score = P::kAssembledForce_n + P::kAssembledTorque_nm;  // w1 = w2 = 1
    row("score S = w1 f_min,assem + w2 τ_min,assem",
        format_fixed(paper_score, 2) + " (7.5 + 2.8 at the published angles)",
        format_fixed(r.best.score, 3) + (r.found_feasible ? "" : " (infeasible)") + " at α, β = " + angles,
        ratio(r.best.score, paper_score, 3),
        std::to_string(r.evaluations) + " ISRES evaluations, seed " + std::to_string(options_.seed) +
            "; w1 = w2 = 1; constraints ∗1–∗5; the published angles give S = " + format_fixed(published.score, 3) +
            " in our model (∗1–∗5 met: " + (published.feasible() ? "yes" : "no") + ")");
    if (!r.found_feasible) ++failures_;
  });
}

void Reproduction::flight_experiments() {
  FlightConditions conditions;
  conditions.seed = options_.seed;
  const std::string seed = std::to_string(options_.seed);
  group("circle tracking", "trady experiment circle --seed " + seed, [&] {
    double rmse[3] = {0.0, 0.0, 0.0};
    const std::pair<FlightBody, double> bodies[] = {{FlightBody::kFemaleUnit, paper::kCircleRmseFemale_m},
                                                    {FlightBody::kMaleUnit, paper::kCircleRmseMale_m},
                                                    {FlightBody::kAssembled, paper::kCircleRmseAssembled_m}};
    for (int i = 0; i < 3; ++i) {
      const FlightRunResult r = run_circle(bodies[i].first, conditions);
      if (r.status != RunStatus::kCompleted) ++failures_;
      rmse[i] = r.position_rmse_m;
      row("circle RMSE, " + std::string(to_string(bodies[i].first)) + " [cm]",
          format_fixed(100.0 * bodies[i].second, 2), format_fixed(100.0 * r.position_rmse_m, 2),
          ratio(r.position_rmse_m, bodies[i].second),
          "r 0.5 m at 1 m, 2 laps/min, 60 s, RMSE after 5 s; gusts and sensor noise (seed " + seed + ")");
    }
    const double paper_ratio =
        0.5 * (paper::kCircleRmseFemale_m + paper::kCircleRmseMale_m) / paper::kCircleRmseAssembled_m;
    const double ours_ratio = 0.5 * (rmse[0] + rmse[1]) / std::max(1e-12, rmse[2]);
    row("circle RMSE, mean unit / assembled", format_fixed(paper_ratio, 1) + "×", format_fixed(ours_ratio, 1) + "×",
        ratio(ours_ratio, paper_ratio), "the same runs");
  });
  const double step_rad = ExperimentCommandOptions{}.yaw_step_rad;
  group("yaw torque", "trady experiment yaw --seed " + seed, [&] {
    const FlightRunResult unit = run_yaw_step(FlightBody::kFemaleUnit, conditions, step_rad);
    const FlightRunResult pair = run_yaw_step(FlightBody::kAssembled, conditions, step_rad);
    if (unit.status != RunStatus::kCompleted || pair.status != RunStatus::kCompleted) ++failures_;
    const std::string note =
        "largest yaw torque delivered in a " + format_fixed(step_rad, 1) + " rad yaw step at hover, gusts and noise";
    row("yaw torque, unit [N·m]", format_fixed(paper::kYawTorqueUnit_nm, 2),
        format_fixed(unit.max_abs_yaw_torque_nm, 3), ratio(unit.max_abs_yaw_torque_nm, paper::kYawTorqueUnit_nm), note);
    row("yaw torque, assembled [N·m]", format_fixed(paper::kYawTorqueAssembled_nm, 2),
        format_fixed(pair.max_abs_yaw_torque_nm, 3), ratio(pair.max_abs_yaw_torque_nm, paper::kYawTorqueAssembled_nm),
        note);
    const double paper_ratio = paper::kYawTorqueAssembled_nm / paper::kYawTorqueUnit_nm;
    const double ours_ratio = pair.max_abs_yaw_torque_nm / std::max(1e-12, unit.max_abs_yaw_torque_nm);
    row("yaw torque, assembled / unit", format_fixed(paper_ratio, 1) + "× (\"about 9×\")",
        format_fixed(ours_ratio, 1) + "×", ratio(ours_ratio, paper_ratio), "the same runs");
  });
}

void Reproduction::transition(const fs::path& directory) {
  group("thrust transition ablation", "trady experiment transition", [&] {
    ScenarioOverrides overrides;
    overrides.seed = options_.seed;
    const MissionConfig base = load_mission_config("", overrides);
    const std::vector<TransitionAblationRun> runs = run_transition_ablation(base, true, err_);
    const std::string carry = std::string("carry-over ") + to_string(base.controllers.carry_over.rule) + ", W rate " +
                              format_fixed(base.controllers.transition.rate_per_cycle, 2) + " per 40 Hz cycle";
    for (const TransitionAblationRun& r : runs) {
      const std::optional<SwitchSummary> w = first_switch(r.summary, true);
      const bool as_flown = r.allocation == UnitZAllocation::kAsFlown;
      const std::string assumption =
          std::string(as_flown ? "Σλ_z = f_z (the makers' unit code before equation:lambda_z)" : "equation:lambda_z") +
          "; " + carry + "; the paper does not say which allocation its flights used";
      if (!w) {
        ++failures_;
        row("docking switch, " + r.title, "", "no docking switch (" + describe_outcome(r.summary) + ")", "",
            assumption);
        continue;
      }
      // The paper's figures: without W a jump of about +5 N, rotors beyond λ_max and a 0.39 m rise;
      // with W a 0.065 m rise. Which allocation its flights used is not stated (see docs/results.md).
      const std::string jump_paper =
          r.transition ? "none (W starts at S_unit)" : "≈ +" + format_fixed(paper::kJumpWithoutTransition_n, 0);
      const double paper_rise = r.transition ? paper::kRiseWithTransition_m : paper::kRiseWithoutTransition_m;
      row("Σλ jump at docking, " + r.title + " [N]", jump_paper,
          format_fixed(w->total_before_n, 2) + " → " + format_fixed(w->total_new_applied_n, 2) + " (" +
              (w->total_jump_n >= 0.0 ? "+" : "") + format_fixed(w->total_jump_n, 2) + ")",
          r.transition ? std::string("—") : difference(w->total_jump_n, paper::kJumpWithoutTransition_n, 2, "N"),
          assumption);
      row("peak desired rotor thrust, " + r.title + " [N]", r.transition ? "" : "beyond λ_max",
          format_fixed(w->peak_desired_thrust_n, 2) + " of λ_max " + format_fixed(r.summary.max_thrust_n, 1) + ", " +
              std::to_string(w->clipped_samples) + " clipped samples",
          "", "5 s after the switch");
      row("max rise after docking, " + r.title + " [m]", format_fixed(paper_rise, 3), format_fixed(w->max_rise_m, 3),
          ratio(w->max_rise_m, paper_rise), "5 s after the switch, the pair's CoG above its target");
    }
    if (!directory.empty()) {
      for (const TransitionAblationRun& r : runs) {
        std::ostringstream quiet_out;
        const fs::path d = directory / "transition" / r.key;
        fs::create_directories(d);
        write_mission_directory(d.string(), r.run, r.summary, options_.no_plots, quiet_out, err_);
      }
    }
  });
}

void Reproduction::campaigns(const fs::path& directory) {
  ScenarioOverrides overrides;
  const MissionConfig base = load_mission_config("", overrides);
  const std::string seed = std::to_string(options_.seed);
  const std::string jobs = std::to_string(options_.jobs);
  auto campaign = [&](long runs) {
    CampaignOptions o;
    o.runs = runs;
    o.seed = options_.seed;
    o.jobs = options_.jobs;
    CampaignResult result = run_campaign(base, o);
    if (!directory.empty()) {
      const fs::path d = directory / ("campaign_" + std::to_string(runs));
      fs::create_directories(d);
      write_runs_csv(result, d / kRunsCsvFile);
      write_report_json(make_report(result), d / kReportJsonFile);
    }
    return result;
  };
  group("assembly and disassembly, the paper's 15 trials", "trady verify --runs 15 --seed " + seed, [&] {
    const CampaignReport r = make_report(campaign(kPaperTrials));
    const std::string note = "15 runs with drawn gusts, noise, downwash and model errors (seed " + seed + ")";
    row("assembly success (15 trials)", fraction(kPaperAssemblySuccesses, kPaperTrials),
        fraction(r.assembly.successes, r.assembly.trials), fisher_cell(r.paper_assembly), note);
    row("disassembly success (of the captured)", fraction(kPaperDisassemblySuccesses, kPaperTrials),
        fraction(r.disassembly.successes, r.disassembly.trials), fisher_cell(r.paper_disassembly), note);
  });
  const long n = budget_.campaign_runs;
  group(
      "assembly and disassembly, a large campaign",
      "trady verify --runs " + std::to_string(n) + " --seed " + seed + " --jobs " + jobs, [&] {
        const CampaignResult result = campaign(n);
        const CampaignReport r = make_report(result);
        const std::string note = std::to_string(n) + " runs drawn as above";
        row("assembly success (" + std::to_string(n) + " runs)",
            fraction(kPaperAssemblySuccesses, kPaperTrials) + " = " +
                format_fixed(100.0 * kPaperAssemblySuccesses / kPaperTrials, 1) + " %",
            rate_cell(r.assembly), fisher_cell(r.paper_assembly), note);
        row("disassembly success (" + std::to_string(n) + " runs)",
            fraction(kPaperDisassemblySuccesses, kPaperTrials) + " = 100 %", rate_cell(r.disassembly),
            fisher_cell(r.paper_disassembly), note + "; of the captured runs");
        const DistributionSummary& t = r.docking_time_s;
        row("docking time [s]",
            format_fixed(kPaperDockingMin_s, 0) + "–" + format_fixed(kPaperDockingMax_s, 0) + " (range of the trials)",
            t.count ? format_fixed(t.min, 1) + "–" + format_fixed(t.max, 1) + ", median " + format_fixed(t.median, 1)
                    : std::string("no capture"),
            fraction(r.docking_within_paper_range, t.count) + " within the paper's range",
            "assemble command → capture, captured runs");
        long failed = 0, snags = 0;
        std::string causes;
        for (const FailureGroup& g : r.failures) {
          failed += g.count;
          if (g.cause == "snag") snags += g.count;
          causes += (causes.empty() ? "" : ", ") + g.phase + " " + g.cause + " " + std::to_string(g.count);
        }
        row("failures and their cause", "2 of 15, both the mechanism snagging on the airframe",
            std::to_string(failed) + " of " + std::to_string(r.runs) + (causes.empty() ? "" : " (" + causes + ")"),
            failed ? "snag share " + format_fixed(100.0 * static_cast<double>(snags) / static_cast<double>(failed), 1) +
                         " %"
                   : std::string("—"),
            "a snag: the probe reaches the drogue more than the capture radius off its axis");
      });
}

std::string table_markdown(const std::vector<Row>& rows) {
  std::ostringstream o;
  o << "| experiment | paper | trady | ratio or difference | assumptions |\n|---|---|---|---|---|\n";
  for (const Row& r : rows) {
    o << "| " << cell(r.quantity) << " | " << cell(r.paper) << " | " << cell(r.trady) << " | " << cell(r.comparison)
      << " | " << cell(r.assumptions) << " |\n";
  }
  return o.str();
}

std::string report_markdown(const Reproduction& rep, const ReproduceCommandOptions& options) {
  std::ostringstream o;
  o << "# The TRADY paper, reproduced\n\n"
    << "`trady reproduce" << (options.quick ? " --quick" : "") << " --seed " << options.seed
    << "`: every quantitative experiment of the paper in simulation, beside the paper's figure. "
    << "A ratio is trady / paper, a difference trady − paper. The table asserts nothing: where the "
    << "figures differ, docs/results.md says why.\n\n"
    << table_markdown(rep.rows()) << "\n## The commands behind the rows\n\n";
  for (const Group& g : rep.groups()) o << "- " << g.name << ": `" << g.command << "`\n";
  o << "\nThe transition runs are in `transition/` (each as `trady simulate --out`), the campaigns' runs and "
       "reports in `campaign_*/`.\n";
  return o.str();
}

nlohmann::json report_json(const Reproduction& rep, const ReproduceCommandOptions& options, double wall_s) {
  nlohmann::json j;
  j["command"] = "reproduce";
  j["quick"] = options.quick;
  j["seed"] = options.seed;
  j["campaign_runs"] = rep.budget().campaign_runs;
  j["isres_evaluations"] = rep.budget().isres_evaluations;
  j["rows"] = nlohmann::json::array();
  for (const Row& r : rep.rows()) {
    j["rows"].push_back({{"experiment", r.group},
                         {"quantity", r.quantity},
                         {"paper", r.paper},
                         {"trady", r.trady},
                         {"comparison", r.comparison},
                         {"assumptions", r.assumptions}});
  }
  j["experiments"] = nlohmann::json::array();
  for (const Group& g : rep.groups()) {
    j["experiments"].push_back({{"name", g.name}, {"command", g.command}, {"wall_time_s", g.wall_s}});
  }
  j["wall_time_s"] = wall_s;
  return j;
}

}  // namespace

ReproduceBudget ReproduceBudget::of(bool quick) {
  ReproduceBudget b;
  if (quick) {
    b.campaign_runs = 100;
  }
  return b;
}

CLI::App* add_reproduce_command(CLI::App& app, ReproduceCommandOptions& options) {
  CLI::App* sub = app.add_subcommand("reproduce", "every quantitative experiment of the TRADY paper, in one table");
  sub->add_option("--out", options.output_directory,
                  "write reproduce.md, reproduce.json, the transition runs and the campaigns here (replaced as a "
                  "whole)")
      ->type_name("DIR");
  sub->add_flag("--quick", options.quick, "a campaign of 100 runs instead of 1000 (the same table)");
  sub->add_option("--seed", options.seed, "seed of every randomised experiment")->capture_default_str();
  sub->add_option("--jobs", options.jobs, "campaign worker threads (0: one per hardware thread)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  sub->add_flag("--quiet", options.quiet, "no progress lines on stderr");
  sub->add_flag("--no-plots", options.no_plots, "with --out: do not run gnuplot for the transition runs");
  sub->footer(
      "Runs table:op_result and the ISRES optimum, circle tracking, the yaw step, the thrust-transition ablation,\n"
      "the paper's 15 trials and a large campaign. The full run takes a few minutes on 2 cores, --quick about\n"
      "a minute. Exit codes: 0 every experiment ran; 1 one did not reach its end (named in the table);\n"
      "2 a usage error or an unwritable output directory.");
  return sub;
}

int run_reproduce(const ReproduceCommandOptions& options, std::ostream& out, std::ostream& err) {
  const auto start = Clock::now();
  std::optional<StagedDirectory> staged;
  if (!options.output_directory.empty()) staged.emplace(options.output_directory);
  const fs::path dir = staged ? staged->path() : fs::path();

  Reproduction rep(options, err);
  rep.rotor_design();
  rep.flight_experiments();
  rep.transition(dir);
  rep.campaigns(dir);
  const double wall_s = std::chrono::duration<double>(Clock::now() - start).count();

  out << table_markdown(rep.rows()) << '\n';
  for (const Group& g : rep.groups())
    out << g.name << ": " << g.command << " (" << format_fixed(g.wall_s, 1) << " s)\n";
  out << "total " << format_fixed(wall_s, 1) << " s\n";
  if (staged) {
    write_file_atomically((dir / "reproduce.md").string(), report_markdown(rep, options));
    write_file_atomically((dir / "reproduce.json").string(), report_json(rep, options, wall_s).dump(2) + '\n');
    staged->commit();
    out << "wrote " << options.output_directory << "/reproduce.md\n";
  }
  return rep.failures() > 0 ? 1 : 0;
}

}  // namespace trady::cli
