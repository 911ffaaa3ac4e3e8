#include "falsify_command.hpp"

#include <filesystem>
#include <ostream>

#include "mission_outputs.hpp"
#include "simulate_command.hpp"
#include "text_table.hpp"
#include "trady/scenarios/scenario.hpp"
#include "trady/verification/falsification.hpp"

namespace trady::cli {

CLI::App* add_falsify_command(CLI::App& app, FalsifyCommandOptions& options) {
  CLI::App* sub = app.add_subcommand(
      "falsify", "Search disturbances and model errors for the worst case of a specification of the mission");
  sub->add_option("SCENARIO", options.scenario_path, "Scenario file (YAML); default: the embedded default scenario")
      ->type_name("");
  sub->add_option("--spec", options.spec,
                  "altitude: |z error| ≤ limit within 5 s after each switch; no_snag: the probe meets the drogue "
                  "within its capture radius")
      ->capture_default_str();
  sub->add_option("--limit", options.limit_m, "altitude: the allowed excursion [m]")->capture_default_str();
  sub->add_option("--evaluations", options.evaluations, "Mission runs in all (about 0.3 s each)")
      ->capture_default_str();
  sub->add_option("--restarts", options.restarts, "Local searches the budget is split over")->capture_default_str();
  sub->add_option("--seed", options.seed, "Seed of the starting points")->capture_default_str();
  sub->add_option("--out", options.output_directory, "Write worst_case.yaml (replay: trady simulate FILE) here")
      ->type_name("DIR");
  sub->footer(
      "Searched: a lateral push on the male (time, direction, magnitude ≤ 3 N for 0.3 s), the male's start offset\n"
      "(±5 cm in y and z) and each unit's mass scale (±0.05). Exit codes: 0 no violation found; 1 a violation\n"
      "found (worst case printed and written); 2 a usage error or a bad scenario.");
  return sub;
}

int run_falsify_command(const FalsifyCommandOptions& options, std::ostream& out) {
  const MissionConfig base = load_mission_config(options.scenario_path, ScenarioOverrides{});
  FalsificationOptions f;
  f.spec = falsification_spec_from_string(options.spec);
  f.altitude_limit_m = options.limit_m;
  f.evaluations = options.evaluations;
  f.restarts = options.restarts;
  f.seed = options.seed;
  if (!options.output_directory.empty()) std::filesystem::create_directories(options.output_directory);
  const FalsificationResult r = falsify(base, f);

  out << "falsification of '" << to_string(f.spec) << "' on mission '" << base.name << "': " << r.evaluations
      << " evaluations, seed " << options.seed << "\n\n";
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
  table.print(out);
  out << "\nverdict: " << (r.falsified() ? "violated (robustness < 0)" : "not violated in this search") << '\n';
  if (!options.output_directory.empty()) {
    const std::string path = (std::filesystem::path(options.output_directory) / "worst_case.yaml").string();
    write_file_atomically(path, to_yaml(r.worst_case));
    out << "worst case written to " << path << " (replay: trady simulate " << path << ")\n";
  }
  return r.falsified() ? 1 : 0;
}

}  // namespace trady::cli
