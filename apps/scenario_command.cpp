#include "scenario_command.hpp"

#include <ostream>

#include "trady/scenarios/scenario.hpp"

namespace trady::cli {

ScenarioCommand add_scenario_command(CLI::App& app, ScenarioCommandOptions& options) {
  CLI::App* scenario = app.add_subcommand("scenario", "Mission scenarios (YAML): the default one, and checking files");
  scenario->require_subcommand(1);
  ScenarioCommand command;
  command.show = scenario->add_subcommand(
      "show", "Print the embedded default scenario (every key, documented); edit a copy and pass it to simulate");
  command.check = scenario->add_subcommand("check", "Parse and validate a scenario file: prints ok or the problem");
  command.check->add_option("FILE", options.path, "Scenario file")->required()->type_name("");
  command.check->footer("Exit codes: 0 the file is valid; 2 it is not (the message names file, line and key).");
  return command;
}

int run_scenario_show(std::ostream& out) {
  const std::string_view text = default_scenario_text();
  out << text;
  if (!text.empty() && text.back() != '\n') out << '\n';
  return 0;
}

int run_scenario_check(const ScenarioCommandOptions& options, std::ostream& out) {
  const MissionConfig config = load_scenario(options.path);
  out << "ok: " << options.path << " (scenario '" << config.name << "')\n";
  return 0;
}

}  // namespace trady::cli
