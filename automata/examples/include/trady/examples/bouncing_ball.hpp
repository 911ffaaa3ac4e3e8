#pragma once
// Bouncing ball: one location, a self-loop "bounce" with restitution; Zeno in finite time.

#include <vector>

#include "trady/automata/hybrid_automaton.hpp"
#include "trady/automata/model.hpp"
#include "trady/automata/simulation_options.hpp"

namespace trady::examples {

struct BouncingBallParameters {
  double initial_height_m = 10.0;
  double gravity_mps2 = 9.81;
  double restitution = 0.8;  ///< in (0, 1)
};

/// Location "falling" with state (h [m], v [m/s]), ḣ = v, v̇ = −g, invariant h ≥ 0;
/// edge "bounce": guard h ≤ 0 ∧ v ≤ 0, reset v' = −e·v. Starts at rest at h0.
/// @throws std::invalid_argument for h0 ≤ 0, g ≤ 0 or e outside (0, 1).
HybridAutomaton make_bouncing_ball(const BouncingBallParameters& parameters = {});

/// The parameters for values in the order the automaton declares them (none: the defaults).
BouncingBallParameters bouncing_ball_parameters(const ParameterValues& values);

/// Closed form: t_1 = √(2h0/g); t_{k+1} = t_k + 2 e^k √(2 g h0) / g.
std::vector<double> bouncing_ball_bounce_times(const BouncingBallParameters& parameters, int count);
/// Closed form: t_∞ = t_1 (1 + e) / (1 − e) (12.8506… s for the defaults).
double bouncing_ball_zeno_time(const BouncingBallParameters& parameters);
/// Adams at rtol 1e-10 (fit for the closed-form comparison), long enough to reach Zeno.
SimulationOptions bouncing_ball_options(const BouncingBallParameters& parameters = {});

}  // namespace trady::examples
