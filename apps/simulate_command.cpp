#include "simulate_command.hpp"

#include <optional>

#include "deploy_command.hpp"
#include "interrupts.hpp"
#include "model_commands.hpp"
#include "trady/automata/atomic_file.hpp"

#include <unistd.h>

#include <cmath>
#include <iostream>
#include <map>
#include <ostream>
#include <stdexcept>
#include <vector>

#include "mission_outputs.hpp"
#include "mission_plots.hpp"
#include "run_warnings.hpp"
#include "text_table.hpp"
#include "trady/scenarios/scenario.hpp"

namespace trady::cli {
namespace {

using Align = TextTable::Align;

constexpr double kLogProgressPeriod_s = 10.0;  // progress when stderr is not a terminal

std::string signed_fixed(double value, int digits) { return (value >= 0.0 ? "+" : "") + format_fixed(value, digits); }

std::string switch_direction(const SwitchSummary& w) {
  return w.to_assembled ? "unit → assembled" : "assembled → unit";
}

void print_visits(std::ostream& out, const MissionSummary& s) {
  TextTable table({"#", "location", "enter [s]", "leave [s]", "stay [s]", "left by"},
                  {Align::kRight, Align::kLeft, Align::kRight, Align::kRight, Align::kRight, Align::kLeft});
  for (std::size_t i = 0; i < s.visits.size(); ++i) {
    const LocationVisit& v = s.visits[i];
    table.add_row({std::to_string(i + 1), v.location, format_fixed(v.enter_s, 3), format_fixed(v.leave_s, 3),
                   format_fixed(v.leave_s - v.enter_s, 3), v.left_by.empty() ? "(end of run)" : v.left_by});
  }
  table.print(out);
}

void print_switches(std::ostream& out, const MissionSummary& s) {
  if (s.switches.empty()) {
    out << "controller switches: none\n";
    return;
  }
  out << "controller switches (excursions of the mean altitude over " << format_fixed(kSwitchWindow_s, 0)
      << " s after vs before):\n";
  TextTable table({"time [s]", "switch", "Σλ before → after [N]", "jump [N]", "max rise [m]", "excursion after [m]",
                   "before [m]", "peak desired / λ_max [N]", "clipped"},
                  {Align::kRight, Align::kLeft, Align::kRight, Align::kRight, Align::kRight, Align::kRight,
                   Align::kRight, Align::kRight, Align::kRight});
  for (const SwitchSummary& w : s.switches) {
    table.add_row({format_fixed(w.time_s, 3), switch_direction(w),
                   format_fixed(w.total_before_n, 2) + " → " + format_fixed(w.total_new_applied_n, 2),
                   signed_fixed(w.total_jump_n, 2), format_fixed(w.max_rise_m, 3),
                   format_fixed(w.altitude_excursion_m, 3), format_fixed(w.altitude_excursion_before_m, 3),
                   format_fixed(w.peak_desired_thrust_n, 2) + " / " + format_fixed(s.max_thrust_n, 2) +
                       (w.peak_desired_thrust_n > s.max_thrust_n ? " (over)" : ""),
                   std::to_string(w.clipped_samples)});
  }
  table.print(out);
}

void print_solver(std::ostream& out, const SolverStatistics& st) {
  out << "solver: " << st.steps << " steps, " << st.rhs_evaluations << " rhs and " << st.root_evaluations
      << " root evaluations, " << st.jacobian_evaluations << " jacobians, " << st.error_test_failures
      << " error-test and " << st.nonlinear_convergence_failures << " convergence failures\n"
      << "        " << st.jumps << " jumps, " << st.time_events << " time events, " << st.reinitializations
      << " reinitializations, " << st.solver_rebuilds << " solver rebuilds, " << st.nondeterministic_choices
      << " nondeterministic choices\n";
}

std::map<std::string, GuardSemantics> semantics_names() {
  return {{"continuous", GuardSemantics::kContinuous}, {"sampled", GuardSemantics::kSampled}};
}

}  // namespace

void add_override_options(CLI::App* sub, ScenarioOverrides& overrides, bool with_transition_flag) {
  sub->add_option_function<std::uint64_t>(
         "--seed", [&overrides](const std::uint64_t& seed) { overrides.seed = seed; },
         "Seed of the gust and sensor-noise streams (default: the scenario's)")
      ->type_name("N");
  if (with_transition_flag) {
    sub->add_flag("--no-transition", overrides.no_transition,
                  "Switch controllers without the thrust transition (controllers.transition.enabled: false)");
  }
  sub->add_option_function<std::string>(
         "--semantics", [&overrides](const std::string& name) { overrides.semantics = semantics_names().at(name); },
         "Guard semantics: continuous (rootfinding) or sampled (checked at the 40 Hz ticks)")
      ->check(CLI::IsMember({"continuous", "sampled"}))
      ->type_name("MODE");
  std::vector<std::string> integrators;
  for (Integrator i : kIntegrators) integrators.emplace_back(to_string(i));
  sub->add_option_function<std::string>(
         "--integrator", [&overrides](const std::string& name) { overrides.integrator = parse_integrator(name); },
         "Integrator of the continuous phases (solver.method): CVODE's bdf, adams, adams_fixed_point, or "
         "ARKODE's explicit Runge-Kutta erk_bogacki_shampine, erk_dormand_prince, erk_verner")
      ->check(CLI::IsMember(integrators))
      ->type_name("NAME");
  sub->add_option_function<double>(
         "--end-time", [&overrides](const double& t) { overrides.end_time_s = t; },
         "End time of the simulation [s] (default: the scenario's)")
      ->type_name("S");
}

MissionConfig load_mission_config(const std::string& path, const ScenarioOverrides& overrides) {
  MissionConfig config = path.empty() ? default_scenario() : load_scenario(path);
  if (overrides.seed) config.seed = *overrides.seed;
  if (overrides.no_transition) config.controllers.transition.enabled = false;
  if (overrides.semantics) config.semantics = *overrides.semantics;
  if (overrides.integrator) config.integrator = *overrides.integrator;
  if (overrides.end_time_s) config.end_time_s = *overrides.end_time_s;
  try {
    config.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("after the command-line overrides: ") + e.what());
  }
  return config;
}

