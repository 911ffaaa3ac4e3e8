#pragma once
// Validation of an automaton description: every problem named, before anything runs.

#include <stdexcept>
#include <string>
#include <vector>

#include "trady/automata/automaton_spec.hpp"

namespace trady {

/// One thing wrong with a description, and what to do about it.
struct ValidationProblem {
  std::string culprit;  ///< e.g. "location 'falling'", "edge 'bounce' (falling → falling)"
  std::string message;  ///< what is wrong and how to fix it
};

/// Thrown by AutomatonBuilder::build and HybridAutomaton::from_spec; what() lists every problem.
class InvalidAutomaton : public std::invalid_argument {
 public:
  InvalidAutomaton(const std::string& automaton_name, std::vector<ValidationProblem> problems);
  [[nodiscard]] const std::vector<ValidationProblem>& problems() const { return problems_; }

 private:
  std::vector<ValidationProblem> problems_;
};

/// Checks a description: no locations, duplicate or unknown location names, non-positive
/// dimensions, state-name count, missing flow, missing or unknown initial location, initial state
/// of the wrong size, guard or invariant of the wrong arity, a missing reset between locations of
/// different dimension, a reset whose output has the wrong dimension for its target (probed once at
/// a zero state), discrete-variable sizes, time-event periods.
/// @return every problem found (empty when the description is valid).
std::vector<ValidationProblem> validate(const AutomatonSpec& spec);

}  // namespace trady
