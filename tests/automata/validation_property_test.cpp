// Generated malformed automata are rejected, each with a message that names the culprit.

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "trady/automata/hybrid_automaton.hpp"
#include "trady/automata/validation.hpp"

namespace trady {
namespace {

// A valid chain of n locations l0 → l1 → … with random dimensions and dimension-correct resets.
AutomatonSpec valid_chain(const std::vector<int>& dims) {
  AutomatonSpec spec;
  spec.name = "chain";
  for (std::size_t i = 0; i < dims.size(); ++i) {
    Location loc;
    loc.name = "l" + std::to_string(i);
    loc.dimension = dims[i];
    loc.flow = [](double, ConstStateRef, ConstStateRef, StateRef xdot) { xdot.setZero(); };
    spec.locations.push_back(std::move(loc));
  }
  for (std::size_t i = 0; i + 1 < dims.size(); ++i) {
    EdgeSpec e;
    e.source = "l" + std::to_string(i);
    e.target = "l" + std::to_string(i + 1);
    e.edge.label = "e" + std::to_string(i);
    const int n = dims[i + 1];
    e.edge.reset = [n](double, ConstStateRef, StateRef) { return StateVector::Zero(n).eval(); };
    e.edge.guard = Predicate::component_at_least("x0 ≥ 1", 0, 1.0);
    spec.edges.push_back(std::move(e));
  }
  spec.initial_location = "l0";
  spec.initial_state = StateVector::Zero(dims[0]);
  return spec;
}

bool mentions(const std::vector<ValidationProblem>& problems, const std::string& culprit, const std::string& text) {
  for (const auto& p : problems) {
    if (p.culprit.find(culprit) != std::string::npos && p.message.find(text) != std::string::npos) return true;
  }
  return false;
}

std::string show(const std::vector<ValidationProblem>& problems) {
  std::string s;
  for (const auto& p : problems) s += p.culprit + ": " + p.message + "\n";
  return s;
}

auto gen_dims() { return rc::gen::container<std::vector<int>>(*rc::gen::inRange(2, 7), rc::gen::inRange(1, 6)); }

RC_GTEST_PROP(ValidationProperty, ValidChainsAreAccepted, ()) {
  const auto dims = *gen_dims();
  const auto problems = validate(valid_chain(dims));
  RC_ASSERT(problems.empty());
  const HybridAutomaton h = HybridAutomaton::from_spec(valid_chain(dims));
  RC_ASSERT(h.location_count() == dims.size());
}

RC_GTEST_PROP(ValidationProperty, DuplicateLocationIsNamed, ()) {
  const auto dims = *gen_dims();
  AutomatonSpec spec = valid_chain(dims);
  const std::size_t i = *rc::gen::inRange<std::size_t>(0, dims.size());
  Location copy = spec.locations[i];
  spec.locations.push_back(copy);
  const auto problems = validate(spec);
  RC_ASSERT(mentions(problems, "location '" + copy.name + "'", "declared twice"));
}

RC_GTEST_PROP(ValidationProperty, WrongResetDimensionIsNamed, ()) {
  const auto dims = *gen_dims();
  AutomatonSpec spec = valid_chain(dims);
  const std::size_t i = *rc::gen::inRange<std::size_t>(0, spec.edges.size());
  const int wrong = dims[i + 1] + *rc::gen::inRange(1, 4);
  spec.edges[i].edge.reset = [wrong](double, ConstStateRef, StateRef) { return StateVector::Zero(wrong).eval(); };
  const auto problems = validate(spec);
  RC_LOG() << show(problems);
  RC_ASSERT(mentions(problems, "edge 'e" + std::to_string(i) + "'", "reset returns " + std::to_string(wrong)));
  RC_ASSERT(problems.size() == 1u);
}

RC_GTEST_PROP(ValidationProperty, MissingFlowIsNamed, ()) {
  const auto dims = *gen_dims();
  AutomatonSpec spec = valid_chain(dims);
  const std::size_t i = *rc::gen::inRange<std::size_t>(0, dims.size());
  spec.locations[i].flow = nullptr;
  const auto problems = validate(spec);
  RC_ASSERT(problems.size() == 1u);
  RC_ASSERT(mentions(problems, "location 'l" + std::to_string(i) + "'", "has no flow"));
}

RC_GTEST_PROP(ValidationProperty, UnknownTargetIsNamed, ()) {
  const auto dims = *gen_dims();
  AutomatonSpec spec = valid_chain(dims);
  const std::size_t i = *rc::gen::inRange<std::size_t>(0, spec.edges.size());
  spec.edges[i].target = "ghost";
  const auto problems = validate(spec);
  RC_ASSERT(mentions(problems, "edge 'e" + std::to_string(i) + "'", "target location 'ghost' is unknown"));
}

RC_GTEST_PROP(ValidationProperty, GuardArityMismatchIsNamed, ()) {
  const auto dims = *gen_dims();
  AutomatonSpec spec = valid_chain(dims);
  const std::size_t i = *rc::gen::inRange<std::size_t>(0, spec.edges.size());
  const int arity = dims[i] + *rc::gen::inRange(1, 3);
  spec.edges[i].edge.guard.with_arity(arity);
  const auto problems = validate(spec);
  RC_ASSERT(mentions(problems, "edge 'e" + std::to_string(i) + "'",
                     "written for states of dimension " + std::to_string(arity)));
}

RC_GTEST_PROP(ValidationProperty, MissingInitialLocationIsNamed, ()) {
  AutomatonSpec spec = valid_chain(*gen_dims());
  spec.initial_location.reset();
  const auto problems = validate(spec);
  RC_ASSERT(problems.size() == 1u);
  RC_ASSERT(mentions(problems, "automaton 'chain'", "no initial location"));
  RC_ASSERT_THROWS_AS(HybridAutomaton::from_spec(spec), InvalidAutomaton);
}

}  // namespace
}  // namespace trady