MissionRun run_mission_with_progress(const MissionConfig& config, bool quiet, std::ostream& err,
                                     const std::string& prefix, std::function<bool()> stop_requested) {
  if (quiet) return run_mission(config, {}, std::move(stop_requested));
  const bool terminal = &err == &std::cerr && ::isatty(STDERR_FILENO) == 1;
  std::string last_location;
  double next_log_s = 0.0;
  bool open_line = false;  // a terminal line waiting to be overwritten
  auto line = [&](double t, const std::string& location) {
    return prefix + "[" + std::string(t < 100.0 ? " " : "") + std::string(t < 10.0 ? " " : "") + format_fixed(t, 1) +
           " s] " + location;
  };
  auto progress = [&](double t, const std::string& location) {
    if (terminal) {
      // One line per location, its time updated in place.
      if (open_line && location != last_location) err << '\n';
      err << '\r' << line(t, location) << "\x1b[K" << std::flush;
      open_line = true;
    } else if (t + 1e-9 >= next_log_s) {
      err << line(t, location) << '\n' << std::flush;
      next_log_s = (std::floor(t / kLogProgressPeriod_s) + 1.0) * kLogProgressPeriod_s;
    }
    last_location = location;
  };
  MissionRun run = run_mission(config, progress, std::move(stop_requested));
  if (open_line) err << '\n' << std::flush;
  return run;
}

int mission_exit_code(const MissionSummary& summary) {
  if (summary.outcome == "complete") return 0;
  if (summary.outcome == "abort" || summary.outcome == "abort_docked") return kExitAbort;
  return kExitIncomplete;
}

