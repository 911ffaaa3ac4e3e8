#pragma once
// A two-location automaton to bind specs to, and hand-made runs of it.

#include <vector>

#include "trady/automata/builder.hpp"
#include "trady/specs/spec.hpp"

namespace trady::specs::testing {

/// Locations "a" (x, y) and "b" (x); edge a → b labelled "go"; discrete variable "d".
inline HybridAutomaton two_locations() {
  AutomatonBuilder b("pair");
  b.location("a").states({"x", "y"}).flow([](double, ConstStateRef, StateRef xdot) { xdot.setZero(); });
  b.location("b").states({"x"}).flow([](double, ConstStateRef, StateRef xdot) { xdot.setZero(); });
  b.edge("a", "b").on("go").when(Predicate::component_at_least("x ≥ 1", 0, 1.0)).reset([](double, ConstStateRef x) {
    return StateVector(StateVector::Constant(1, x[0]));
  });
  b.discrete({"d"}, StateVector::Zero(1));
  b.initial("a", StateVector::Zero(2));
  return b.build();
}

/// A hand-made run: samples own their states.
struct HandRun {
  std::vector<StateVector> states;
  std::vector<StateVector> discretes;
  std::vector<SpecSample> samples;

  void add(double t, LocationId location, StateVector x, double d = 0.0, int edge = -1) {
    states.push_back(std::move(x));
    discretes.push_back(StateVector::Constant(1, d));
    samples.push_back({t, location, nullptr, nullptr, edge});
  }
  /// Points the samples at the states (after the last add).
  const std::vector<SpecSample>& finish() {
    for (std::size_t i = 0; i < samples.size(); ++i) {
      samples[i].state = &states[i];
      samples[i].discrete = &discretes[i];
    }
    return samples;
  }
};

inline StateVector vec(std::initializer_list<double> v) {
  StateVector x(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double e : v) x[i++] = e;
  return x;
}

}  // namespace trady::specs::testing
