#include "trady/verification/model_campaign.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "model_inputs.hpp"
#include "trady/automata/names.hpp"
#include "trady/automata/simulator.hpp"
#include "trady/automata/text_format.hpp"
#include "trady/specs/spec.hpp"

namespace trady {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kInf = std::numeric_limits<double>::infinity();

void require(bool condition, const std::string& message) {
  if (!condition) throw std::invalid_argument(message);
}

std::string range_text(double lo, double hi) { return "[" + format_number(lo) + ", " + format_number(hi) + "]"; }

const InputSpec& declared_input(const AutomatonInterface& declarations, const std::string& name, const Model& model) {
  const int k = declarations.input_index(name);
  if (k < 0) {
    std::vector<std::string> known;
    for (const auto& i : declarations.inputs) known.push_back(i.name);
    throw std::invalid_argument("model '" + model.name + "' declares no input '" + name + "'" +
                                did_you_mean(name, known) + "; its inputs are: " + list_names(known));
  }
  return declarations.inputs[static_cast<std::size_t>(k)];
}

const Distribution* named(const std::map<std::string, Distribution>& m, const std::string& name) {
  const auto it = m.find(name);
  return it == m.end() ? nullptr : &it->second;
}

Distribution default_for(const ParameterSpec& p) {
  return p.min == p.max ? Distribution::fixed(p.default_value) : Distribution::uniform(p.min, p.max);
}

}  // namespace

double Distribution::draw(SplitMix64& g, double lo, double hi) const {
  switch (kind) {
    case Kind::kFixed:
      return a;
    case Kind::kUniform:
      return std::clamp(g.uniform(a, b), lo, hi);
    case Kind::kNormal:
      for (int k = 0; k < 1000; ++k) {  // truncated: redraw outside the range
        const double v = a + b * g.normal();
        if (v >= lo && v <= hi) return v;
      }
      return std::clamp(a, lo, hi);
  }
  return a;
}

std::pair<double, double> Distribution::search_range(double lo, double hi) const {
  switch (kind) {
    case Kind::kFixed:
      return {a, a};
    case Kind::kUniform:
      return {std::max(a, lo), std::min(b, hi)};
    case Kind::kNormal:
      return {lo, hi};
  }
  return {a, a};
}

std::string Distribution::to_string() const {
  switch (kind) {
    case Kind::kFixed:
      return "fixed(" + format_number(a) + ")";
    case Kind::kUniform:
      return "uniform(" + format_number(a) + ", " + format_number(b) + ")";
    case Kind::kNormal:
      return "normal(" + format_number(a) + ", " + format_number(b) + ")";
  }
  return "";
}

void Distribution::check(const std::string& what, double lo, double hi) const {
  const std::string where = what + " " + to_string() + ": ";
  require(std::isfinite(a) && std::isfinite(b), where + "its numbers must be finite");
  switch (kind) {
    case Kind::kFixed:
      require(a >= lo && a <= hi, where + "the value lies outside the declared range " + range_text(lo, hi));
      return;
    case Kind::kUniform:
      require(a <= b, where + "the lower end is above the upper end");
      require(a >= lo && b <= hi, where + "the interval reaches outside the declared range " + range_text(lo, hi));
      return;
    case Kind::kNormal:
      require(b > 0.0, where + "the standard deviation must be > 0");
      require(a >= lo && a <= hi, where + "the mean lies outside the declared range " + range_text(lo, hi));
      return;
  }
}

