#pragma once
// `trady reproduce [--out DIR] [--quick]`: every quantitative experiment of the TRADY paper in one
// run, with one table — experiment | paper | trady | ratio or difference | assumptions — and the
// command behind each row.

#include <cstdint>
#include <iosfwd>
#include <string>

#include <CLI/CLI.hpp>

namespace trady::cli {

struct ReproduceCommandOptions {
  std::string output_directory;  ///< empty: print the table only
  bool quick = false;            ///< a smaller campaign (the table is complete either way)
  std::uint64_t seed = 1;        ///< of every randomised experiment
  int jobs = 0;                  ///< campaign worker threads; 0 = one per hardware thread
  bool quiet = false;
  bool no_plots = false;
};

/// The sizes of the two modes.
struct ReproduceBudget {
  long campaign_runs = 1000;      ///< the large campaign (the paper's 15 trials run separately)
  int isres_evaluations = 50000;  ///< of the rotor-design optimisation
  static ReproduceBudget of(bool quick);
};

/// Registers `reproduce`; parsed values land in `options`.
CLI::App* add_reproduce_command(CLI::App& app, ReproduceCommandOptions& options);

/// Runs every experiment, prints the table on `out` and, with an output directory, writes
/// reproduce.md, reproduce.json, the transition runs (transition/KEY/, as `simulate --out`) and the
/// campaigns (campaign_15/, campaign_N/: runs.csv, report.json), replacing the directory as a whole.
/// Returns 0 when every experiment ran to its end (a failed mission run is a result, not an error).
/// @throws std::invalid_argument for bad options, std::runtime_error for an unwritable directory.
int run_reproduce(const ReproduceCommandOptions& options, std::ostream& out, std::ostream& err);

}  // namespace trady::cli
