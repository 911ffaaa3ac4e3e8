#pragma once
// Signal Temporal Logic formulas over a hybrid automaton's run: the syntax tree, its canonical text
// and structural equality. Parsing is in parser.hpp, evaluation in spec.hpp.
//
//   G(female.position_m.z > 0.2)                    always, over the whole run
//   G[0, 5](in(docking) -> abs(male.velocity_mps.z) <= 0.3)
//   F[0, 10] event(captured)                        a jump labelled "captured" within 10 s
//   H[0, 1](h >= 0) S event(bounce)                 past operators: historically, once, since
//
// Robustness is space robustness (Donzé & Maler 2010): for `a > b` it is a − b, min for ∧ and G,
// max for ∨ and F; location and event predicates are ±∞.

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace trady::specs {

inline constexpr double kUnbounded = std::numeric_limits<double>::infinity();

/// A time window [lower, upper] relative to the current sample, in seconds (upper may be +∞).
struct Interval {
  double lower = 0.0;
  double upper = kUnbounded;
  [[nodiscard]] bool bounded() const { return upper != kUnbounded; }
  friend bool operator==(const Interval&, const Interval&) = default;
};

/// An arithmetic expression over signals (state components, discrete variables) and constants.
struct Expression {
  enum class Kind { kConstant, kSignal, kNegate, kAdd, kSubtract, kMultiply, kDivide, kFunction };
  Kind kind = Kind::kConstant;
  double value = 0.0;  ///< kConstant
  std::string name;    ///< kSignal: the signal; kFunction: abs, min, max, sqrt, exp, log
  std::vector<Expression> operands;
  std::size_t position = 0;  ///< byte offset of its first character in the source text

  friend bool operator==(const Expression& a, const Expression& b);
};

enum class Relation { kLess, kLessEqual, kGreater, kGreaterEqual };

/// A formula node.
struct Formula {
  enum class Kind {
    kTrue,
    kFalse,
    kCompare,     ///< lhs relation rhs
    kInLocation,  ///< in(name)
    kEvent,       ///< event(name): a jump with that label happens at this sample
    kNot,
    kAnd,
    kOr,
    kImplies,
    kIff,
    kAlways,        ///< G[a,b] φ: φ at every sample in the window ahead
    kEventually,    ///< F[a,b] φ
    kHistorically,  ///< H[a,b] φ: φ at every sample in the window behind
    kOnce,          ///< O[a,b] φ
    kUntil,         ///< φ U[a,b] ψ: ψ at some sample j in the window ahead, φ at every sample in [now, j)
    kSince,         ///< φ S[a,b] ψ: ψ at some sample j in the window behind, φ at every sample in (j, now]
  };
  Kind kind = Kind::kTrue;
  Relation relation = Relation::kGreater;  ///< kCompare
  Expression lhs, rhs;                     ///< kCompare
  std::string name;                        ///< kInLocation, kEvent
  Interval interval;                       ///< temporal operators
  std::vector<Formula> operands;           ///< one (unary) or two (binary, left first)
  std::size_t position = 0;                ///< byte offset of its first character in the source text

  /// Structural equality (positions are ignored).
  friend bool operator==(const Formula& a, const Formula& b);
};

[[nodiscard]] bool is_temporal(Formula::Kind kind);
[[nodiscard]] bool is_future(Formula::Kind kind);
[[nodiscard]] bool is_past(Formula::Kind kind);

/// The canonical text: fully parenthesised, numbers in their shortest round-trip form; parsing it
/// gives back an equal formula.
[[nodiscard]] std::string to_string(const Formula& formula);
[[nodiscard]] std::string to_string(const Expression& expression);

/// Every signal name the formula reads, in first-use order, without repetition.
[[nodiscard]] std::vector<std::string> signal_names(const Formula& formula);

/// True when the formula has no future operator (it can be monitored online, sample by sample).
[[nodiscard]] bool is_past_time(const Formula& formula);

/// The largest look-ahead of the formula in seconds (+∞ with an unbounded future operator; 0 for
/// a past-time formula).
[[nodiscard]] double future_horizon_s(const Formula& formula);

}  // namespace trady::specs
