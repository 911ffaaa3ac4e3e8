#pragma once
// The mission's properties as one list, by group, for `trady verify --properties`: each entry is a
// RapidCheck property case (run it with check_property(), property_check.hpp) on the shipped
// automaton of one scenario. The tests in tests/verification run the same cases through GTest and
// also on broken variants.
//
// Groups: guard (the guard algebra, guard_properties.hpp), determinism (determinism_properties.hpp),
// contract (the switching contracts, switching_contracts.hpp), stateful (random command sequences,
// mission_properties.hpp).

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "trady/robot/mission_config.hpp"
#include "trady/verification/mission_properties.hpp"

namespace trady {

enum class PropertyGroup { kGuard, kDeterminism, kContract, kStateful };

/// "guard", "determinism", "contract" or "stateful".
[[nodiscard]] std::string to_string(PropertyGroup group);

/// One of the names above, or "all" for the four groups in that order.
/// @throws std::invalid_argument naming the known groups.
[[nodiscard]] std::vector<PropertyGroup> property_groups_from_string(const std::string& name);

struct MissionProperty {
  PropertyGroup group = PropertyGroup::kGuard;
  std::string name;  ///< what it checks, e.g. "#2 => #1 for every relative pose"
  std::function<void()> run_case;
  int max_size = 100;  ///< RapidCheck's largest size for it (the stateful one: the longest sequence)
};

struct MissionPropertySuiteOptions {
  MissionConfig config = MissionConfig::paper_default();
  /// Where the stateful property writes its shrunk failing sequence (a scenario).
  std::filesystem::path stateful_failure_file = default_property_failure_file();
};

/// The properties of the groups, in the order given (each group's properties in a fixed order),
/// on make_mission(options.config).
/// @throws std::invalid_argument when the configuration does not validate.
[[nodiscard]] std::vector<MissionProperty> mission_property_suite(const std::vector<PropertyGroup>& groups,
                                                                  const MissionPropertySuiteOptions& options);

}  // namespace trady
