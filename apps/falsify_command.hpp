#pragma once
// `trady falsify [SCENARIO] --spec altitude|no_snag`: search pushes, start offsets, mass errors, the
// gust level and the downwash strength for the worst case of a specification (NLopt: local COBYLA
// restarts, or a global CRS2 search polished by COBYLA, on deterministic mission runs), replay it,
// and write it as a scenario with its trace and a plot.

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace trady::cli {

struct FalsifyCommandOptions {
  std::string scenario_path;  ///< empty: the embedded default scenario
  std::string spec = "altitude";
  std::string method = "local";  ///< "local" or "global"
  double limit_m = 0.1;          ///< altitude: the allowed |z error| after each switch [m]
  int evaluations = 60;
  int restarts = 3;            ///< local: the searches the budget is split over
  double global_share = 0.75;  ///< global: the share of the evaluations for the global search
  /// Factors on the scenario's gust σ and downwash gain searched over ({lo, hi}).
  std::vector<double> gust_scale = {0.5, 1.5};
  std::vector<double> downwash_scale = {0.5, 1.5};
  std::uint64_t seed = 1;
  std::string output_directory;      ///< empty: print only
  bool no_plots = false;             ///< with --out: no gnuplot figure (the trace table is still written)
  std::string plan_path;             ///< a model: what is searched (model_files.hpp)
  std::string minimise;              ///< a model: the dimension whose smallest violating value is wanted
  std::optional<double> end_time_s;  ///< a model: the end time of every run
};

/// Registers the `falsify` subcommand; parsed values land in `options`.
CLI::App* add_falsify_command(CLI::App& app, FalsifyCommandOptions& options);

/// Runs the search, replays the worst case and prints both (a plot warning to `err`). Returns 0
/// when the specification held on every evaluation, 1 when a violation was found.
/// @throws std::invalid_argument for a bad option or scenario; std::runtime_error when the output
///         cannot be written or the worst case does not replay to the robustness found.
int run_falsify_command(const FalsifyCommandOptions& options, std::ostream& out, std::ostream& err);
/// The same with warnings on std::cerr.
int run_falsify_command(const FalsifyCommandOptions& options, std::ostream& out);

}  // namespace trady::cli
