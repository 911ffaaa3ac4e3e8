#include "trady/automata/validation.hpp"

#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "trady/automata/names.hpp"

namespace trady {
namespace {

std::string join_problems(const std::string& name, const std::vector<ValidationProblem>& problems) {
  std::ostringstream out;
  out << "automaton '" << name << "' is malformed (" << problems.size() << " problem"
      << (problems.size() == 1 ? "" : "s") << "):";
  for (const auto& p : problems) out << "\n  - " << p.culprit << ": " << p.message;
  return out.str();
}

std::string edge_culprit(const EdgeSpec& e) {
  return "edge '" + e.edge.label + "' (" + e.source + " → " + e.target + ")";
}

void check_predicate_arity(const Predicate& p, int dimension, int discrete_count, const std::string& what,
                           const std::string& culprit, std::vector<ValidationProblem>& out) {
  if (p.minimum_discrete() > discrete_count) {
    out.push_back({culprit, what + " '" + p.describe() + "' reads discrete variable " +
                                std::to_string(p.minimum_discrete() - 1) + " but the automaton declares " +
                                std::to_string(discrete_count) + "; declare them with discrete(...)"});
  }
  if (p.arity() && *p.arity() != dimension) {
    out.push_back({culprit, what + " '" + p.describe() + "' is written for states of dimension " +
                                std::to_string(*p.arity()) + " but the location has dimension " +
                                std::to_string(dimension)});
  }
  if (p.minimum_dimension() > dimension) {
    out.push_back({culprit, what + " '" + p.describe() + "' reads state component " +
                                std::to_string(p.minimum_dimension() - 1) + " but the location has dimension " +
                                std::to_string(dimension)});
  }
}

void check_parameter(const ParameterSpec& p, const std::string& culprit, std::vector<ValidationProblem>& out) {
  const std::string what = culprit + " parameter '" + p.name + "'";
  if (p.name.empty()) out.push_back({culprit, "has a parameter with an empty name"});
  if (!(std::isfinite(p.min) && std::isfinite(p.max) && p.min <= p.max)) {
    out.push_back({what, "has the range [" + std::to_string(p.min) + ", " + std::to_string(p.max) +
                             "]; give finite bounds with min ≤ max"});
  } else if (!(p.default_value >= p.min && p.default_value <= p.max)) {
    out.push_back({what, "has the default " + std::to_string(p.default_value) + " outside its range [" +
                             std::to_string(p.min) + ", " + std::to_string(p.max) + "]"});
  }
}

// Declared inputs, actions and parameters: unique names, sane ranges, an action for every input,
// and every emitted action declared.
void check_declarations(const AutomatonSpec& spec, std::vector<ValidationProblem>& out) {
  const AutomatonInterface& d = spec.declarations;
  std::set<std::string> names;
  for (const InputSpec& input : d.inputs) {
    const std::string culprit = "input '" + input.name + "'";
    if (input.name.empty()) out.push_back({"input #" + std::to_string(names.size()), "has an empty name"});
    if (!names.insert("input " + input.name).second) out.push_back({culprit, "is declared twice"});
    if (!input.apply) out.push_back({culprit, "has no action; give it one with apply(...)"});
    std::set<std::string> parameters;
    for (const ParameterSpec& p : input.parameters) {
      check_parameter(p, culprit, out);
      if (!parameters.insert(p.name).second) out.push_back({culprit, "declares parameter '" + p.name + "' twice"});
    }
  }
  for (const ParameterSpec& p : d.parameters) {
    check_parameter(p, "automaton '" + spec.name + "'", out);
    if (!names.insert("parameter " + p.name).second) {
      out.push_back({"parameter '" + p.name + "'", "is declared twice"});
    }
  }
  std::vector<std::string_view> declared;
  for (const ActionSpec& a : d.actions) {
    if (a.name.empty()) out.push_back({"automaton '" + spec.name + "'", "declares an action with an empty name"});
    if (!names.insert("action " + a.name).second) out.push_back({"action '" + a.name + "'", "is declared twice"});
    declared.push_back(a.name);
  }
  auto check_emitted = [&](const std::string& action, const std::string& culprit) {
    if (d.action_index(action) >= 0) return;
    out.push_back({culprit, "emits action '" + action +
                                "', which the automaton does not declare; declare it with "
                                "AutomatonBuilder::action(\"" +
                                action + "\", \"what it commands\")" + did_you_mean(action, declared)});
  };
  for (const auto& loc : spec.locations) {
    for (const std::string& a : loc.entry_actions) check_emitted(a, "location '" + loc.name + "' (entry)");
  }
  for (const auto& e : spec.edges) {
    for (const std::string& a : e.edge.actions) check_emitted(a, edge_culprit(e));
  }
}

}  // namespace

InvalidAutomaton::InvalidAutomaton(const std::string& automaton_name, std::vector<ValidationProblem> problems)
    : std::invalid_argument(join_problems(automaton_name, problems)), problems_(std::move(problems)) {}

std::vector<ValidationProblem> validate(const AutomatonSpec& spec) {
  std::vector<ValidationProblem> out;
  if (spec.locations.empty()) {
    out.push_back({"automaton '" + spec.name + "'", "has no locations; declare one with location(name)"});
  }

  const int discrete_count = static_cast<int>(spec.initial_discrete.size());
  std::map<std::string, const Location*> by_name;
  for (const auto& loc : spec.locations) {
    const std::string culprit = "location '" + loc.name + "'";
    if (loc.name.empty()) out.push_back({"location #" + std::to_string(by_name.size()), "has an empty name"});
    if (!by_name.emplace(loc.name, &loc).second) {
      out.push_back({culprit, "is declared twice; location names must be unique"});
      continue;
    }
    if (loc.dimension <= 0) {
      out.push_back({culprit, "has state dimension " + std::to_string(loc.dimension) +
                                  "; declare its states with states({...}) or dimension(n ≥ 1)"});
    } else if (!loc.layout.empty() && loc.layout.dimension() != loc.dimension) {
      out.push_back({culprit, "has a state layout of " + std::to_string(loc.layout.dimension()) +
                                  " components for dimension " + std::to_string(loc.dimension)});
    }
    if (!loc.flow) out.push_back({culprit, "has no flow; set one with flow(f)"});
    if (loc.dimension > 0)
      check_predicate_arity(loc.invariant, loc.dimension, discrete_count, "invariant", culprit, out);
  }

  auto lookup = [&](const std::string& name) -> const Location* {
    auto it = by_name.find(name);
    return it == by_name.end() ? nullptr : it->second;
  };
  auto known_names = [&]() {
    std::string names;
    for (const auto& [n, _] : by_name) names += (names.empty() ? "" : ", ") + n;
    return names.empty() ? std::string("none") : names;
  };

  if (!spec.initial_location) {
    out.push_back({"automaton '" + spec.name + "'", "has no initial location; call initial(location, x0)"});
  } else if (const Location* init = lookup(*spec.initial_location); init == nullptr) {
    out.push_back(
        {"initial location '" + *spec.initial_location + "'", "is unknown; known locations: " + known_names()});
  } else if (init->dimension > 0 && spec.initial_state.size() != init->dimension) {
    out.push_back({"initial state", "has " + std::to_string(spec.initial_state.size()) + " components but location '" +
                                        init->name + "' has dimension " + std::to_string(init->dimension)});
  }

  for (const auto& e : spec.edges) {
    const std::string culprit = edge_culprit(e);
    const Location* src = lookup(e.source);
    const Location* dst = lookup(e.target);
    if (src == nullptr)
      out.push_back({culprit, "source location '" + e.source + "' is unknown; known: " + known_names()});
    if (dst == nullptr)
      out.push_back({culprit, "target location '" + e.target + "' is unknown; known: " + known_names()});
    if (src == nullptr || dst == nullptr || src->dimension <= 0 || dst->dimension <= 0) continue;
    check_predicate_arity(e.edge.guard, src->dimension, discrete_count, "guard", culprit, out);
    if (!e.edge.reset) {
      if (src->dimension != dst->dimension) {
        out.push_back({culprit, "has no reset but goes from dimension " + std::to_string(src->dimension) +
                                    " to dimension " + std::to_string(dst->dimension) + "; give it a reset returning " +
                                    std::to_string(dst->dimension) + " components"});
      }
      continue;
    }
    // Probe the reset once at the zero state to check its output dimension.
    StateVector probe = StateVector::Zero(src->dimension);
    StateVector discrete = spec.initial_discrete;
    try {
      const StateVector image = e.edge.reset(0.0, probe, discrete);
      if (image.size() != dst->dimension) {
        out.push_back({culprit, "reset returns " + std::to_string(image.size()) + " components but target '" +
                                    e.target + "' has dimension " + std::to_string(dst->dimension)});
      }
    } catch (const std::exception& ex) {
      out.push_back({culprit, std::string("reset threw when probed at the zero state: ") + ex.what() +
                                  " (resets must accept any state of the source dimension)"});
    }
  }

  if (spec.initial_discrete.size() != spec.discrete_layout.dimension()) {
    out.push_back({"discrete variables", std::to_string(spec.discrete_layout.dimension()) + " names but " +
                                             std::to_string(spec.initial_discrete.size()) + " initial values"});
  }
  for (const auto& te : spec.time_events) {
    const std::string culprit = "time event '" + te.name + "'";
    if (!(te.period_s > 0.0)) {
      out.push_back({culprit, "has period " + std::to_string(te.period_s) + " s; the period must be > 0"});
    }
    if (!(te.phase_s >= 0.0)) out.push_back({culprit, "has a negative phase; it must be ≥ 0"});
    if (!te.action) out.push_back({culprit, "has no action"});
  }
  check_declarations(spec, out);
  return out;
}

}  // namespace trady
