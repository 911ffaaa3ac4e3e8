#include "trady/automata/validation.hpp"

#include <map>
#include <sstream>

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

void check_predicate_arity(const Predicate& p, int dimension, const std::string& what, const std::string& culprit,
                           std::vector<ValidationProblem>& out) {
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

}  // namespace

InvalidAutomaton::InvalidAutomaton(const std::string& automaton_name, std::vector<ValidationProblem> problems)
    : std::invalid_argument(join_problems(automaton_name, problems)), problems_(std::move(problems)) {}

std::vector<ValidationProblem> validate(const AutomatonSpec& spec) {
  std::vector<ValidationProblem> out;
  if (spec.locations.empty()) {
    out.push_back({"automaton '" + spec.name + "'", "has no locations; declare one with location(name)"});
  }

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
    } else if (!loc.state_names.empty() && static_cast<int>(loc.state_names.size()) != loc.dimension) {
      out.push_back({culprit, "has " + std::to_string(loc.state_names.size()) + " state names for dimension " +
                                  std::to_string(loc.dimension)});
    }
    if (!loc.flow) out.push_back({culprit, "has no flow; set one with flow(f)"});
    if (loc.dimension > 0) check_predicate_arity(loc.invariant, loc.dimension, "invariant", culprit, out);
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
    check_predicate_arity(e.edge.guard, src->dimension, "guard", culprit, out);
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

  if (spec.initial_discrete.size() != static_cast<Eigen::Index>(spec.discrete_names.size())) {
    out.push_back({"discrete variables", std::to_string(spec.discrete_names.size()) + " names but " +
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
  return out;
}

}  // namespace trady
