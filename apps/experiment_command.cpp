#include "experiment_command.hpp"

#include <chrono>
#include <filesystem>
#include <functional>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <tuple>
#include <vector>

#include <nlohmann/json.hpp>

#include "mission_outputs.hpp"
#include "paper_figures.hpp"
#include "text_table.hpp"
#include "trady/automata/atomic_file.hpp"
#include "trady/robot/flight_experiments.hpp"
#include "trady/robot/mission_report.hpp"

namespace trady::cli {
namespace {

using Clock = std::chrono::steady_clock;

FlightConditions conditions_of(const ExperimentCommandOptions& o) {
  FlightConditions c;
  c.seed = o.seed;
  c.disturbances = !o.calm;
  return c;
}

nlohmann::json run_json(const FlightRunResult& r, double wall_s) {
  return {{"body", std::string(to_string(r.body))},
          {"status", std::string(to_string(r.status))},
          {"message", r.message},
          {"position_rmse_m", r.position_rmse_m},
          {"max_position_error_m", r.max_position_error_m},
          {"max_abs_yaw_torque_nm", r.max_abs_yaw_torque_nm},
          {"max_thrust_n", r.max_thrust_n},
          {"max_tilt_rad", r.max_tilt_rad},
          {"solver_steps", r.statistics.steps},
          {"wall_time_s", wall_s}};
}

constexpr double kPaperRiseWith_m = paper::kRiseWithTransition_m;
constexpr double kPaperRiseWithout_m = paper::kRiseWithoutTransition_m;
constexpr double kPaperJumpWithout_n = paper::kJumpWithoutTransition_n;

// The cells of the ablation, in order.
struct TransitionVariant {
  UnitZAllocation allocation;
  bool transition;
  const char* key;
  const char* title;
};

constexpr TransitionVariant kTransitionVariants[] = {
    {UnitZAllocation::kEquation, true, "equation_with_transition", "equation, with W"},
    {UnitZAllocation::kEquation, false, "equation_without_transition", "equation, without W"},
    {UnitZAllocation::kAsFlown, true, "as_flown_with_transition", "as flown, with W"},
    {UnitZAllocation::kAsFlown, false, "as_flown_without_transition", "as flown, without W"},
};

using TransitionRun = TransitionAblationRun;

nlohmann::json switch_json(const std::optional<SwitchSummary>& w, double max_thrust_n) {
  if (!w) return nullptr;
  return {{"time_s", w->time_s},
          {"total_before_n", w->total_before_n},
          {"total_new_raw_n", w->total_new_raw_n},
          {"total_new_applied_n", w->total_new_applied_n},
          {"total_jump_n", w->total_jump_n},
          {"max_rise_m", w->max_rise_m},
          {"altitude_excursion_m", w->altitude_excursion_m},
          {"altitude_excursion_before_m", w->altitude_excursion_before_m},
          {"peak_desired_thrust_n", w->peak_desired_thrust_n},
          {"max_thrust_n", max_thrust_n},
          {"exceeds_max_thrust", w->peak_desired_thrust_n > max_thrust_n},
          {"clipped_samples", w->clipped_samples}};
}

nlohmann::json comparison_json(const std::vector<TransitionRun>& runs) {
  const MissionSummary& first = runs.front().summary;
  nlohmann::json j;
  j["experiment"] = "transition";
  j["scenario"] = first.name;
  j["seed"] = first.seed;
  j["semantics"] = first.semantics;
  j["window_s"] = kSwitchWindow_s;
  for (const char* which : {"docking", "undocking"}) {
    nlohmann::json side;
    for (const TransitionRun& r : runs) {
      side[r.key] = switch_json(first_switch(r.summary, std::string(which) == "docking"), r.summary.max_thrust_n);
    }
    j[which] = side;
  }
  for (const TransitionRun& r : runs) {
    j["outcome"][r.key] = r.summary.outcome;
    nlohmann::json summary = mission_summary_json(r.run, r.summary);
    summary.erase("scenario_yaml");  // in each run's summary.json and scenario.yaml
    j["runs"][r.key] = summary;
  }
  j["variants"] = nlohmann::json::array();
  for (const TransitionRun& r : runs) {
    j["variants"].push_back({{"key", r.key}, {"z_allocation", to_string(r.allocation)}, {"transition", r.transition}});
  }
  j["paper"] = {
      {"with_transition", {{"max_rise_m", kPaperRiseWith_m}}},
      {"without_transition",
       {{"total_jump_n", kPaperJumpWithout_n}, {"exceeds_max_thrust", true}, {"max_rise_m", kPaperRiseWithout_m}}},
      {"disassembly", "safe either way"}};
  return j;
}

// One row of the comparison: a quantity of the switch, formatted, and the paper's figure for it.
struct ComparisonRow {
  std::string quantity;
  std::function<std::string(const SwitchSummary&, double max_thrust_n)> cell;
  std::string paper_docking;
  std::string paper_undocking;
};

std::vector<ComparisonRow> comparison_rows() {
  using W = const SwitchSummary&;
  const std::string rise_paper =
      "with ≈ " + format_fixed(kPaperRiseWith_m, 3) + ", without ≈ " + format_fixed(kPaperRiseWithout_m, 2);
  return {
      {"switch time [s]", [](W w, double) { return format_fixed(w.time_s, 2); }, "", ""},
      {"Σλ before → after [N]",
       [](W w, double) { return format_fixed(w.total_before_n, 2) + " → " + format_fixed(w.total_new_applied_n, 2); },
       "", ""},
      {"Σλ the new controller asked [N]", [](W w, double) { return format_fixed(w.total_new_raw_n, 2); }, "", ""},
      {"Σλ jump [N]", [](W w, double) { return (w.total_jump_n >= 0.0 ? "+" : "") + format_fixed(w.total_jump_n, 2); },
       "without: ≈ +" + format_fixed(kPaperJumpWithout_n, 0), ""},
      {"max rise [m]", [](W w, double) { return format_fixed(w.max_rise_m, 3); }, rise_paper, "safe either way"},
      {"altitude excursion after [m]", [](W w, double) { return format_fixed(w.altitude_excursion_m, 3); }, "", ""},
      {"altitude excursion before [m]", [](W w, double) { return format_fixed(w.altitude_excursion_before_m, 3); }, "",
       ""},
      {"peak desired rotor thrust [N]",
       [](W w, double max_thrust_n) {
         return format_fixed(w.peak_desired_thrust_n, 2) + " / " + format_fixed(max_thrust_n, 1) +
                (w.peak_desired_thrust_n > max_thrust_n ? " (over)" : "");
       },
       "without: beyond λ_max", ""},
      {"clipped samples", [](W w, double) { return std::to_string(w.clipped_samples); }, "", ""},
  };
}

void print_switch_comparison(std::ostream& out, const std::vector<TransitionRun>& runs, bool to_assembled) {
  const char* name = to_assembled ? "docking switch (unit → assembled)" : "undocking switch (assembled → unit)";
  bool any = false;
  for (const TransitionRun& r : runs) any = any || first_switch(r.summary, to_assembled).has_value();
  if (!any) {
    out << name << ": in neither run\n";
    return;
  }
  out << name << ", " << format_fixed(kSwitchWindow_s, 0) << " s window:\n";
  std::vector<std::string> header{"quantity"};
  std::vector<TextTable::Align> alignment{TextTable::Align::kLeft};
  for (const TransitionRun& r : runs) {
    header.emplace_back(r.title);
    alignment.push_back(TextTable::Align::kRight);
  }
  header.emplace_back("paper");
  TextTable table(header, alignment);
  for (const ComparisonRow& row : comparison_rows()) {
    std::vector<std::string> cells{row.quantity};
    for (const TransitionRun& r : runs) {
      const std::optional<SwitchSummary> w = first_switch(r.summary, to_assembled);
      cells.push_back(w ? row.cell(*w, r.summary.max_thrust_n) : std::string("— (no switch)"));
    }
    cells.push_back(to_assembled ? row.paper_docking : row.paper_undocking);
    table.add_row(cells);
  }
  table.print(out);
}

int report_failures(const std::vector<FlightRunResult>& runs, std::ostream& err) {
  int code = 0;
  for (const auto& r : runs) {
    if (r.status == RunStatus::kCompleted) continue;
    err << "trady: " << to_string(r.body) << " run ended with status " << to_string(r.status) << ": " << r.message
        << '\n';
    code = 1;
  }
  return code;
}

}  // namespace

std::optional<SwitchSummary> first_switch(const MissionSummary& s, bool to_assembled) {
  for (const SwitchSummary& w : s.switches) {
    if (w.to_assembled == to_assembled) return w;
  }
  return std::nullopt;
}

std::vector<TransitionAblationRun> run_transition_ablation(const MissionConfig& base, bool quiet, std::ostream& err) {
  std::vector<TransitionAblationRun> runs;
  for (const TransitionVariant& v : kTransitionVariants) {
    TransitionAblationRun r;
    r.allocation = v.allocation;
    r.transition = v.transition;
    r.key = v.key;
    r.title = v.title;
    MissionConfig c = base;
    c.controllers.unit.z_allocation = v.allocation;
    c.controllers.transition.enabled = v.transition;
    r.run = run_mission_with_progress(c, quiet, err, "(" + r.title + ") ");
    r.summary = summarize(r.run);
    runs.push_back(std::move(r));
  }
  return runs;
}

ExperimentCommand add_experiment_command(CLI::App& app, ExperimentCommandOptions& options) {
  CLI::App* experiment = app.add_subcommand("experiment", "closed-loop flight experiments of the TRADY paper");
  experiment->require_subcommand(1);
  ExperimentCommand command;
  command.circle = experiment->add_subcommand(
      "circle", "track a circle (r 0.5 m, 1 m altitude, two laps a minute): unit vs assembled RMSE");
  command.yaw = experiment->add_subcommand("yaw", "yaw step at hover: largest yaw torque, unit vs assembled");
  for (CLI::App* sub : {command.circle, command.yaw}) {
    sub->add_option("--seed", options.seed, "seed of the gust and sensor-noise streams")->capture_default_str();
    sub->add_flag("--calm", options.calm, "turn gusts and sensor noise off");
    sub->add_flag("--json", options.json, "print JSON instead of a table");
  }
  command.circle->add_option("--duration", options.duration_s, "simulated time [s]")
      ->check(CLI::Range(10.0, 3600.0))
      ->capture_default_str();
  command.yaw->add_option("--step", options.yaw_step_rad, "yaw step [rad]")
      ->check(CLI::Range(0.05, 3.0))
      ->capture_default_str();

  command.transition = experiment->add_subcommand(
      "transition",
      "the mission with both unit z allocations, each with and without the thrust transition: the switches side by "
      "side with the paper");
  CLI::App* t = command.transition;
  t->add_option("SCENARIO", options.scenario_path, "scenario file (default: the embedded default scenario)")
      ->type_name("");
  t->add_option("--out", options.output_directory,
                "write one directory per run (equation_with_transition/, …, each as `simulate --out`) and "
                "comparison.json here")
      ->type_name("DIR");
  add_override_options(t, options.mission, false);
  t->add_flag("--json", options.json, "print the comparison as JSON instead of tables");
  t->add_flag("--quiet", options.quiet, "no progress lines on stderr");
  t->add_flag("--no-plots", options.no_plots, "with --out: do not run gnuplot");
  t->footer(
      "The four runs use the same scenario and seed; only controllers.unit.z_allocation (equation: equation:lambda_z;\n"
      "as_flown: the sum of the thrust magnitudes equals the collective force, as the makers' code did before\n"
      "equation:lambda_z) and controllers.transition.enabled differ. The carry-over rule and W's rate are the\n"
      "scenario's (scenarios/paper_as_flown.yaml selects the makers' choices).\n"
      "Exit codes: 0 every run ended complete or in Abort (a safe, deliberate end); 4 a run is incomplete or\n"
      "the simulator failed; 2 a usage error, a bad scenario or an unwritable output directory.");
  return command;
}

int run_experiment_circle(const ExperimentCommandOptions& options, std::ostream& out, std::ostream& err) {
  const FlightConditions conditions = conditions_of(options);
  CircleOptions circle;
  circle.duration_s = options.duration_s;
  struct Row {
    FlightRunResult result;
    double wall_s;
    double paper_m;
  };
  std::vector<Row> rows;
  for (auto [body, paper_m] : {std::pair{FlightBody::kFemaleUnit, paper::kCircleRmseFemale_m},
                               std::pair{FlightBody::kMaleUnit, paper::kCircleRmseMale_m},
                               std::pair{FlightBody::kAssembled, paper::kCircleRmseAssembled_m}}) {
    const auto start = Clock::now();
    FlightRunResult r = run_circle(body, conditions, circle);
    rows.push_back({std::move(r), std::chrono::duration<double>(Clock::now() - start).count(), paper_m});
  }
  std::vector<FlightRunResult> results;
  for (const auto& row : rows) results.push_back(row.result);

  if (options.json) {
    nlohmann::json j;
    j["experiment"] = "circle";
    j["seed"] = options.seed;
    j["disturbances"] = !options.calm;
    j["duration_s"] = options.duration_s;
    j["runs"] = nlohmann::json::array();
    for (const auto& row : rows) j["runs"].push_back(run_json(row.result, row.wall_s));
    out << j.dump(2) << '\n';
    return report_failures(results, err);
  }
  out << "circle: radius " << format_fixed(circle.radius_m, 2) << " m at " << format_fixed(circle.altitude_m, 1)
      << " m, " << format_fixed(circle.laps_per_minute, 0) << " laps/min, " << format_fixed(options.duration_s, 0)
      << " s, RMSE over [" << format_fixed(circle.settle_s, 0) << ", " << format_fixed(options.duration_s, 0)
      << "] s; disturbances " << (options.calm ? "off" : "on") << ", seed " << options.seed << "\n\n";
  TextTable table({"body", "status", "RMSE [cm]", "paper [cm]", "max error [cm]", "max tilt [rad]", "max thrust [N]",
                   "solver steps", "wall [s]"},
                  {TextTable::Align::kLeft, TextTable::Align::kLeft, TextTable::Align::kRight, TextTable::Align::kRight,
                   TextTable::Align::kRight, TextTable::Align::kRight, TextTable::Align::kRight,
                   TextTable::Align::kRight, TextTable::Align::kRight});
  for (const auto& row : rows) {
    const auto& r = row.result;
    table.add_row({std::string(to_string(r.body)), std::string(to_string(r.status)),
                   format_fixed(100.0 * r.position_rmse_m, 2), format_fixed(100.0 * row.paper_m, 2),
                   format_fixed(100.0 * r.max_position_error_m, 2), format_fixed(r.max_tilt_rad, 3),
                   format_fixed(r.max_thrust_n, 2), std::to_string(r.statistics.steps), format_fixed(row.wall_s, 2)});
  }
  table.print(out);
  return report_failures(results, err);
}

int run_experiment_yaw(const ExperimentCommandOptions& options, std::ostream& out, std::ostream& err) {
  const FlightConditions conditions = conditions_of(options);
  std::vector<FlightRunResult> results;
  std::vector<double> walls;
  for (FlightBody body : {FlightBody::kFemaleUnit, FlightBody::kAssembled}) {
    const auto start = Clock::now();
    results.push_back(run_yaw_step(body, conditions, options.yaw_step_rad));
    walls.push_back(std::chrono::duration<double>(Clock::now() - start).count());
  }
  const double ratio = results[1].max_abs_yaw_torque_nm / std::max(1e-12, results[0].max_abs_yaw_torque_nm);
  if (options.json) {
    nlohmann::json j;
    j["experiment"] = "yaw";
    j["yaw_step_rad"] = options.yaw_step_rad;
    j["disturbances"] = !options.calm;
    j["runs"] = {run_json(results[0], walls[0]), run_json(results[1], walls[1])};
    j["assembled_to_unit_ratio"] = ratio;
    out << j.dump(2) << '\n';
    return report_failures(results, err);
  }
  out << "yaw step of " << format_fixed(options.yaw_step_rad, 2) << " rad at hover; disturbances "
      << (options.calm ? "off" : "on") << "\n\n";
  TextTable table({"body", "status", "max |yaw torque| [N·m]", "paper [N·m]", "max thrust [N]", "wall [s]"},
                  {TextTable::Align::kLeft, TextTable::Align::kLeft, TextTable::Align::kRight, TextTable::Align::kRight,
                   TextTable::Align::kRight, TextTable::Align::kRight});
  const double paper_nm[] = {paper::kYawTorqueUnit_nm, paper::kYawTorqueAssembled_nm};
  for (std::size_t i = 0; i < results.size(); ++i) {
    const auto& r = results[i];
    table.add_row({i == 0 ? "unit" : "assembled", std::string(to_string(r.status)),
                   format_fixed(r.max_abs_yaw_torque_nm, 3), format_fixed(paper_nm[i], 2),
                   format_fixed(r.max_thrust_n, 2), format_fixed(walls[i], 2)});
  }
  table.print(out);
  out << "\nassembled / unit: " << format_fixed(ratio, 1) << "× (paper ≈ 9×)\n";
  return report_failures(results, err);
}

int run_experiment_transition(const ExperimentCommandOptions& options, std::ostream& out, std::ostream& err) {
  namespace fs = std::filesystem;
  const MissionConfig base = load_mission_config(options.scenario_path, options.mission);
  // --out is replaced as a whole at the end (StagedDirectory): no file of an earlier run survives.
  std::optional<StagedDirectory> staged;
  if (!options.output_directory.empty()) staged.emplace(options.output_directory);
  const std::vector<TransitionRun> runs = run_transition_ablation(base, options.quiet, err);

  const nlohmann::json comparison = comparison_json(runs);
  if (options.json) {
    out << comparison.dump(2) << '\n';
  } else {
    const MissionSummary& s = runs.front().summary;
    const MissionConfig& c = runs.front().run.config;
    out << "thrust transition (equation:trans_lambda) on and off, for both unit z allocations: mission '" << s.name
        << "' (" << (options.scenario_path.empty() ? std::string("embedded default scenario") : options.scenario_path)
        << "), seed " << s.seed << ", " << s.semantics << " guards, carry-over rule "
        << to_string(c.controllers.carry_over.rule) << ", W rate "
        << format_fixed(c.controllers.transition.rate_per_cycle, 3) << " per "
        << format_fixed(1000.0 * c.controllers.transition_cycle_s, 0) << " ms cycle\n\n";
    print_switch_comparison(out, runs, true);
    out << '\n';
    print_switch_comparison(out, runs, false);
    out << '\n';
    TextTable outcomes({"run", "outcome", "docking [s]", "retries", "simulated [s]", "wall [s]"},
                       {TextTable::Align::kLeft, TextTable::Align::kLeft, TextTable::Align::kRight,
                        TextTable::Align::kRight, TextTable::Align::kRight, TextTable::Align::kRight});
    for (const TransitionRun& r : runs) {
      const MissionSummary& m = r.summary;
      outcomes.add_row({r.title, describe_outcome(m),
                        m.docking_duration_s ? format_fixed(*m.docking_duration_s, 2) : std::string("—"),
                        std::to_string(m.alignment_retries + m.docking_retries), format_fixed(m.simulated_s, 1),
                        format_fixed(m.wall_time_s, 2)});
    }
    outcomes.print(out);
    out << "\npaper: with the transition the robot rose about " << format_fixed(kPaperRiseWith_m, 3)
        << " m; without it the total thrust jumped by about +" << format_fixed(kPaperJumpWithout_n, 0)
        << " N, rotors were asked beyond their limit and it rose about " << format_fixed(kPaperRiseWithout_m, 2)
        << " m; disassembly was safe either way.\n";
  }

  if (staged) {
    std::ostream& log = options.json ? err : out;
    log << '\n';
    const fs::path target(options.output_directory);
    for (const TransitionRun& r : runs) {
      const fs::path d = staged->path() / r.key;
      fs::create_directories(d);
      write_mission_directory(d.string(), r.run, r.summary, options.no_plots, log, err, (target / r.key).string());
    }
    write_file_atomically((staged->path() / "comparison.json").string(), comparison.dump(2) + '\n');
    staged->commit();
    log << "wrote " << (target / "comparison.json").string() << '\n';
  }

  int code = 0;
  for (const TransitionRun& r : runs) {
    if (mission_exit_code(r.summary) == kExitIncomplete) {
      err << "trady: run " << r.title << " is " << describe_outcome(r.summary) << '\n';
      code = kExitIncomplete;
    }
  }
  return code;
}

}  // namespace trady::cli