std::string describe_outcome(const MissionSummary& s) {
  if (s.outcome == "complete") return "complete";
  if (s.outcome == "abort" || s.outcome == "abort_docked") {
    return s.outcome + " (cause: " + (s.abort_cause.empty() ? std::string("unknown") : s.abort_cause) + ")";
  }
  std::string text = s.outcome;
  const std::string last = s.visits.empty() ? std::string("?") : s.visits.back().location;
  if (s.status == RunStatus::kCompleted) {
    text += " (end time reached in " + last + ")";
  } else {
    text += " (simulator status " + std::string(to_string(s.status)) + " in " + last +
            (s.message.empty() ? std::string() : ": " + s.message) + ")";
  }
  return text;
}

void print_mission_report(std::ostream& out, const MissionRun& run, const MissionSummary& s,
                          const std::string& source) {
  const MissionConfig& c = run.config;
  out << "mission '" << s.name << "' (" << (source.empty() ? std::string("embedded default scenario") : source)
      << "): seed " << s.seed << ", " << s.semantics << " guards, thrust transition "
      << (c.controllers.transition.enabled ? "on" : "off") << ", end time " << format_fixed(c.end_time_s, 1)
      << " s\n\n";
  out << "location sequence:\n";
  print_visits(out, s);
  out << "\noutcome: " << describe_outcome(s) << '\n';
  if (s.docking_duration_s) {
    out << "docking: " << format_fixed(*s.docking_duration_s, 2) << " s from the assemble command to capture";
    if (s.capture_time_s) out << " (captured at " << format_fixed(*s.capture_time_s, 2) << " s";
    if (s.release_time_s) out << ", released at " << format_fixed(*s.release_time_s, 2) << " s";
    if (s.capture_time_s) out << ")";
    out << '\n';
  } else {
    out << "docking: no capture\n";
  }
  out << "retries: " << s.alignment_retries << " alignment (approach → standby, ¬#1), " << s.docking_retries
      << " docking (docking → approach, ¬#2)\n\n";
  print_switches(out, s);
  out << "\nrotor thrust: peak desired " << format_fixed(s.peak_desired_thrust_n, 2) << " N at "
      << format_fixed(s.peak_desired_time_s, 2) << " s (λ_max " << format_fixed(s.max_thrust_n, 2) << " N"
      << (s.peak_desired_thrust_n > s.max_thrust_n ? ", exceeded" : "") << "); " << s.saturated_ticks << " of "
      << s.control_ticks << " control ticks saturated\n";
  print_solver(out, s.statistics);
  out << "time: " << format_fixed(s.simulated_s, 2) << " s simulated in " << format_fixed(s.wall_time_s, 2)
      << " s wall (" << format_fixed(s.real_time_factor, 1) << "× real time)\n";
}

void write_mission_directory(const std::string& directory, const MissionRun& run, const MissionSummary& summary,
                             bool no_plots, std::ostream& out, std::ostream& err, const std::string& shown) {
  const MissionTable table = mission_table(run);
  const std::vector<std::string> files = write_mission_outputs(directory, run, summary, table);
  out << "wrote " << kEventsFile << ", " << kTraceFile << ", " << kSummaryFile << " and " << kScenarioFile << " to "
      << (shown.empty() ? directory : shown) << '\n';
  if (no_plots) return;
  const PlotOutcome plots = render_mission_plots(directory, table, summary);
  if (!plots.warning.empty()) err << "trady: warning: " << plots.warning << '\n';
  if (plots.rendered)
    out << "wrote plots (thrusts, altitude, paths_top, paths_side, robustness; png and svg) and plots.gp\n";
}

