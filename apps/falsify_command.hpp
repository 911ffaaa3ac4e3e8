#pragma once
// `trady falsify [SCENARIO] --spec altitude|no_snag`: search pushes, start offsets and mass errors for
// the worst case of a specification (NLopt COBYLA on deterministic mission runs) and write it as a
// replayable scenario.

#include <cstdint>
#include <iosfwd>
#include <string>

#include <CLI/CLI.hpp>

namespace trady::cli {

struct FalsifyCommandOptions {
  std::string scenario_path;  ///< empty: the embedded default scenario
  std::string spec = "altitude";
  double limit_m = 0.1;  ///< altitude: the allowed |z error| after each switch [m]
  int evaluations = 60;
  int restarts = 3;
  std::uint64_t seed = 1;
  std::string output_directory;  ///< empty: print only
};

/// Registers the `falsify` subcommand; parsed values land in `options`.
CLI::App* add_falsify_command(CLI::App& app, FalsifyCommandOptions& options);

/// Runs the search and prints the worst case. Returns 0 when the specification held on every
/// evaluation, 1 when a violation was found.
/// @throws std::invalid_argument for a bad option or scenario; std::runtime_error when the output
///         cannot be written.
int run_falsify_command(const FalsifyCommandOptions& options, std::ostream& out);

}  // namespace trady::cli
