#pragma once
// The guard-algebra properties of the mission: the docking conditions #1 and #2 (equation:hash_1,
// equation:hash_2, table:hash_cond) as boxes, as guard predicates, as the mission automaton's
// edges, and the validation of user tolerances.
//
// Each *_case() function is one RapidCheck case: it draws its input with RapidCheck's generators
// and asserts with RC_ASSERT, so it must run inside rc::check, RC_GTEST_PROP or check_property()
// (property_check.hpp), which draw, shrink and report. What a case checks is passed in (the
// tolerances, the robustness function, the automaton, the validator), so a test runs the same code
// on a deliberately broken variant and sees it fail.
//
// Poses. Half of the generated poses lie around #2's box, a quarter around #1's, a quarter anywhere
// in x ∈ [0.3, 0.7] m, y, z ∈ ±5 cm, yaw ∈ −π ± 0.3 rad; one coordinate in four is exactly on a face
// (y, z exactly; the yaw face −π ± w_ψ up to the rounding of its sum). On a face a box holds (margin
// 0) AND that face's exit predicate holds (−margin = 0): the exit family is the closure of the
// outside, so the mission's "misaligned" edges are enabled exactly when robustness(#1) ≤ 0.

#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "trady/automata/hybrid_automaton.hpp"
#include "trady/guards/docking_guards.hpp"
#include "trady/guards/relative_pose.hpp"
#include "trady/robot/mission.hpp"
#include "trady/robot/mission_config.hpp"

namespace trady {

/// Counterexamples print a pose in full precision (RapidCheck finds this by ADL).
void showValue(const RelativePose& pose, std::ostream& os);

/// A mission automaton with the configuration and models it belongs to.
struct MissionUnderTest {
  MissionConfig config;
  MissionModels models;
  HybridAutomaton automaton;

  /// `automaton` (for instance a broken variant built from mission_spec(config)) with its config.
  [[nodiscard]] static MissionUnderTest from(const MissionConfig& config, HybridAutomaton automaton);
  /// make_mission(config): the shipped automaton. @throws as make_mission().
  [[nodiscard]] static MissionUnderTest shipped(const MissionConfig& config);
};

/// #2 ⇒ #1 for every generated pose.
void docking_implies_alignment_case(const DockingTolerances& tolerances);

using BoxRobustness = std::function<double(const PoseBox&, const RelativePose&)>;

/// robustness(box, pose) ≥ 0 ⇔ holds(box, pose), for both boxes; `robustness_of` defaults to
/// trady::robustness.
void robustness_sign_case(const DockingTolerances& tolerances, const BoxRobustness& robustness_of = {});

/// exit_predicates(box) on a 4-dimensional state that is the pose itself (x, y, z, yaw).
[[nodiscard]] std::vector<Predicate> pose_state_exit_predicates(const PoseBox& box, const std::string& name);

/// The guard predicates of `box` on a state that is the pose itself: the inside predicate is the
/// box, the exit family `exits` holds exactly on the closure of the outside (robustness ≤ 0), and
/// on a face both hold.
void guard_predicates_case(const DockingTolerances& tolerances, const PoseBox& box,
                           const std::vector<Predicate>& exits);

/// The mission's edges read the boxes: aligned (standby → approach) ⇔ #1, dockable (approach →
/// docking) ⇔ #2, some misaligned (approach → standby) ⇔ robustness(#1) ≤ 0, some lost_dock
/// (docking → approach) ⇔ robustness(#2) ≤ 0; at a random state built from the pose
/// (mission_state_from_relative_pose), compared with the boxes at the pose the guards see there.
void mission_edges_case(const MissionUnderTest& mission);

/// mission_state_from_relative_pose() reproduces the pose for the guards (to 1e-12) with both {C}
/// frames level, whatever the units' motion-capture biases.
void state_builder_case(const MissionUnderTest& mission);

using ToleranceValidator = std::function<void(const DockingTolerances&)>;

/// A generated #2 around `base`'s #1 — per lateral axis (y, z, yaw) kept inside with a margin,
/// widened, or shifted beyond it, always ≥ 5 % away from #1's faces — is rejected by `validator`
/// exactly when it breaks #2 ⇒ #1. With `check_mission_config`, DockingTolerances::nesting_violation()
/// and MissionConfig::validate() of `base` with that #2 agree, the latter naming the first failing
/// key (tolerances.docking.y_m, z_m or yaw_rad).
void tolerance_validation_case(const MissionConfig& base, const ToleranceValidator& validator,
                               bool check_mission_config);

}  // namespace trady
