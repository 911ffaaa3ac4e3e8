#pragma once
// Two bodies on a line that merge on contact and stay merged: dimension 4 → 2.

#include "trady/automata/hybrid_automaton.hpp"
#include "trady/automata/model.hpp"
#include "trady/automata/simulation_options.hpp"

namespace trady::examples {

struct MergingBodiesParameters {
  double mass_1_kg = 1.0;
  double mass_2_kg = 2.0;
  double position_1_m = 0.0;
  double velocity_1_mps = 1.5;
  double position_2_m = 4.0;     ///< must be > position_1_m
  double velocity_2_mps = -0.5;  ///< must be < velocity_1_mps (they approach)
};

/// "separate" (x1, v1, x2, v2) with free motion; edge "merge" on x1 ≥ x2 (rising), perfectly
/// inelastic: reset to "merged" (x, v) at the centre of mass with v = (m1 v1 + m2 v2)/(m1 + m2);
/// "merged" is terminal (free motion, no outgoing edge).
HybridAutomaton make_merging_bodies(const MergingBodiesParameters& parameters = {});
/// The parameters for values in the order the automaton declares them (none: the defaults).
MergingBodiesParameters merging_bodies_parameters(const ParameterValues& values);

/// Closed form: (x2 − x1) / (v1 − v2).
double merging_bodies_contact_time(const MergingBodiesParameters& parameters);
SimulationOptions merging_bodies_options(const MergingBodiesParameters& parameters = {});

}  // namespace trady::examples
