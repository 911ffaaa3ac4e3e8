#include "trady/verification/property_suite.hpp"

#include <memory>
#include <stdexcept>

#include "trady/robot/mission.hpp"
#include "trady/verification/determinism_properties.hpp"
#include "trady/verification/guard_properties.hpp"
#include "trady/verification/switching_contracts.hpp"

namespace trady {
namespace {

constexpr PropertyGroup kAllGroups[] = {PropertyGroup::kGuard, PropertyGroup::kDeterminism, PropertyGroup::kContract,
                                        PropertyGroup::kStateful};

/// The mission with both units' motion capture biased (the state builder must compensate).
MissionConfig with_biased_motion_capture(MissionConfig c) {
  c.female.position_bias_m += Eigen::Vector3d(0.012, -0.007, 0.004);
  c.male.position_bias_m += Eigen::Vector3d(-0.003, 0.009, -0.011);
  return c;
}

void add_guard_properties(std::vector<MissionProperty>& out, const MissionConfig& config) {
  const auto mission = std::make_shared<const MissionUnderTest>(MissionUnderTest::shipped(config));
  const auto biased =
      std::make_shared<const MissionUnderTest>(MissionUnderTest::shipped(with_biased_motion_capture(config)));
  const auto tolerances = std::make_shared<const DockingTolerances>(config.tolerances);
  const auto alignment_exits =
      std::make_shared<const std::vector<Predicate>>(pose_state_exit_predicates(tolerances->alignment, "#1"));
  const auto docking_exits =
      std::make_shared<const std::vector<Predicate>>(pose_state_exit_predicates(tolerances->docking, "#2"));
  auto add = [&](std::string name, std::function<void()> run_case) {
    out.push_back(MissionProperty{PropertyGroup::kGuard, std::move(name), std::move(run_case), 100});
  };
  add("#2 => #1 for every relative pose", [tolerances] { docking_implies_alignment_case(*tolerances); });
  add("robustness >= 0 <=> the box holds, for #1 and #2", [tolerances] { robustness_sign_case(*tolerances); });
  add("#1's guard predicates agree with the box",
      [tolerances, alignment_exits] { guard_predicates_case(*tolerances, tolerances->alignment, *alignment_exits); });
  add("#2's guard predicates agree with the box",
      [tolerances, docking_exits] { guard_predicates_case(*tolerances, tolerances->docking, *docking_exits); });
  add("the mission's guard edges agree with the boxes", [mission] { mission_edges_case(*mission); });
  add("the state builder reproduces the relative pose", [mission] { state_builder_case(*mission); });
  add("the state builder compensates motion-capture biases", [biased] { state_builder_case(*biased); });
  add("validation flags exactly the tolerance sets that break #2 => #1", [config] {
    tolerance_validation_case(
        config, [](const DockingTolerances& t) { t.validate(); }, true);
  });
}

}  // namespace

std::string to_string(PropertyGroup group) {
  switch (group) {
    case PropertyGroup::kGuard:
      return "guard";
    case PropertyGroup::kDeterminism:
      return "determinism";
    case PropertyGroup::kContract:
      return "contract";
    case PropertyGroup::kStateful:
      break;
  }
  return "stateful";
}

std::vector<PropertyGroup> property_groups_from_string(const std::string& name) {
  if (name == "all") return {std::begin(kAllGroups), std::end(kAllGroups)};
  for (PropertyGroup g : kAllGroups) {
    if (to_string(g) == name) return {g};
  }
  throw std::invalid_argument("unknown property group '" + name +
                              "'; known: guard (the guard algebra), determinism, contract (the switching "
                              "contracts), stateful (random command sequences), all");
}

std::vector<MissionProperty> mission_property_suite(const std::vector<PropertyGroup>& groups,
                                                    const MissionPropertySuiteOptions& options) {
  options.config.validate();
  std::vector<MissionProperty> out;
  for (PropertyGroup group : groups) {
    switch (group) {
      case PropertyGroup::kGuard:
        add_guard_properties(out, options.config);
        break;
      case PropertyGroup::kDeterminism: {
        const auto mission = std::make_shared<const MissionUnderTest>(MissionUnderTest::shipped(options.config));
        out.push_back(MissionProperty{group, "the highest-priority enabled edges agree in every location",
                                      [mission] { deterministic_choice_case(*mission); }, 100});
        break;
      }
      case PropertyGroup::kContract:
        out.push_back(MissionProperty{group, "switching contracts hold at every switch",
                                      [config = options.config] { switching_contract_case(config); }, 100});
        break;
      case PropertyGroup::kStateful: {
        MissionPropertyOptions p;
        p.config = options.config;
        p.failure_file = options.stateful_failure_file;
        out.push_back(MissionProperty{group, "mission invariants under random commands",
                                      [p] { mission_property_case(make_mission, p); }, 30});
        break;
      }
    }
  }
  return out;
}

}  // namespace trady
