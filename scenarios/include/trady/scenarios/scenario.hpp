#pragma once
// Mission scenarios as YAML files: parsing into a MissionConfig, writing one back, and the embedded
// default scenario (scenarios/default.yaml, compiled into the library).
//
// Every key of a scenario is optional: a missing key keeps the value of the base configuration
// (MissionConfig::paper_default() unless given). Every key that is present is checked: unknown keys,
// wrong types and list lengths are reported where they occur, and the result is checked by
// MissionConfig::validate(), whose complaint is reported at the line of the key that set the value.
// scenarios/default.yaml documents every key.

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

#include "trady/robot/mission_config.hpp"

namespace trady {

/// A scenario problem: where (file, line and column as yaml-cpp reports them, 1-based; 0 when unknown)
/// and which key (e.g. "units.female.mass_kg"; empty for a problem with the file itself).
/// what() reads "<file>:<line>:<column>: <key>: <problem>", without ":<line>:<column>" when the
/// location is unknown and without "<key>: " when there is no key.
class ScenarioError : public std::invalid_argument {
 public:
  ScenarioError(std::string file, int line, int column, std::string key, std::string problem);

  /// The source name given to parse_scenario() or the path given to load_scenario().
  [[nodiscard]] const std::string& file() const { return file_; }
  /// 1-based line, 0 when the location is unknown (e.g. an invalid value that came from `base`).
  [[nodiscard]] int line() const { return line_; }
  /// 1-based column, 0 when unknown.
  [[nodiscard]] int column() const { return column_; }
  /// The key path of the offending field, e.g. "controllers.unit.position.kp[2]".
  [[nodiscard]] const std::string& key() const { return key_; }
  /// What is wrong and what is expected, without the location and the key.
  [[nodiscard]] const std::string& problem() const { return problem_; }

 private:
  std::string file_;
  int line_;
  int column_;
  std::string key_;
  std::string problem_;
};

/// Parses YAML text into a MissionConfig. `source_name` is used in messages ("<default>" for the
/// embedded scenario). Missing keys keep the value of `base`; every key present is checked, then the
/// result is validated.
/// @throws ScenarioError for a YAML syntax error, an unknown or duplicate key, a value of the wrong
///         type or length, or a value that MissionConfig::validate() rejects.
MissionConfig parse_scenario(std::string_view yaml_text, std::string_view source_name,
                             const MissionConfig& base = MissionConfig::paper_default());

/// Reads and parses a scenario file; messages name the file by `file` as given.
/// @throws ScenarioError for a missing or unreadable file (naming the path and the OS reason), and
///         as parse_scenario().
MissionConfig load_scenario(const std::filesystem::path& file,
                            const MissionConfig& base = MissionConfig::paper_default());

/// The embedded default scenario text (scenarios/default.yaml as it was when the library was built).
std::string_view default_scenario_text();

/// parse_scenario(default_scenario_text(), "<default>"): MissionConfig::paper_default() bit for bit
/// (default.yaml states the unit mass as the sum of its parts, 1.0999999999999999 kg).
MissionConfig default_scenario();

/// The configuration as a scenario with every key, in the layout of scenarios/default.yaml, numbers
/// in their shortest exact form (format_number()) and rotor directions as unit vectors (`directions`,
/// with their angles in a comment): parse_scenario(to_yaml(c), …) gives c back bit for bit in every
/// field the format has, so a run's scenario.yaml replays it exactly. Fields the scenario format does
/// not have keep the value of the parser's base: the Riccati options and the attitude period of the
/// unit gains, the allocation scaling of the assembled gains, the box targets other than the standby
/// and docked distances, and a bound on #1's x axis.
std::string to_yaml(const MissionConfig& config);

}  // namespace trady
