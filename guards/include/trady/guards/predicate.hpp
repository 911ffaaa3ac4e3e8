#pragma once
// Guards and invariants: conjunctions of scalar functions g_k(t, x) ≥ 0.

#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "trady/guards/crossing_direction.hpp"
#include "trady/guards/state.hpp"

namespace trady {

/// A scalar function g(t, x) of time [s] and state. Must be pure (no hidden state) so that the
/// same guard can be evaluated by the simulator, the property tests and the HAL.
using ScalarFunction = std::function<double(double t, ConstStateRef x)>;

/// One conjunct "g(t, x) ≥ 0" with the crossing direction that makes it become true.
struct Conjunct {
  std::string name;
  ScalarFunction function;
  CrossingDirection direction = CrossingDirection::kRising;
};

/// A conjunction g_1 ≥ 0 ∧ … ∧ g_m ≥ 0. The empty conjunction is `true`.
///
/// Robustness is min_k g_k(t, x): positive strictly inside, zero on the boundary, negative outside;
/// its sign agrees with the boolean value for a tolerance of zero. The empty conjunction has
/// robustness +∞.
class Predicate {
 public:
  /// The always-true predicate.
  Predicate() = default;

  /// A predicate of one conjunct "g ≥ 0".
  static Predicate at_least_zero(std::string name, ScalarFunction g,
                                 CrossingDirection direction = CrossingDirection::kRising);
  /// "x[index] ≥ threshold" (rising as x[index] increases); needs a state of dim > index.
  static Predicate component_at_least(std::string name, int index, double threshold);
  /// "x[index] ≤ threshold" (rising as x[index] decreases); needs a state of dim > index.
  static Predicate component_at_most(std::string name, int index, double threshold);

  /// Adds a conjunct "g ≥ 0" and returns *this for chaining.
  Predicate& require(std::string name, ScalarFunction g, CrossingDirection direction = CrossingDirection::kRising);
  /// Declares the exact state dimension this predicate is written for (its arity); validation
  /// rejects it on a location of another dimension.
  Predicate& with_arity(int dimension);

  /// The conjunction of both predicates (arities must agree if both are declared).
  /// @throws std::invalid_argument when the declared arities differ.
  friend Predicate operator&&(const Predicate& lhs, const Predicate& rhs);

  [[nodiscard]] const std::vector<Conjunct>& conjuncts() const { return conjuncts_; }
  [[nodiscard]] std::size_t size() const { return conjuncts_.size(); }
  /// True for the empty conjunction (always true).
  [[nodiscard]] bool is_trivial() const { return conjuncts_.empty(); }
  /// Declared arity, if any.
  [[nodiscard]] std::optional<int> arity() const { return arity_; }
  /// Smallest state dimension the conjuncts may read (from component predicates); 0 if unknown.
  [[nodiscard]] int minimum_dimension() const { return minimum_dimension_; }

  /// g_k(t, x) for every conjunct, written to `values` (size() entries).
  void evaluate(double t, ConstStateRef x, std::span<double> values) const;
  /// min_k g_k(t, x); +∞ for the empty conjunction.
  [[nodiscard]] double robustness(double t, ConstStateRef x) const;
  /// All conjuncts hold within `tolerance`: g_k(t, x) ≥ −tolerance for every k.
  [[nodiscard]] bool holds(double t, ConstStateRef x, double tolerance = 0.0) const;
  /// Index of the conjunct with the smallest value (the one that decides robustness).
  /// @pre !is_trivial()
  [[nodiscard]] std::size_t weakest_conjunct(double t, ConstStateRef x) const;
  /// "name1 ∧ name2 …" or "true".
  [[nodiscard]] std::string describe() const;

 private:
  std::vector<Conjunct> conjuncts_;
  std::optional<int> arity_;
  int minimum_dimension_ = 0;
};

}  // namespace trady
