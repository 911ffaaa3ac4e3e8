#include "trady/verification/model_properties.hpp"

#include <rapidcheck.h>
#include <algorithm>
#include <ostream>
#include <stdexcept>

#include "trady/automata/text_format.hpp"
#include "trady/specs/spec.hpp"

namespace trady {
namespace {

constexpr int kSteps = 1000000;  // resolution of a generated real value

// A value in [lo, hi] that shrinks towards `centre` (which lies in the range). RapidCheck's inRange
// draws near its lower end at small sizes and shrinks towards it: the draw is made at the nominal
// size (the whole range from the first case on), and k ≥ 0 is zig-zagged onto ±j: 0, +1, −1, …
double value_near(double centre, double lo, double hi) {
  if (lo == hi) return lo;
  const int k = *rc::gen::resize(rc::kNominalSize, rc::gen::inRange(0, 2 * kSteps + 1));
  const int j = k % 2 == 1 ? (k + 1) / 2 : -(k / 2);
  const double span = j >= 0 ? hi - centre : centre - lo;
  return std::clamp(centre + (static_cast<double>(j) / kSteps) * span, lo, hi);
}

}  // namespace

// How RapidCheck shows a generated input in a counterexample.
void showValue(const InputEvent& e, std::ostream& os) {
  os << e.input << "(";
  for (std::size_t i = 0; i < e.arguments.size(); ++i) os << (i > 0 ? ", " : "") << format_number(e.arguments[i]);
  os << ") at " << format_number(e.time_s) << " s";
}

ModelPropertyResult check_model_properties(const Model& model, const std::vector<std::string>& specs,
                                           const ModelPropertyOptions& options) {
  if (specs.empty()) throw std::invalid_argument("properties: give at least one spec (--spec or --spec-file)");
  if (options.max_inputs < 0) throw std::invalid_argument("properties: max_inputs must be ≥ 0");
  const HybridAutomaton nominal = model.build(model.defaults());
  for (const auto& text : specs) (void)specs::Spec::parse(text, nominal);
  const std::vector<InputSpec> inputs = nominal.declarations().inputs;
  const double end_time_s = options.end_time_s ? *options.end_time_s : model.options(model.defaults()).end_time_s;

  ModelPropertyResult result;
  const auto property = [&] {
    RunDraw draw;
    for (const ParameterSpec& p : model.parameters) {
      draw.parameters.push_back(options.vary_parameters ? value_near(p.default_value, p.min, p.max) : p.default_value);
    }
    if (!inputs.empty() && options.max_inputs > 0) {
      // A container, so that shrinking removes any input (not only the last drawn).
      const auto event = rc::gen::exec([&] {
        InputEvent e;
        const InputSpec& spec = inputs[*rc::gen::inRange<std::size_t>(0, inputs.size())];
        e.input = spec.name;
        e.time_s = value_near(0.0, 0.0, end_time_s);
        for (const ParameterSpec& p : spec.parameters) e.arguments.push_back(value_near(p.default_value, p.min, p.max));
        return e;
      });
      draw.inputs = *rc::gen::container<std::vector<InputEvent>>(event);
      if (draw.inputs.size() > static_cast<std::size_t>(options.max_inputs)) draw.inputs.resize(options.max_inputs);
    }
    std::stable_sort(draw.inputs.begin(), draw.inputs.end(),
                     [](const InputEvent& a, const InputEvent& b) { return a.time_s < b.time_s; });
    draw.seed = *rc::gen::arbitrary<std::uint64_t>();
    const ModelRun run = run_model(model, draw, specs, options.end_time_s);
    for (std::size_t k = 0; k < specs.size(); ++k) {
      if (!run.outcomes[k].satisfied) {
        // Every failing case RapidCheck accepts while shrinking passes here; the last is the shrunk one.
        result.counterexample = draw;
        result.failed_spec = k;
        result.counterexample_robustness = run.outcomes[k].robustness;
        RC_FAIL("spec " + std::to_string(k + 1) + " '" + specs[k] + "' fails with robustness " +
                format_number(run.outcomes[k].robustness) + " at t = " + format_number(run.outcomes[k].witness_time_s) +
                " s");
      }
    }
  };
  result.check = check_property(property, options.check);
  if (result.check.verdict != PropertyCheckResult::Verdict::kFailed) result.counterexample.reset();
  return result;
}

}  // namespace trady
