#pragma once
// One NLopt run over the unit cube [0, 1]^n, shared by the falsifiers: a search stops early by
// throwing nlopt::forced_stop from its objective, and a stalled search (roundoff) keeps what it
// found. Include where NLopt is linked.

#include <nlopt.hpp>
#include <vector>

namespace trady {

/// Minimises `objective(u)` with `algorithm` from u (updated in place to the last point NLopt
/// returned) within `budget` evaluations; `initial_step` > 0 and `population` > 0 set those options.
template <typename Objective>
void minimise_on_unit_cube(nlopt::algorithm algorithm, std::vector<double>& u, int budget, double initial_step,
                           Objective& objective, unsigned population = 0) {
  nlopt::opt opt(algorithm, static_cast<unsigned>(u.size()));
  opt.set_lower_bounds(std::vector<double>(u.size(), 0.0));
  opt.set_upper_bounds(std::vector<double>(u.size(), 1.0));
  if (initial_step > 0.0) opt.set_initial_step(initial_step);
  if (population > 0) opt.set_population(population);
  opt.set_maxeval(budget);
  opt.set_min_objective([](const std::vector<double>& x, std::vector<double>&,
                           void* data) { return (*static_cast<Objective*>(data))(x); },
                        &objective);
  double value = 0.0;
  try {
    (void)opt.optimize(u, value);
  } catch (const nlopt::roundoff_limited&) {
    // the search stalled; keep what it found
  } catch (const nlopt::forced_stop&) {
  }
}

}  // namespace trady
