#pragma once
// Guards and invariants: conjunctions of scalar functions g_k(t, x, d) ≥ 0 of time, the continuous
// state x and the automaton's discrete variables d.

#include <cstddef>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "trady/guards/crossing_direction.hpp"
#include "trady/guards/state.hpp"

namespace trady {

/// A scalar function g(t, x) of time [s] and the continuous state. Must be pure (no hidden state) so
/// that the same guard can be evaluated by the simulator, the property tests and the HAL.
using ScalarFunction = std::function<double(double t, ConstStateRef x)>;
/// A scalar function g(t, x, d) that also reads the automaton's discrete variables d (an operator
/// command latched by an input, a fault flag). d is constant along a flow, so a crossing is caused
/// by x and t; a change of d (an input, a time event, a reset) is seen at that instant.
using GuardFunction = std::function<double(double t, ConstStateRef x, ConstStateRef discrete)>;

/// One conjunct "g(t, x, d) ≥ 0" with the crossing direction that makes it become true.
struct Conjunct {
  std::string name;
  GuardFunction function;
  CrossingDirection direction = CrossingDirection::kRising;
  bool reads_discrete = false;  ///< declared with a g(t, x, d)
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

  /// A predicate of one conjunct "g ≥ 0"; g is a g(t, x) or a g(t, x, d).
  template <typename G>
  static Predicate at_least_zero(std::string name, G g, CrossingDirection direction = CrossingDirection::kRising) {
    Predicate p;
    p.require(std::move(name), std::move(g), direction);
    return p;
  }
  /// "x[index] ≥ threshold" (rising as x[index] increases); needs a state of dim > index.
  static Predicate component_at_least(std::string name, int index, double threshold);
  /// "x[index] ≤ threshold" (rising as x[index] decreases); needs a state of dim > index.
  static Predicate component_at_most(std::string name, int index, double threshold);
  /// "d[index] ≥ threshold" on the discrete variables; needs at least index + 1 of them.
  static Predicate discrete_at_least(std::string name, int index, double threshold);
  /// "d[index] ≤ threshold" on the discrete variables; needs at least index + 1 of them.
  static Predicate discrete_at_most(std::string name, int index, double threshold);

  /// Adds a conjunct "g ≥ 0" and returns *this for chaining; g is a g(t, x) (a ScalarFunction) or
  /// a g(t, x, d) (a GuardFunction).
  /// @throws std::invalid_argument if g is an empty std::function.
  template <typename G>
  Predicate& require(std::string name, G g, CrossingDirection direction = CrossingDirection::kRising) {
    if constexpr (std::is_same_v<G, ScalarFunction> || std::is_same_v<G, GuardFunction> || std::is_pointer_v<G>) {
      if (!g) reject_empty_function(name);
    }
    if constexpr (std::is_invocable_r_v<double, G&, double, ConstStateRef, ConstStateRef>) {
      return add(Conjunct{std::move(name), GuardFunction(std::move(g)), direction, true});
    } else {
      static_assert(std::is_invocable_r_v<double, G&, double, ConstStateRef>,
                    "a guard conjunct is a double g(double t, ConstStateRef x) or "
                    "a double g(double t, ConstStateRef x, ConstStateRef discrete)");
      return add(Conjunct{std::move(name), GuardFunction([f = std::move(g)](double t, ConstStateRef x, ConstStateRef) {
                            return f(t, x);
                          }),
                          direction, false});
    }
  }
  /// An empty function is rejected.
  /// @throws std::invalid_argument always.
  Predicate& require(std::string name, std::nullptr_t, CrossingDirection = CrossingDirection::kRising) {
    reject_empty_function(name);
  }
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
  /// Smallest number of discrete variables the conjuncts may read (from discrete_at_least/most).
  [[nodiscard]] int minimum_discrete() const { return minimum_discrete_; }
  /// Some conjunct reads the discrete variables.
  [[nodiscard]] bool reads_discrete() const { return reads_discrete_; }

  /// g_k(t, x, d) for every conjunct, written to `values` (size() entries).
  void evaluate(double t, ConstStateRef x, ConstStateRef discrete, std::span<double> values) const;
  /// min_k g_k(t, x, d); +∞ for the empty conjunction.
  [[nodiscard]] double robustness(double t, ConstStateRef x, ConstStateRef discrete) const;
  /// All conjuncts hold within `tolerance`: g_k(t, x, d) ≥ −tolerance for every k.
  [[nodiscard]] bool holds(double t, ConstStateRef x, ConstStateRef discrete, double tolerance = 0.0) const;
  /// Index of the conjunct with the smallest value (the one that decides robustness).
  /// @pre !is_trivial()
  [[nodiscard]] std::size_t weakest_conjunct(double t, ConstStateRef x, ConstStateRef discrete) const;

  /// The same for a predicate that does not read the discrete variables.
  /// @throws std::logic_error if reads_discrete().
  [[nodiscard]] double robustness(double t, ConstStateRef x) const;
  /// @throws std::logic_error if reads_discrete().
  [[nodiscard]] bool holds(double t, ConstStateRef x, double tolerance = 0.0) const;
  /// @throws std::logic_error if reads_discrete().
  [[nodiscard]] std::size_t weakest_conjunct(double t, ConstStateRef x) const;
  /// "name1 ∧ name2 …" or "true".
  [[nodiscard]] std::string describe() const;

 private:
  Predicate& add(Conjunct conjunct);
  [[noreturn]] static void reject_empty_function(const std::string& name);
  [[nodiscard]] ConstStateRef no_discrete() const;

  std::vector<Conjunct> conjuncts_;
  std::optional<int> arity_;
  int minimum_dimension_ = 0;
  int minimum_discrete_ = 0;
  bool reads_discrete_ = false;
};

}  // namespace trady
