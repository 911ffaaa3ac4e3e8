#pragma once
// `trady verify`: verification of the TRADY mission. The option that names a mode selects it:
//   --graph       the graph checks of the mission automaton, as a table
//   --properties  the mission's properties (RapidCheck, shrinking): guard algebra, determinism,
//                 switching contracts, stateful command sequences (--property to choose)
//   --runs N   a Monte Carlo campaign of N missions around a scenario (success rates with
//              confidence intervals, consistency with the paper, an SPRT, docking times, failures)
// Without a mode the command fails with a usage error (exit 2).

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace trady::cli {

struct VerifyCommandOptions {
  std::string scenario_path;  ///< empty: the embedded default scenario
  /// Mode: the graph checks of the scenario's automaton (reachability, deadlocks, cycles with a
  /// timeout exit, Abort reachable), printed as a table; exit 1 when a check fails.
  bool graph = false;
  /// Mode: the properties of `property` (guard, determinism, contract, stateful or all), each on
  /// `cases` random cases from `seed` (RapidCheck, shrinking); exit 1 when one fails (the shrunk
  /// counterexample is printed; the stateful one is also written as a scenario into the --out
  /// directory, or the temporary directory).
  bool properties = false;
  std::string property = "all";
  long cases = 100;
  // Mode: Monte Carlo campaign.
  std::optional<long> runs;          ///< --runs N selects the campaign
  std::uint64_t seed = 1;            ///< campaign seed: every run's draw and mission seed derive from it
  int jobs = 1;                      ///< worker threads (0: one per hardware thread)
  double theta = 0.85;               ///< the SPRT's question "is P(assembly) ≥ θ?"
  std::optional<double> end_time_s;  ///< overrides the scenario's end_time_s [s]
  std::string output_directory;      ///< empty: print the report only
  bool quiet = false;                ///< no progress on stderr
  /// "auto": a progress bar when stderr is a terminal, else progress lines; "bar"; "lines".
  std::string progress = "auto";
  bool no_plots = false;  ///< with --out: skip the gnuplot docking-time histogram
  bool mpi = false;       ///< shard the runs across MPI ranks (under mpirun); rank 0 reports
  // A registered model instead of a scenario (`trady verify MODEL --spec F …`, model_commands.hpp).
  std::vector<std::string> specs;  ///< --spec, repeatable
  std::string spec_file;           ///< --spec-file
  std::string plan_path;           ///< --plan
  int max_inputs = 4;              ///< --properties: the longest generated input timeline
  bool theta_given = false;        ///< --theta was given (a model's campaign then runs an SPRT per spec)
};

/// Registers the `verify` subcommand; parsed values land in `options`.
CLI::App* add_verify_command(CLI::App& app, VerifyCommandOptions& options);

/// Runs the chosen mode and prints its report to `out` (progress to `err`). Returns 0 when it ran,
/// whatever the success rate.
/// @throws std::invalid_argument for no mode, a bad option or scenario; std::runtime_error when the
///         output files cannot be written.
int run_verify_command(const VerifyCommandOptions& options, std::ostream& out, std::ostream& err);

/// The progress bar of a campaign, e.g. "[########............] 412/1000 runs  41 %  4.7 runs/s  ETA 2m05s"
/// (20 characters between the brackets; at the end "in <elapsed>" instead of the ETA).
std::string progress_bar_line(long done, long total, double elapsed_s);

/// The command line that reproduces a campaign's results (the options that change them):
/// "trady verify --runs N --seed S [--theta θ] [--end-time T] [SCENARIO]". Written into report.md.
std::string campaign_command_line(const VerifyCommandOptions& options);

}  // namespace trady::cli
