#pragma once
// Determinism of the mission FSM as a RapidCheck property case: in every location, at a random
// state, the highest-priority edges that are enabled all lead to the same outcome.
//
// Definition (DeterminismRule::kSameOutcome, fsm_properties.hpp): "at most one enabled edge of the
// highest priority" is too strict for this automaton by design. ¬#1 is a disjunction written as one
// edge per face, and near a box corner two faces are violated at once; the hazards are one edge per
// unit and per cause (the floor below both units, …). Those edges share their target and their
// reset, so firing any of them gives the same next state. The property is therefore: all enabled
// edges of the highest priority lead to the same target location and their resets give the same
// state and discrete variables (checked by applying them).
//
// States: separate-layout locations get a state from mission_state_from_relative_pose (level units,
// relative pose around the standby/docking poses incl. the faces of #1 and #2, altitudes around the
// floor and the ceiling, clocks around every timeout); docked-layout locations get the pair at rest
// with a random attitude (up to beyond the tilt limit) and random clocks. Each generated case is
// checked in every location of the matching layout.

#include "trady/verification/guard_properties.hpp"

namespace trady {

/// One case; must run inside rc::check, RC_GTEST_PROP or check_property(). Fails with the
/// conflict's description (the edges, their targets and what differs) and the generated situation.
void deterministic_choice_case(const MissionUnderTest& mission);

}  // namespace trady
