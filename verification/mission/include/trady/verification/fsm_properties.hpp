#pragma once
// Helpers for properties of the mission FSM: whether the highest-priority choice among the edges a
// state enables (the core's highest_priority_enabled_edges) is deterministic, and builders of mission states
// from the quantities the guards read (a relative pose, clocks), so that a property test can
// generate the pose and check the guards on a real state of the automaton.
//
// Determinism. The simulator fires the highest-priority enabled edge. Several edges of that
// priority may be enabled together without any real choice: the ¬#1 exit edges of two faces near a
// box corner, or the "floor" hazards of both units, all go to the same location with the same reset.
// DeterminismRule::kSameOutcome calls that deterministic: every enabled edge of the highest priority
// leads to the same target AND its reset gives the same state and discrete variables at (t, x)
// (resets are opaque functions, so the sameness of the reset is checked by applying each one, not
// assumed). DeterminismRule::kSingleEdge is the literal rule: at most one such edge.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "trady/automata/discrete_semantics.hpp"
#include "trady/automata/hybrid_automaton.hpp"
#include "trady/guards/relative_pose.hpp"
#include "trady/robot/mission.hpp"
#include "trady/robot/mission_config.hpp"

namespace trady {

/// When two enabled edges of the highest priority count as a conflict (see the file comment).
enum class DeterminismRule {
  kSingleEdge,   ///< any two enabled edges of the highest enabled priority conflict
  kSameOutcome,  ///< only edges with different targets, or resets that disagree at (t, x), conflict
};

/// A description of the conflict among the highest-priority enabled edges at (t, x, d) (their labels,
/// targets and priority, and for kSameOutcome what differs), or nothing when the choice is
/// deterministic under `rule`. kSameOutcome applies each reset to (t, x) with a copy of the
/// discrete variables d and compares the results exactly.
/// @throws as highest_priority_enabled_edges() (trady/automata/discrete_semantics.hpp); whatever a
/// reset throws (kSameOutcome).
[[nodiscard]] std::optional<std::string> highest_priority_conflict(const HybridAutomaton& automaton,
                                                                   LocationId location, double t, ConstStateRef x,
                                                                   ConstStateRef discrete,
                                                                   DeterminismRule rule = DeterminismRule::kSingleEdge);

/// A state of the mission's separate layout (mission_separate_layout()) in which the FSM's
/// guards see exactly `male_in_female` (up to rounding, ≤ 1e-12; the yaw wrapped into (−π, π]):
///  - the female's {C} frame is level, with yaw `female_yaw_rad`, its CoG at (0, 0, altitude_m) [m];
///  - the male's {C} frame is level, at the relative pose in the female's {C} frame; the units'
///    configured motion-capture biases are compensated, so measured_frames() reports that pose;
///  - both units at rest; every rotor thrust a quarter of its unit's true weight [N] (positive, not a
///    trim); location clock `clock_s` [s], assembly clock `assembly_clock_s` [s].
/// @throws std::invalid_argument for a non-finite argument.
[[nodiscard]] StateVector mission_state_from_relative_pose(const MissionConfig& config, const MissionModels& models,
                                                           const RelativePose& male_in_female, double female_yaw_rad,
                                                           double altitude_m, double clock_s, double assembly_clock_s);

/// A state of the mission's docked layout (mission_docked_layout()): the pair's CoG at
/// `pair_position_m` [m] with attitude `pair_attitude` (normalised here), at rest; every rotor
/// thrust an eighth of the pair's true weight [N]; the two clocks [s].
/// @throws std::invalid_argument for a non-finite argument or a zero quaternion.
[[nodiscard]] StateVector mission_docked_state(const MissionModels& models, const Eigen::Vector3d& pair_position_m,
                                               const Eigen::Quaterniond& pair_attitude, double clock_s,
                                               double assembly_clock_s);

}  // namespace trady