void CampaignPlan::check(const Model& model) const {
  for (const auto& [name, d] : parameters) {
    const ParameterSpec& p = model.parameters[model.parameter_index(name)];
    d.check("parameter '" + name + "'", p.min, p.max);
  }
  if (inputs.empty()) return;
  const HybridAutomaton automaton = model.build(model.defaults());
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    const InputDraw& in = inputs[k];
    const InputSpec& spec = declared_input(automaton.declarations(), in.input, model);
    in.time_s.check("input " + std::to_string(k) + " ('" + in.input + "') time_s", 0.0, kInf);
    for (const auto& [name, d] : in.arguments) {
      const auto p = std::find_if(spec.parameters.begin(), spec.parameters.end(),
                                  [&](const ParameterSpec& q) { return q.name == name; });
      if (p == spec.parameters.end()) {
        std::vector<std::string> known;
        for (const auto& q : spec.parameters) known.push_back(q.name);
        throw std::invalid_argument("input '" + in.input + "' has no argument '" + name + "'" +
                                    did_you_mean(name, known) + "; its arguments are: " + list_names(known));
      }
      d.check("input " + std::to_string(k) + " ('" + in.input + "') argument '" + name + "'", p->min, p->max);
    }
  }
}

namespace detail {

std::vector<InputSpec> model_inputs(const Model& model, const CampaignPlan& plan) {
  if (plan.inputs.empty()) return {};
  return model.build(model.defaults()).declarations().inputs;
}

RunDraw draw_with(const Model& model, const CampaignPlan& plan, const std::vector<InputSpec>& inputs,
                  std::uint64_t seed, long index) {
  SplitMix64 g(campaign_run_key(seed, index));
  RunDraw d;
  // The order of the draws is part of the campaign's definition: parameters in declaration order,
  // then each input's time and its arguments in declaration order.
  for (const ParameterSpec& p : model.parameters) {
    const Distribution* dist = named(plan.parameters, p.name);
    d.parameters.push_back((dist != nullptr ? *dist : default_for(p)).draw(g, p.min, p.max));
  }
  for (const InputDraw& in : plan.inputs) {
    const auto spec =
        std::find_if(inputs.begin(), inputs.end(), [&](const InputSpec& s) { return s.name == in.input; });
    InputEvent e;
    e.input = in.input;
    e.time_s = in.time_s.draw(g, 0.0, kInf);
    for (const ParameterSpec& p : spec->parameters) {
      const Distribution* dist = named(in.arguments, p.name);
      e.arguments.push_back((dist != nullptr ? *dist : default_for(p)).draw(g, p.min, p.max));
    }
    d.inputs.push_back(std::move(e));
  }
  std::stable_sort(d.inputs.begin(), d.inputs.end(),
                   [](const InputEvent& a, const InputEvent& b) { return a.time_s < b.time_s; });
  d.seed = g.next();
  return d;
}

}  // namespace detail

RunDraw draw_run(const Model& model, const CampaignPlan& plan, std::uint64_t seed, long index) {
  plan.check(model);
  return detail::draw_with(model, plan, detail::model_inputs(model, plan), seed, index);
}

ModelRun run_model(const Model& model, const RunDraw& draw, const std::vector<std::string>& specs,
                   std::optional<double> end_time_s, bool keep_trace) {
  model.check_values(draw.parameters);
  const HybridAutomaton automaton = model.build(draw.parameters);
  SimulationOptions options = model.options(draw.parameters);
  if (end_time_s) options.end_time_s = *end_time_s;
  ModelRun run;
  run.draw = draw;
  InputTimeline inputs = model.base_inputs ? model.base_inputs(draw.parameters) : InputTimeline{};
  inputs.insert(inputs.end(), draw.inputs.begin(), draw.inputs.end());
  std::stable_sort(inputs.begin(), inputs.end(),
                   [](const InputEvent& a, const InputEvent& b) { return a.time_s < b.time_s; });
  ExecutionContext context = ExecutionContext::initial(automaton, draw.seed);
  context.time_s = options.start_time_s;
  run.result = Simulator(automaton, options).run(context, inputs);
  for (const auto& text : specs) {
    const specs::SpecEvaluation e = specs::evaluate(specs::Spec::parse(text, automaton), run.result);
    run.outcomes.push_back({e.robustness, e.satisfied, e.witness_time_s});
  }
  if (!keep_trace) std::vector<TraceSample>().swap(run.result.trace);
  return run;
}

