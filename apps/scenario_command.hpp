#pragma once
// `trady scenario show|check`: the embedded default scenario and validation of scenario files.

#include <iosfwd>
#include <string>

#include <CLI/CLI.hpp>

namespace trady::cli {

struct ScenarioCommandOptions {
  std::string path;  ///< check: the file to parse and validate
};

struct ScenarioCommand {
  CLI::App* show = nullptr;
  CLI::App* check = nullptr;
};

/// Registers `scenario show` and `scenario check FILE`; parsed values land in `options`.
ScenarioCommand add_scenario_command(CLI::App& app, ScenarioCommandOptions& options);

/// Prints the embedded default scenario (YAML). Returns 0.
int run_scenario_show(std::ostream& out);
/// Parses and validates the file; prints "ok: …" and returns 0.
/// @throws std::invalid_argument (a ScenarioError naming file, line and key) when it is not valid.
int run_scenario_check(const ScenarioCommandOptions& options, std::ostream& out);

}  // namespace trady::cli
