// Cost of the rotor-configuration problem: one guaranteed force/torque evaluation (unit with 4
// rotors, assembled body with 8), one full evaluation of a design (both bodies, both counter-torque
// variants, static hover, constraint residuals), and ISRES runs at a few evaluation budgets.
//
// Usage: bench_rotor_optimizer [--quick]
//   --quick  few repetitions and small budgets (a smoke test); the default repeats each timing 15
//            times (median and fastest sample) and runs ISRES at 10 000, 50 000 and 200 000
//            evaluations for seeds 1–3.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "bench_support.hpp"
#include "trady/controllers/feasible_wrench.hpp"
#include "trady/controllers/rotor_optimizer.hpp"
#include "trady/dynamics/assembly.hpp"

#ifndef TRADY_BENCH_BUILD_TYPE
#define TRADY_BENCH_BUILD_TYPE "unknown"
#endif

namespace trady::bench {
namespace {

using Clock = std::chrono::steady_clock;

volatile double sink = 0.0;  // keeps the timed results alive

int run(bool quick) {
  const int repetitions = quick ? 3 : 15;
  const double min_sample_s = quick ? 0.005 : 0.05;

  std::printf("trady bench_rotor_optimizer%s\n", quick ? " --quick" : "");
  std::printf("date:      %s\n", utc_date().c_str());
  std::printf("machine:   %s\n", machine_description().c_str());
  std::printf("cpu:       %s\n", cpu_model().c_str());
  std::printf("compiler:  %s, build type %s\n", __VERSION__, TRADY_BENCH_BUILD_TYPE);
  std::printf("load avg:  %s (1, 5, 15 min) before the runs\n", load_average().c_str());
  std::printf("timing:    %d samples of >= %.0f ms each (steady_clock); med = median sample, min = fastest\n\n",
              repetitions, 1e3 * min_sample_s);

  const RotorDesignProblem problem;
  const RotorAngles published = published_rotor_angles();
  const UnitModel unit = rotor_design_unit(problem, published);
  const RotorConfiguration unit_rotors = unit.rotors_about_center_of_mass();
  const AssembledModel pair = assemble(unit, unit, problem.docked_distance_m);

  std::printf("%-58s %10s %10s\n", "one evaluation (published angles)", "med [us]", "min [us]");
  const auto report = [&](const char* name, const std::function<void()>& work) {
    const Timing t = time_per_call(work, repetitions, min_sample_s);
    std::printf("%-58s %10.3f %10.3f\n", name, t.median_us, t.fastest_us);
  };
  report("f_min + tau_min, unit (4 rotors), guaranteed_wrench",
         [&] { sink = sink + guaranteed_wrench(unit_rotors, unit.body.mass_kg, CounterTorque::kInclude).force_n(); });
  report("f_min + tau_min, assembled (8 rotors), guaranteed_wrench",
         [&] { sink = sink + guaranteed_wrench(pair.rotors, pair.body.mass_kg, CounterTorque::kInclude).force_n(); });
  report("evaluate_rotor_design (build, assemble, 4 balls, hover)",
         [&] { sink = sink + evaluate_rotor_design(problem, published).score; });

  std::printf("\nISRES (GN_ISRES, default population 180, problem defaults: w1 = w2 = 1, tolerances 1e-3)\n");
  std::printf("%6s %5s %8s %10s %9s %9s %9s %9s %9s\n", "budget", "seed", "time [s]", "us/eval", "feasible", "S",
              "f_assem", "tau_assem", "violation");
  const std::vector<int> budgets = quick ? std::vector<int>{2000} : std::vector<int>{10000, 50000, 200000};
  const std::vector<unsigned> seeds = quick ? std::vector<unsigned>{1} : std::vector<unsigned>{1, 2, 3};
  for (int budget : budgets) {
    for (unsigned seed : seeds) {
      RotorOptimizerOptions options;
      options.seed = seed;
      options.max_evaluations = budget;
      const RotorOptimizationResult r = optimize_rotor_design(problem, options);
      std::printf("%6d %5u %8.3f %10.2f %9s %9.4f %9.4f %9.4f %9.2e\n", budget, seed, r.wall_time_s,
                  1e6 * r.wall_time_s / std::max(1, r.evaluations), r.found_feasible ? "yes" : "no", r.best.score,
                  r.best.assembled_force_n, r.best.assembled_torque_with_counter_torque_nm,
                  r.best.constraint_violation);
    }
  }
  std::printf("\nload avg:  %s after the runs\n", load_average().c_str());
  return 0;
}

}  // namespace
}  // namespace trady::bench

int main(int argc, char** argv) {
  bool quick = false;
  for (int i = 1; i < argc; ++i) {
    if (std::string_view(argv[i]) == "--quick") {
      quick = true;
    } else {
      std::fprintf(stderr, "usage: bench_rotor_optimizer [--quick]\n");
      return 2;
    }
  }
  return trady::bench::run(quick);
}
