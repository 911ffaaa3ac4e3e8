// Falsification of a model against one spec (model_campaign.hpp): the searchable values of a plan
// mapped onto the unit cube, GN_CRS2_LM over it, then LN_COBYLA from the best point.

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "model_inputs.hpp"
#include "trady/specs/spec.hpp"
#include "trady/verification/model_campaign.hpp"
#include "trady/verification/unit_cube_search.hpp"

namespace trady {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// NLopt needs finite objective values: ±∞ robustness (a location or event spec) becomes ±this.
constexpr double kLarge = 1e300;

struct Axis {
  std::string name;
  double lo = 0.0;
  double hi = 0.0;
};

// Every value a draw holds, as a fixed value or a searched axis, in the order of RunDraw.
struct SearchSpace {
  RunDraw centre;  // fixed values, and searched ones at the middle of their range
  std::vector<Axis> axes;

  RunDraw at(const std::vector<double>& u) const {
    RunDraw d = centre;
    std::size_t k = 0;
    const auto set = [&](double& v) {
      const Axis& a = axes[k];
      v = a.lo + std::clamp(u[k], 0.0, 1.0) * (a.hi - a.lo);
      ++k;
    };
    for (std::size_t i = 0; i < searched_parameters.size(); ++i) set(d.parameters[searched_parameters[i]]);
    for (const auto& [input, argument] : searched_inputs) {
      set(argument < 0 ? d.inputs[input].time_s : d.inputs[input].arguments[static_cast<std::size_t>(argument)]);
    }
    std::stable_sort(d.inputs.begin(), d.inputs.end(),
                     [](const InputEvent& a, const InputEvent& b) { return a.time_s < b.time_s; });
    return d;
  }
  std::vector<std::size_t> searched_parameters;
  std::vector<std::pair<std::size_t, int>> searched_inputs;  // (input, argument or −1 for the time)
};

SearchSpace search_space(const Model& model, const CampaignPlan& plan) {
  SearchSpace s;
  const auto consider = [&](const std::string& name, const Distribution& d, double lo, double hi, double& value,
                            auto on_axis) {
    const auto [a, b] = d.search_range(lo, hi);
    value = a == b ? a : 0.5 * (a + b);
    if (a < b) {
      s.axes.push_back({name, a, b});
      on_axis();
    }
  };
  for (std::size_t i = 0; i < model.parameters.size(); ++i) {
    const ParameterSpec& p = model.parameters[i];
    const auto it = plan.parameters.find(p.name);
    const Distribution d = it != plan.parameters.end() ? it->second
                           : p.min == p.max            ? Distribution::fixed(p.default_value)
                                                       : Distribution::uniform(p.min, p.max);
    s.centre.parameters.push_back(0.0);
    consider(p.name, d, p.min, p.max, s.centre.parameters.back(), [&] { s.searched_parameters.push_back(i); });
  }
  const std::vector<InputSpec> inputs = detail::model_inputs(model, plan);
  for (std::size_t k = 0; k < plan.inputs.size(); ++k) {
    const InputDraw& in = plan.inputs[k];
    const auto spec =
        std::find_if(inputs.begin(), inputs.end(), [&](const InputSpec& x) { return x.name == in.input; });
    InputEvent e;
    e.input = in.input;
    const std::string prefix = "input[" + std::to_string(k) + "].";
    consider(prefix + "time_s", in.time_s, 0.0, kInf, e.time_s, [&] { s.searched_inputs.emplace_back(k, -1); });
    for (std::size_t j = 0; j < spec->parameters.size(); ++j) {
      const ParameterSpec& p = spec->parameters[j];
      const auto it = in.arguments.find(p.name);
      const Distribution d = it != in.arguments.end() ? it->second : Distribution::uniform(p.min, p.max);
      e.arguments.push_back(0.0);
      consider(prefix + p.name, d, p.min, p.max, e.arguments.back(),
               [&] { s.searched_inputs.emplace_back(k, static_cast<int>(j)); });
    }
    s.centre.inputs.push_back(std::move(e));
  }
  return s;
}

}  // namespace

