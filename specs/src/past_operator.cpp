#include <algorithm>
#include <cmath>

#include "compiled_spec.hpp"
#include "trady/automata/discrete_semantics.hpp"

namespace trady::specs::detail {

namespace {
constexpr double kInf = kUnbounded;
}

void PastOperator::reset() noexcept {
  pending_.clear();
  ready_.clear();
  // H folds with min (identity +∞), O and S with max (identity −∞).
  folded_ = kind_ == Formula::Kind::kHistorically ? kInf : -kInf;
  previous_ = -kInf;
}

double PastOperator::update(double time_s, double left, double right) {
  const bool unbounded = !window_.bounded();
  const double oldest = time_s - window_.upper;  // −∞ when unbounded
  const double newest = time_s - window_.lower;

  if (kind_ == Formula::Kind::kSince) {
    if (window_.lower == 0.0) {
      // φ S ψ over [0, ∞]: y_i = max(ψ_i, min(φ_i, y_{i−1})), y_{−1} = −∞.
      previous_ = std::max(right, std::min(left, previous_));
      if (unbounded) return previous_;
      // φ S[0,b] ψ = O[0,b] ψ ∧ (φ S ψ), exactly (as for U): O by a monotonic deque, O(1) amortised.
      while (!ready_.empty() && right >= ready_.back().value) ready_.pop_back();
      ready_.push_back({time_s, right, 0.0});
      while (!at_or_after(ready_.front().time_s, oldest)) ready_.pop_front();
      return std::min(previous_, ready_.front().value);
    }
    // Every earlier sample j now also needs φ at this sample to hold (j < k ≤ i).
    for (auto& e : pending_) e.since = std::min(e.since, left);
    for (auto& e : ready_) e.since = std::min(e.since, left);
    folded_ = std::min(folded_, left);  // max_j min(ψ_j, m_j ∧ φ_i) = min(max_j min(ψ_j, m_j), φ_i)
    pending_.push_back({time_s, right, kInf});
    while (!pending_.empty() && at_or_before(pending_.front().time_s, newest)) {
      const Entry e = pending_.front();
      pending_.pop_front();
      if (unbounded) {
        folded_ = std::max(folded_, std::min(e.value, e.since));
      } else {
        ready_.push_back(e);
      }
    }
    if (unbounded) return folded_;
    while (!ready_.empty() && !at_or_after(ready_.front().time_s, oldest)) ready_.pop_front();
    double best = -kInf;
    for (const auto& e : ready_) best = std::max(best, std::min(e.value, e.since));
    return best;
  }

  const bool minimum = kind_ == Formula::Kind::kHistorically;
  const auto better = [minimum](double a, double b) { return minimum ? a <= b : a >= b; };
  if (window_.lower == 0.0 && unbounded) {
    folded_ = minimum ? std::min(folded_, left) : std::max(folded_, left);
    return folded_;
  }
  pending_.push_back({time_s, left, 0.0});
  while (!pending_.empty() && at_or_before(pending_.front().time_s, newest)) {
    const Entry e = pending_.front();
    pending_.pop_front();
    if (unbounded) {
      folded_ = minimum ? std::min(folded_, e.value) : std::max(folded_, e.value);
    } else {
      // A monotonic deque: an entry that is no better than a newer one can never be the answer.
      while (!ready_.empty() && better(e.value, ready_.back().value)) ready_.pop_back();
      ready_.push_back(e);
    }
  }
  if (unbounded) return folded_;
  while (!ready_.empty() && !at_or_after(ready_.front().time_s, oldest)) ready_.pop_front();
  if (ready_.empty()) return minimum ? kInf : -kInf;
  return ready_.front().value;
}

}  // namespace trady::specs::detail