CLI::App* add_simulate_command(CLI::App& app, SimulateCommandOptions& options) {
  CLI::App* sub = app.add_subcommand("simulate", "Simulate one assembly/disassembly mission of the TRADY pair");
  sub->add_option("SCENARIO", options.scenario_path,
                  "Scenario file (YAML; see `trady scenario show`), or a model (" + join(command_models().names()) +
                      "); default: the embedded default scenario")
      ->type_name("");
  CLI::Option_group* model = sub->add_option_group("model", "One run of a model (with MODEL)");
  model->add_option("--spec", options.specs, "An STL formula to evaluate on the run (repeatable)")
      ->type_name("FORMULA");
  model->add_option("--spec-file", options.spec_file, "A file of STL formulas, one per line")->type_name("FILE");
  model->add_option("--run", options.run_path, "A run file (parameters and inputs) written by verify or falsify")
      ->type_name("FILE");
  model->add_option("--param", options.params, "A parameter's value, NAME=VALUE (repeatable)")->type_name("NAME=VALUE");
  sub->add_option("--out", options.output_directory,
                  "Write events.csv, trace.csv, summary.json, scenario.yaml and the plots into this directory "
                  "(created if missing)")
      ->type_name("DIR");
  add_override_options(sub, options.overrides, true);
  sub->add_flag("--quiet", options.quiet, "No progress lines on stderr");
  sub->add_flag("--no-plots", options.no_plots, "With --out: do not run gnuplot");
  sub->footer(
      "Exit codes: 0 the mission completed; 3 it ended in Abort (a hazard or timeout led the FSM to its safe\n"
      "end: a deliberate outcome, not a crash); 4 it is incomplete (end time reached elsewhere, or the simulator\n"
      "failed); 2 a usage error, a bad scenario or an unwritable output directory.\n"
      "Outputs are written whatever the outcome; `trady simulate DIR/scenario.yaml` replays a run.");
  return sub;
}

int run_simulate_command(const SimulateCommandOptions& options, std::ostream& out, std::ostream& err) {
  if (const Model* model = model_named(options.scenario_path)) {
    ModelCommandOptions m;
    m.specs = options.specs;
    m.spec_file = options.spec_file;
    m.run_path = options.run_path;
    m.params = options.params;
    m.output_directory = options.output_directory;
    m.end_time_s = options.overrides.end_time_s;
    return run_model_simulate(*model, m, out, err);
  }
  if (!options.specs.empty() || !options.spec_file.empty() || !options.run_path.empty() || !options.params.empty()) {
    throw std::invalid_argument("--spec, --spec-file, --run and --param apply to a model (" +
                                join(command_models().names()) + "), not to a mission scenario");
  }
  const MissionConfig config = load_mission_config(options.scenario_path, options.overrides);
  // The run's files are written beside --out and replace it as a whole at the end (no file of an
  // earlier run stays beside them; a second writer is refused).
  std::optional<StagedDirectory> staged;
  if (!options.output_directory.empty()) staged.emplace(options.output_directory);

  const InterruptRequests interrupts;  // Ctrl-C stops the run; what it simulated is reported and written
  const MissionRun run =
      run_mission_with_progress(config, options.quiet, err, "", [] { return InterruptRequests::requested(); });
  const MissionSummary summary = summarize(run);
  print_mission_report(out, run, summary, options.scenario_path);
  print_warnings(err, run.result.warnings);
  if (staged) {
    out << '\n';
    write_mission_directory(staged->path().string(), run, summary, options.no_plots, out, err,
                            options.output_directory);
    staged->commit();
  }
  if (run.result.status == RunStatus::kInterrupted) {
    err << "trady: interrupted: " << run.result.message << "; the report"
        << (staged ? " and the outputs (status interrupted)" : "") << " hold the run up to then\n";
    return kExitInterrupted;
  }
  const int code = mission_exit_code(summary);
  if (code != 0) err << "trady: mission " << describe_outcome(summary) << '\n';
  return code;
}

}  // namespace trady::cli
