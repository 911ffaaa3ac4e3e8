#pragma once
// `trady graph MODEL`: the discrete structure of a model and its graph analyses.

#include <iosfwd>
#include <string>

#include <CLI/CLI.hpp>

namespace trady::cli {

struct GraphCommandOptions {
  std::string model;            ///< an example name
  std::string format = "text";  ///< "text" (aligned tables), "dot" (Graphviz) or "json"
};

/// Registers the `graph` subcommand; parsed values land in `options`.
CLI::App* add_graph_command(CLI::App& app, GraphCommandOptions& options);

/// Prints the model's graph and analyses in the chosen format; returns 0.
/// @throws std::invalid_argument for an unknown model or format.
int run_graph_command(const GraphCommandOptions& options, std::ostream& out);

}  // namespace trady::cli
