#pragma once
// `trady example NAME`: runs one of the shipped examples and prints its event log.

#include <iosfwd>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

namespace trady::cli {

struct ExampleCommandOptions {
  std::string name;                  ///< one of trady::examples::example_names()
  bool json = false;                 ///< print result_to_json instead of the text report
  std::string output_directory;      ///< when set, also write trace.csv, events.csv, result.json there
  std::optional<double> end_time_s;  ///< overrides the example's end time
};

/// Registers the `example` subcommand; parsed values land in `options`.
CLI::App* add_example_command(CLI::App& app, ExampleCommandOptions& options);

/// Runs the example. Returns 0 when the run completed or ended in the expected Zeno stop, 1 for any
/// other status (reported on `err`).
/// @throws std::invalid_argument for an unknown example name or out-of-range options.
int run_example_command(const ExampleCommandOptions& options, std::ostream& out, std::ostream& err);

}  // namespace trady::cli
