#pragma once
// The stateful property test of any model: RapidCheck draws the parameters (within their declared
// ranges, shrinking towards the defaults) and a timeline of the model's declared inputs (how many,
// which, when, with which arguments, shrinking towards fewer, earlier and default ones), runs the
// model, and requires every spec to hold. A failure is shrunk to a small run that still breaks a
// spec, returned as a RunDraw that `trady simulate MODEL --run FILE` replays.

#include <optional>
#include <string>
#include <vector>

#include "trady/automata/model.hpp"
#include "trady/verification/model_campaign.hpp"
#include "trady/verification/property_check.hpp"

namespace trady {

struct ModelPropertyOptions {
  PropertyCheckOptions check;        ///< seed, cases, shrinking
  int max_inputs = 4;                ///< longest generated timeline (0: parameters only)
  bool vary_parameters = true;       ///< false: every run at the defaults
  std::optional<double> end_time_s;  ///< otherwise the model's; inputs are drawn in [0, end)
};

struct ModelPropertyResult {
  PropertyCheckResult check;
  /// For a failure: the shrunk run, the first spec it breaks and that spec's robustness on it.
  std::optional<RunDraw> counterexample;
  std::size_t failed_spec = 0;
  double counterexample_robustness = 0.0;
};

/// @throws SpecError for a spec that does not bind; std::invalid_argument for bad options.
[[nodiscard]] ModelPropertyResult check_model_properties(const Model& model, const std::vector<std::string>& specs,
                                                         const ModelPropertyOptions& options);

}  // namespace trady