ModelCampaignResult run_model_campaign(const Model& model, const std::vector<std::string>& specs,
                                       const CampaignPlan& plan, const ModelCampaignOptions& options) {
  require(options.runs >= 1, "campaign: runs must be ≥ 1 (got " + std::to_string(options.runs) + ")");
  require(options.jobs >= 0, "campaign: jobs must be ≥ 0 (got " + std::to_string(options.jobs) + ")");
  require(options.confidence > 0.0 && options.confidence < 1.0, "campaign: confidence must lie in (0, 1)");
  require(!specs.empty(), "campaign: give at least one spec (--spec 'FORMULA' or --spec-file FILE)");
  plan.check(model);
  {
    const HybridAutomaton automaton = model.build(model.defaults());
    for (const auto& text : specs) (void)specs::Spec::parse(text, automaton);  // bad specs fail before any run
  }
  const std::vector<InputSpec> inputs = detail::model_inputs(model, plan);

  ModelCampaignResult result;
  result.model = model.name;
  result.specs = specs;
  result.seed = options.seed;
  result.runs = options.runs;
  std::vector<std::optional<ModelRunRecord>> slots(static_cast<std::size_t>(options.runs));
  std::atomic<long> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex lock;
  long done = 0;
  const auto start = Clock::now();
  const auto worker = [&] {
    for (;;) {
      if (failed || (options.stop_requested && options.stop_requested())) return;
      const long i = next++;
      if (i >= options.runs) return;
      try {
        const auto t0 = Clock::now();
        ModelRunRecord r;
        r.index = i;
        r.draw = detail::draw_with(model, plan, inputs, options.seed, i);
        ModelRun run = run_model(model, r.draw, specs, options.end_time_s);
        r.status = run.result.status;
        r.message = run.result.message;
        r.final_time_s = run.result.final_time_s;
        r.jumps = run.result.events.size();
        r.outcomes = std::move(run.outcomes);
        r.wall_time_s = std::chrono::duration<double>(Clock::now() - t0).count();
        slots[static_cast<std::size_t>(i)] = std::move(r);
        const std::lock_guard<std::mutex> guard(lock);
        ++done;
        if (options.progress) options.progress(done, options.runs);
      } catch (...) {
        const std::lock_guard<std::mutex> guard(lock);
        if (!error) error = std::current_exception();
        failed = true;
        return;
      }
    }
  };
  const long hardware = std::max(1L, static_cast<long>(std::thread::hardware_concurrency()));
  const long jobs = std::min(options.runs, options.jobs == 0 ? hardware : static_cast<long>(options.jobs));
  std::vector<std::thread> threads;
  for (long k = 1; k < jobs; ++k) threads.emplace_back(worker);
  worker();
  for (auto& t : threads) t.join();
  if (error) std::rethrow_exception(error);
  result.wall_time_s = std::chrono::duration<double>(Clock::now() - start).count();

  for (auto& s : slots) {
    if (s) result.records.push_back(std::move(*s));
  }
  result.interrupted = static_cast<long>(result.records.size()) < options.runs;
  for (std::size_t k = 0; k < specs.size(); ++k) {
    SpecSummary s;
    s.spec = specs[k];
    s.worst_robustness = kInf;
    std::vector<bool> outcomes;
    for (const auto& r : result.records) {
      const SpecOutcome& o = r.outcomes[k];
      outcomes.push_back(o.satisfied);
      s.satisfied += o.satisfied ? 1 : 0;
      if (s.worst_run < 0 || o.robustness < s.worst_robustness) {
        s.worst_robustness = o.robustness;
        s.worst_run = r.index;
      }
    }
    s.runs = static_cast<long>(outcomes.size());
    s.wilson = wilson_interval(s.satisfied, s.runs, options.confidence);
    s.clopper_pearson = clopper_pearson_interval(s.satisfied, s.runs, options.confidence);
    if (options.sprt) {
      s.sprt =
          sprt_at_least(outcomes, options.sprt->theta, options.sprt->delta, options.sprt->alpha, options.sprt->beta);
    }
    result.summaries.push_back(std::move(s));
  }
  return result;
}

}  // namespace trady
