#pragma once
// The scenarios trady ships, for the tests that read every one of them (the source tree's
// scenarios/ directory, TRADY_SCENARIO_DIR), and a bitwise comparison of doubles.

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "trady/scenarios/scenario.hpp"

namespace trady::test {

inline const std::filesystem::path kScenarioDir = TRADY_SCENARIO_DIR;

/// scenarios/*.yaml by file name, and the embedded default (what `trady simulate` runs without one).
inline std::vector<std::pair<std::string, MissionConfig>> shipped_scenarios() {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(kScenarioDir)) {
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  std::vector<std::pair<std::string, MissionConfig>> scenarios = {{"<default>", default_scenario()}};
  for (const auto& f : files) scenarios.emplace_back(f.filename().string(), load_scenario(f));
  return scenarios;
}

/// The same double, bit for bit (so −0 ≠ 0 and a NaN equals itself).
inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace trady::test
