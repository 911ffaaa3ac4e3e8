#include "trady/guards/predicate.hpp"

#include <algorithm>
#include <cassert>
#include <limits>
#include <stdexcept>

namespace trady {

Predicate Predicate::component_at_least(std::string name, int index, double threshold) {
  if (index < 0) throw std::invalid_argument("component_at_least: index must be ≥ 0, got " + std::to_string(index));
  Predicate p =
      at_least_zero(std::move(name), [index, threshold](double, ConstStateRef x) { return x[index] - threshold; });
  p.minimum_dimension_ = index + 1;
  return p;
}

Predicate Predicate::component_at_most(std::string name, int index, double threshold) {
  if (index < 0) throw std::invalid_argument("component_at_most: index must be ≥ 0, got " + std::to_string(index));
  Predicate p =
      at_least_zero(std::move(name), [index, threshold](double, ConstStateRef x) { return threshold - x[index]; });
  p.minimum_dimension_ = index + 1;
  return p;
}

Predicate Predicate::discrete_at_least(std::string name, int index, double threshold) {
  if (index < 0) throw std::invalid_argument("discrete_at_least: index must be ≥ 0, got " + std::to_string(index));
  Predicate p = at_least_zero(
      std::move(name), [index, threshold](double, ConstStateRef, ConstStateRef d) { return d[index] - threshold; });
  p.minimum_discrete_ = index + 1;
  return p;
}

Predicate Predicate::discrete_at_most(std::string name, int index, double threshold) {
  if (index < 0) throw std::invalid_argument("discrete_at_most: index must be ≥ 0, got " + std::to_string(index));
  Predicate p = at_least_zero(
      std::move(name), [index, threshold](double, ConstStateRef, ConstStateRef d) { return threshold - d[index]; });
  p.minimum_discrete_ = index + 1;
  return p;
}

Predicate& Predicate::add(Conjunct conjunct) {
  reads_discrete_ = reads_discrete_ || conjunct.reads_discrete;
  conjuncts_.push_back(std::move(conjunct));
  return *this;
}

void Predicate::reject_empty_function(const std::string& name) {
  throw std::invalid_argument("Predicate::require: conjunct '" + name + "' has no function");
}

Predicate& Predicate::with_arity(int dimension) {
  if (dimension <= 0) {
    throw std::invalid_argument("Predicate::with_arity: dimension must be positive, got " + std::to_string(dimension));
  }
  arity_ = dimension;
  return *this;
}

Predicate operator&&(const Predicate& lhs, const Predicate& rhs) {
  if (lhs.arity_ && rhs.arity_ && *lhs.arity_ != *rhs.arity_) {
    throw std::invalid_argument("cannot conjoin '" + lhs.describe() + "' (arity " + std::to_string(*lhs.arity_) +
                                ") with '" + rhs.describe() + "' (arity " + std::to_string(*rhs.arity_) + ")");
  }
  Predicate result = lhs;
  result.conjuncts_.insert(result.conjuncts_.end(), rhs.conjuncts_.begin(), rhs.conjuncts_.end());
  if (!result.arity_) result.arity_ = rhs.arity_;
  result.minimum_dimension_ = std::max(lhs.minimum_dimension_, rhs.minimum_dimension_);
  result.minimum_discrete_ = std::max(lhs.minimum_discrete_, rhs.minimum_discrete_);
  result.reads_discrete_ = lhs.reads_discrete_ || rhs.reads_discrete_;
  return result;
}

void Predicate::evaluate(double t, ConstStateRef x, ConstStateRef discrete, std::span<double> values) const {
  assert(values.size() >= conjuncts_.size());
  for (std::size_t k = 0; k < conjuncts_.size(); ++k) values[k] = conjuncts_[k].function(t, x, discrete);
}

double Predicate::robustness(double t, ConstStateRef x, ConstStateRef discrete) const {
  double r = std::numeric_limits<double>::infinity();
  for (const auto& c : conjuncts_) r = std::min(r, c.function(t, x, discrete));
  return r;
}

bool Predicate::holds(double t, ConstStateRef x, ConstStateRef discrete, double tolerance) const {
  return std::all_of(conjuncts_.begin(), conjuncts_.end(),
                     [&](const Conjunct& c) { return c.function(t, x, discrete) >= -tolerance; });
}

std::size_t Predicate::weakest_conjunct(double t, ConstStateRef x, ConstStateRef discrete) const {
  assert(!conjuncts_.empty());
  std::size_t best = 0;
  double best_value = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < conjuncts_.size(); ++k) {
    const double v = conjuncts_[k].function(t, x, discrete);
    if (v < best_value) {
      best_value = v;
      best = k;
    }
  }
  return best;
}

ConstStateRef Predicate::no_discrete() const {
  if (reads_discrete_) {
    throw std::logic_error("predicate '" + describe() +
                           "' reads the discrete variables: evaluate it with robustness/holds(t, x, discrete)");
  }
  static const StateVector kEmpty;
  return kEmpty;
}

double Predicate::robustness(double t, ConstStateRef x) const { return robustness(t, x, no_discrete()); }

bool Predicate::holds(double t, ConstStateRef x, double tolerance) const {
  return holds(t, x, no_discrete(), tolerance);
}

std::size_t Predicate::weakest_conjunct(double t, ConstStateRef x) const {
  return weakest_conjunct(t, x, no_discrete());
}

std::string Predicate::describe() const {
  if (conjuncts_.empty()) return "true";
  std::string out;
  for (std::size_t k = 0; k < conjuncts_.size(); ++k) {
    if (k > 0) out += " ∧ ";
    out += conjuncts_[k].name;
  }
  return out;
}

}  // namespace trady
