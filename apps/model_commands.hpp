#pragma once
// `trady simulate|verify|falsify MODEL`: the commands on any registered model (the shipped
// examples, and what plug-ins register) with STL specs. The mission commands take a scenario file
// instead; a positional argument that names a registered model selects these.

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "trady/automata/model.hpp"

namespace trady::cli {

/// Every model the command line knows.
const ModelRegistry& command_models();
/// The model the positional argument names, or nullptr (then it is a scenario path).
const Model* model_named(const std::string& argument);
/// The mission as a model around a scenario file (empty: the embedded default, model "mission").
/// @throws ScenarioError for a bad file.
Model scenario_model(const std::string& path);

/// What the model commands read from the command line.
struct ModelCommandOptions {
  std::vector<std::string> specs;   ///< --spec (repeatable)
  std::string spec_file;            ///< --spec-file
  std::string plan_path;            ///< --plan
  std::string run_path;             ///< --run (simulate)
  std::vector<std::string> params;  ///< --param NAME=VALUE (simulate)
  std::string output_directory;
  std::string shown_directory;  ///< the final name of a staged output directory (for messages)
  std::optional<double> end_time_s;
  // verify
  bool properties = false;
  long cases = 100;
  int max_inputs = 4;
  std::optional<long> runs;
  std::uint64_t seed = 1;
  int jobs = 1;
  std::optional<double> theta;  ///< SPRT
  bool quiet = false;
  // falsify
  int evaluations = 100;
  double global_share = 0.75;
  std::string minimise;  ///< the dimension whose smallest violating value is wanted
};

/// `trady simulate MODEL`: one run (defaults, --param, or --run FILE), its events and each spec's
/// robustness; --out writes trace.csv, events.csv and result.json. Exit 0; 1 when a spec fails.
int run_model_simulate(const Model& model, const ModelCommandOptions& options, std::ostream& out, std::ostream& err);
/// `trady verify MODEL`: --properties (stateful property test of the specs) and/or --runs N (a
/// campaign). Exit 0 when every spec held on every case and run; 1 when one failed (its shrunk or
/// worst run is written as a run file, with the command that replays it); 5 when SIGINT or SIGTERM
/// stopped the campaign (no new run starts; the finished runs are reported and written).
int run_model_verify(const Model& model, const ModelCommandOptions& options, std::ostream& out, std::ostream& err);
/// `trady falsify MODEL --spec F`: minimise F's robustness over the plan. Exit 0 when no
/// counterexample was found; 1 when one was (written as a run file, with the replay command).
int run_model_falsify(const Model& model, const ModelCommandOptions& options, std::ostream& out, std::ostream& err);

}  // namespace trady::cli
