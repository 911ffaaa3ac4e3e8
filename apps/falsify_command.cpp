#include "falsify_command.hpp"

#include <algorithm>
#include <cctype>
#include <optional>

#include "model_commands.hpp"
#include "trady/automata/atomic_file.hpp"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "campaign_plots.hpp"
#include "mission_outputs.hpp"
#include "simulate_command.hpp"
#include "text_table.hpp"
#include "trady/scenarios/scenario.hpp"
#include "trady/verification/falsification.hpp"

namespace trady::cli {
namespace {

namespace fs = std::filesystem;

constexpr const char* kWorstCaseFile = "worst_case.yaml";
constexpr const char* kEvaluationsFile = "evaluations.csv";

UniformRange scale_range(const std::vector<double>& values, const std::string& option) {
  if (values.size() != 2 || !(values[0] >= 0.0 && values[0] <= values[1])) {
    std::ostringstream got;
    for (std::size_t i = 0; i < values.size(); ++i) got << (i ? " " : "") << values[i];
    throw std::invalid_argument(option + " takes two factors LO HI with 0 ≤ LO ≤ HI (got " + got.str() + "); e.g. " +
                                option + " 0.5 1.5, or 1 1 to keep the scenario's value");
  }
  return {values[0], values[1]};
}

std::string range_text(const UniformRange& r) {
  return "[" + format_fixed(r.lo, 2) + ", " + format_fixed(r.hi, 2) + "]";
}

std::string evaluations_csv(const FalsificationResult& r) {
  std::ostringstream o;
  o << "evaluation,phase,robustness\n";
  for (std::size_t i = 0; i < r.history.size(); ++i) {
    const bool global = static_cast<int>(i) < r.global_evaluations;
    char value[64];
    std::snprintf(value, sizeof value, "%.17g", r.history[i]);
    const char* phase = global ? "global" : r.global_evaluations > 0 ? "polish" : "local";
    o << i + 1 << ',' << phase << ',' << value << '\n';
  }
  return o.str();
}

}  // namespace

CLI::App* add_falsify_command(CLI::App& app, FalsifyCommandOptions& options) {
  CLI::App* sub = app.add_subcommand(
      "falsify", "Search disturbances and model errors for the worst case of a specification of the mission");
  sub->add_option("SCENARIO", options.scenario_path,
                  "Scenario file (YAML), or a model (" + join(command_models().names()) +
                      "); default: the embedded default scenario")
      ->type_name("");
  sub->add_option("--spec", options.spec,
                  "The mission: altitude (|z error| ≤ limit within 5 s after each switch) or no_snag (the probe meets "
                  "the drogue within its capture radius); a model: an STL formula")
      ->capture_default_str();
  sub->add_option("--plan", options.plan_path, "A model: what is searched (YAML); default: every parameter's range")
      ->type_name("FILE");
  sub->add_option("--minimise", options.minimise,
                  "A model: after a counterexample, the smallest value of this dimension (e.g. input[0].impulse_ns) "
                  "that still violates the spec, by bisection")
      ->type_name("DIM");
  sub->add_option_function<double>(
         "--end-time", [&options](const double& t) { options.end_time_s = t; },
         "A model: the end time of every run [s] (default: the model's)")
      ->type_name("S");
  sub->add_option("--limit", options.limit_m, "altitude: the allowed excursion [m]")->capture_default_str();
  sub->add_option("--method", options.method,
                  "local: COBYLA from --restarts starting points; global: NLopt's CRS2 (controlled random search) "
                  "over --global-share of the evaluations, then COBYLA from its best point")
      ->capture_default_str();
  sub->add_option("--evaluations", options.evaluations, "Mission runs in all (about 0.3 s each)")
      ->capture_default_str();
  sub->add_option("--restarts", options.restarts, "local: searches the budget is split over")->capture_default_str();
  sub->add_option("--global-share", options.global_share,
                  "global: share of the evaluations for the global search (at least 10 when the budget allows)")
      ->capture_default_str();
  sub->add_option("--gust-scale", options.gust_scale, "Factors LO HI on the scenario's gust σ searched over")
      ->expected(2)
      ->capture_default_str()
      ->type_name("LO HI");
  sub->add_option("--downwash-scale", options.downwash_scale,
                  "Factors LO HI on the scenario's downwash gain searched over")
      ->expected(2)
      ->capture_default_str()
      ->type_name("LO HI");
  sub->add_option("--seed", options.seed, "Seed of the starting points (local) or of NLopt's generator (global)")
      ->capture_default_str();
  sub->add_option("--out", options.output_directory,
                  "Write worst_case.yaml (replay: trady simulate FILE), its trace (worst_case_trace.csv) and plot, "
                  "and evaluations.csv here")
      ->type_name("DIR");
  sub->add_flag("--no-plots", options.no_plots, "With --out: do not run gnuplot (the tables are still written)");
  sub->footer(
      "Searched: a lateral push on the male (time, direction, magnitude ≤ 3 N for 0.3 s), the male's start offset\n"
      "(±5 cm in y and z), each unit's mass scale (±0.05), the gust level and the downwash strength (factors on\n"
      "the scenario's). The worst case is replayed and must give the robustness found.\n"
      "Exit codes: 0 no violation found; 1 a violation found (worst case printed and written); 2 a usage error or\n"
      "a bad scenario.");
  return sub;
}

int run_falsify_command(const FalsifyCommandOptions& options, std::ostream& out) {
  return run_falsify_command(options, out, std::cerr);
}

int run_falsify_command(const FalsifyCommandOptions& options, std::ostream& out, std::ostream& err) {
  // A formula instead of the mission's named specs: the mission as a model around the scenario.
  // (A bare word is a named spec, so that a misspelt one is reported as such.)
  const bool formula = std::any_of(options.spec.begin(), options.spec.end(),
                                   [](char c) { return std::isalnum(static_cast<unsigned char>(c)) == 0 && c != '_'; });
  std::optional<Model> scenario;
  if (formula && model_named(options.scenario_path) == nullptr) scenario = scenario_model(options.scenario_path);
  if (const Model* model = scenario ? &*scenario : model_named(options.scenario_path)) {
    ModelCommandOptions m;
    m.specs = {options.spec};
    m.plan_path = options.plan_path;
    m.output_directory = options.output_directory;
    m.end_time_s = options.end_time_s;
    m.evaluations = options.evaluations;
    m.global_share = options.global_share;
    m.seed = options.seed;
    m.minimise = options.minimise;
    return run_model_falsify(*model, m, out, err);
  }
  const MissionConfig base = load_mission_config(options.scenario_path, ScenarioOverrides{});
  FalsificationOptions f;
  f.spec = falsification_spec_from_string(options.spec);
  f.method = falsification_method_from_string(options.method);
  f.altitude_limit_m = options.limit_m;
  f.evaluations = options.evaluations;
  f.restarts = options.restarts;
  f.global_share = options.global_share;
  f.seed = options.seed;
  f.space.gust_sigma_scale = scale_range(options.gust_scale, "--gust-scale");
  f.space.interaction_gain_scale = scale_range(options.downwash_scale, "--downwash-scale");
  std::optional<StagedDirectory> staged;  // the outputs replace --out as a whole at the end
  if (!options.output_directory.empty()) staged.emplace(options.output_directory);
  const FalsificationResult r = falsify(base, f);

  // The worst case, replayed: the run the written scenario gives.
  const MissionRun replay = run_mission(r.worst_case);
  const double replayed = specification_robustness(f.spec, replay, f.altitude_limit_m);
  const SpecificationTrace trace = specification_trace(f.spec, replay, f.altitude_limit_m);

  out << "falsification of '" << to_string(f.spec) << "' on mission '" << base.name << "': " << r.evaluations
      << " evaluations (" << to_string(f.method);
  if (f.method == FalsificationMethod::kGlobal) {
    out << ": " << r.global_evaluations << " global, " << r.evaluations - r.global_evaluations << " polishing";
  }
  out << "), seed " << options.seed << "\n\n";
  TextTable table({"quantity", "value"});
  table.add_row({"robustness of the scenario itself", format_fixed(r.nominal_robustness, 4)});
  table.add_row({"lowest robustness found", format_fixed(r.best_robustness, 4)});
  table.add_row({"push at [s]", format_fixed(r.best.push_time_s, 3)});
  table.add_row({"push direction [rad] (0: +y)", format_fixed(r.best.push_direction_rad, 3)});
  table.add_row({"push magnitude [N]", format_fixed(r.best.push_magnitude_n, 3)});
  table.add_row(
      {"male start offset y, z [m]", format_fixed(r.best.offset_y_m, 4) + ", " + format_fixed(r.best.offset_z_m, 4)});
  table.add_row({"mass scale female, male",
                 format_fixed(r.best.female_mass_scale, 4) + ", " + format_fixed(r.best.male_mass_scale, 4)});
  table.add_row({"gust σ scale (searched " + range_text(f.space.gust_sigma_scale) + ")",
                 format_fixed(r.best.gust_sigma_scale, 3)});
  table.add_row({"downwash gain scale (searched " + range_text(f.space.interaction_gain_scale) + ")",
                 format_fixed(r.best.interaction_gain_scale, 3)});
  table.add_row({"replayed robustness", format_fixed(replayed, 4)});
  table.print(out);
  if (replayed != r.best_robustness) {
    throw std::runtime_error("the worst case replays to robustness " + std::to_string(replayed) + " instead of " +
                             std::to_string(r.best_robustness) +
                             ": a mission run is not deterministic for its configuration (a bug; please report it)");
  }
  out << "\nverdict: " << (r.falsified() ? "violated (robustness < 0)" : "not violated in this search") << '\n';
  if (staged) {
    const fs::path dir = staged->path();
    const std::string path = (fs::path(options.output_directory) / kWorstCaseFile).string();  // its final name
    write_file_atomically(dir / kWorstCaseFile, to_yaml(r.worst_case));
    write_file_atomically((dir / kWorstCaseTraceCsv).string(), worst_case_trace_csv(trace));
    write_file_atomically((dir / kEvaluationsFile).string(), evaluations_csv(r));
    out << "worst case written to " << path << " (replay: trady simulate " << path << "); its trace to "
        << kWorstCaseTraceCsv << ", every evaluation's robustness to " << kEvaluationsFile << '\n';
    if (!options.no_plots) {
      const std::string title = "worst case of '" + to_string(f.spec) + "' on '" + base.name + "': robustness " +
                                format_fixed(r.best_robustness, 4) + " m (" + to_string(f.method) + " search, " +
                                std::to_string(r.evaluations) + " evaluations, seed " + std::to_string(options.seed) +
                                ")";
      const PlotOutcome plot = render_worst_case_plot(dir.string(), trace, title);
      if (plot.rendered) {
        out << "wrote the plot worst_case_trace.png, .svg (" << kWorstCasePlotScript << ")\n";
      } else {
        err << "trady: warning: " << plot.warning << '\n';
      }
    }
    staged->commit();
  }
  return r.falsified() ? 1 : 0;
}

}  // namespace trady::cli
