#pragma once
// The files of `trady simulate|verify|falsify MODEL`: spec files, campaign plans and run files.
//
// A spec file holds one STL formula per line; blank lines and lines starting with '#' are skipped.
//
// A plan (YAML) says what a campaign draws and a falsifier searches:
//   parameters:
//     restitution: uniform(0.5, 0.9)        # uniform(lo, hi), normal(mean, sd), fixed(v) or a number
//     gravity_mps2: 9.81
//   inputs:                                  # added to every run's timeline
//     - input: push
//       time_s: uniform(2, 8)
//       arguments:
//         impulse_ns: uniform(0, 3)       # in a flow mapping {…}, quote it: 'uniform(0, 3)'
// A parameter not named is drawn uniformly over its declared range.
//
// A run file (YAML) is one run of a model, as a campaign or a property test found it:
//   model: cart_pole
//   parameters: {theta0_rad: 0}              # not named: the default
//   inputs:
//     - {time_s: 1, input: push, arguments: {impulse_ns: 1.2}}
//   seed: 12345                              # optional: the run's random streams (default 0)
//   end_time_s: 10                           # optional
//   specs: ['G(in(balance) -> abs(theta) < 0.5)']   # optional: what it was checked against

#include <optional>
#include <string>
#include <vector>

#include "trady/automata/model.hpp"
#include "trady/verification/model_campaign.hpp"

namespace trady::cli {

/// The specs of a file, one per line, with their line numbers (1-based).
/// @throws std::invalid_argument for an unreadable file or one without a spec.
std::vector<std::pair<int, std::string>> read_spec_file(const std::string& path);

/// @throws std::invalid_argument naming the file, line and column, and what is wrong (unknown
/// parameter or input with the known ones, a malformed distribution).
CampaignPlan read_plan_file(const std::string& path, const Model& model);

struct RunFile {
  std::string model;
  RunDraw draw;
  std::optional<double> end_time_s;
  std::vector<std::string> specs;
};

/// @throws std::invalid_argument naming the file, line and column for a bad file, or a model other
/// than `model` (when given).
RunFile read_run_file(const std::string& path, const Model& model);
/// The YAML text of a run file (numbers in their shortest round-trip form).
std::string run_file_text(const Model& model, const RunFile& run, const std::string& comment);

/// "NAME=VALUE" assignments of parameters (--param) on top of `values`.
/// @throws std::invalid_argument for a malformed assignment, an unknown name or a value out of range.
ParameterValues apply_parameter_assignments(const Model& model, ParameterValues values,
                                            const std::vector<std::string>& assignments);

}  // namespace trady::cli