ModelFalsificationResult falsify_model(const Model& model, const std::string& spec, const CampaignPlan& plan,
                                       const ModelFalsificationOptions& options) {
  if (options.evaluations < 2) throw std::invalid_argument("falsification: evaluations must be ≥ 2");
  if (!(options.global_share > 0.0 && options.global_share <= 1.0)) {
    throw std::invalid_argument("falsification: global_share must lie in (0, 1]");
  }
  plan.check(model);
  (void)specs::Spec::parse(spec, model.build(model.defaults()));
  SearchSpace space = search_space(model, plan);
  space.centre.seed = options.seed;  // one noise realisation for every evaluation: a deterministic objective
  if (space.axes.empty()) {
    throw std::invalid_argument("falsification: nothing to search: every parameter and input value of model '" +
                                model.name + "' is fixed (give ranges in the plan)");
  }
  ModelFalsificationResult result;
  result.spec = spec;
  for (const auto& a : space.axes) result.dimensions.push_back(a.name);
  const auto robustness = [&](const RunDraw& d) {
    return run_model(model, d, {spec}, options.end_time_s).outcomes.front().robustness;
  };
  result.nominal_robustness = robustness(space.centre);
  result.best_robustness = kInf;
  result.best = space.centre;

  int stop_at = options.evaluations;
  std::vector<double> u_of_best(space.axes.size(), 0.5);
  auto evaluate = [&](const std::vector<double>& u) {
    if (result.evaluations >= stop_at) throw nlopt::forced_stop();
    const RunDraw d = space.at(u);
    const double r = robustness(d);
    result.history.push_back(r);
    ++result.evaluations;
    if (r < result.best_robustness) {
      result.best_robustness = r;
      result.best = d;
      u_of_best = u;
    }
    if (r == -kInf) throw nlopt::forced_stop();  // nothing can be lower
    return std::clamp(r, -kLarge, kLarge);
  };
  const int n = static_cast<int>(space.axes.size());
  const int budget = options.evaluations;
  const int global_budget =
      std::clamp(static_cast<int>(std::lround(options.global_share * budget)), std::min(budget, n + 1), budget);
  const auto population = static_cast<unsigned>(std::clamp(global_budget / 2, n + 1, 10 * (n + 1)));
  std::vector<double> u(space.axes.size(), 0.5);
  nlopt::srand(options.seed);
  stop_at = global_budget;
  minimise_on_unit_cube(nlopt::GN_CRS2_LM, u, global_budget, 0.0, evaluate, population);
  result.global_evaluations = result.evaluations;
  stop_at = budget;
  if (result.evaluations < budget && result.best_robustness != -kInf) {
    std::vector<double> best = u_of_best;
    minimise_on_unit_cube(nlopt::LN_COBYLA, best, budget - result.evaluations, 0.05, evaluate);
  }
  if (options.minimise_dimension && result.best_robustness < 0.0) {
    const auto axis = std::find(result.dimensions.begin(), result.dimensions.end(), *options.minimise_dimension);
    if (axis == result.dimensions.end()) {
      std::string list;
      for (const auto& d : result.dimensions) list += (list.empty() ? "" : ", ") + d;
      throw std::invalid_argument("falsification: no searched dimension '" + *options.minimise_dimension +
                                  "'; the dimensions are: " + list);
    }
    const auto k = static_cast<std::size_t>(axis - result.dimensions.begin());
    const Axis& a = space.axes[k];
    ViolationBoundary b;
    b.dimension = *options.minimise_dimension;
    std::vector<double> u = u_of_best;
    double lo = 0.0;  // in u; satisfied there unless the lower end already violates
    double hi = u_of_best[k];
    b.draw = result.best;
    b.robustness = result.best_robustness;
    u[k] = 0.0;
    const double at_lower = robustness(space.at(u));
    ++b.evaluations;
    if (at_lower < 0.0) {
      hi = 0.0;
      b.draw = space.at(u);
      b.robustness = at_lower;
    } else {
      while (b.evaluations < options.boundary_evaluations) {
        u[k] = 0.5 * (lo + hi);
        const RunDraw d = space.at(u);
        const double r = robustness(d);
        ++b.evaluations;
        if (r < 0.0) {
          hi = u[k];
          b.draw = d;
          b.robustness = r;
        } else {
          lo = u[k];
        }
      }
    }
    b.violating = a.lo + hi * (a.hi - a.lo);
    b.holding = a.lo + (at_lower < 0.0 ? hi : lo) * (a.hi - a.lo);
    result.boundary = std::move(b);
  }
  return result;
}

}  // namespace trady
