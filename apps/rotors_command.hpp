#pragma once
// `trady rotors evaluate|optimize`: the rotor-configuration problem of the paper (equation:prob_state).
//   evaluate  f_min and τ_min of the published angles (table:op_result) beside the paper's values,
//             with the residuals of constraints ∗3–∗5;
//   optimize  a seeded ISRES run; prints the best design found.

#include <iosfwd>

#include <CLI/CLI.hpp>

namespace trady::cli {

struct RotorsCommandOptions {
  bool json = false;           ///< print one JSON object instead of the text report
  unsigned seed = 1;           ///< optimize: nlopt::srand seed
  int evaluations = 50000;     ///< optimize: objective evaluations
  int population = 0;          ///< optimize: ISRES population (0 = NLopt's default)
  double force_weight = 1.0;   ///< w1 [1/N]
  double torque_weight = 1.0;  ///< w2 [1/(N m)]
};

/// The registered `rotors` subcommand and its two actions.
struct RotorsCommand {
  CLI::App* rotors = nullptr;
  CLI::App* evaluate = nullptr;
  CLI::App* optimize = nullptr;
};

/// Registers `rotors evaluate` and `rotors optimize`; parsed values land in `options`.
RotorsCommand add_rotors_command(CLI::App& app, RotorsCommandOptions& options);

/// Prints the evaluation of the published angles; returns 0.
/// @throws std::invalid_argument for out-of-range weights.
int run_rotors_evaluate(const RotorsCommandOptions& options, std::ostream& out);

/// Runs ISRES and prints the best design; returns 0 when it satisfies ∗1–∗5, otherwise prints the
/// least-violating design, reports on `err` and returns 1.
/// @throws std::invalid_argument for out-of-range options.
int run_rotors_optimize(const RotorsCommandOptions& options, std::ostream& out, std::ostream& err);

}  // namespace trady::cli
