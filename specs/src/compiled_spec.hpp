#pragma once
// The bound form of a spec: a flat node list in evaluation order (operands before their operator),
// atoms as small stack programs over a sample, and the incremental past-time operators shared by
// the offline evaluation and the online monitor.

#include <cstddef>
#include <deque>
#include <string>
#include <vector>

#include "trady/automata/discrete_semantics.hpp"
#include "trady/specs/formula.hpp"
#include "trady/specs/spec.hpp"

namespace trady::specs::detail {

struct Instruction {
  enum class Op {
    kConstant,
    kState,
    kDiscrete,
    kNegate,
    kAdd,
    kSubtract,
    kMultiply,
    kDivide,
    kAbs,
    kSqrt,
    kExp,
    kLog,
    kMin,
    kMax
  };
  Op op = Op::kConstant;
  double value = 0.0;  ///< kConstant
  int index = 0;       ///< kState: into CompiledSpec::state_signals; kDiscrete: the component
  int count = 0;       ///< kMin, kMax: operands on the stack
};

struct Program {
  std::vector<Instruction> code;
  int stack_depth = 0;  ///< the largest stack it needs
};

struct Atom {
  Formula::Kind kind = Formula::Kind::kCompare;  ///< kCompare, kInLocation or kEvent
  Relation relation = Relation::kGreater;
  Program lhs, rhs;
  LocationId location = 0;
  std::vector<char> edges;  ///< kEvent: 1 for every edge with the label
};

struct Node {
  Formula::Kind kind = Formula::Kind::kTrue;
  Interval window;
  int left = -1;   ///< operand (the only one of a unary operator)
  int right = -1;  ///< second operand
  int atom = -1;
};

struct CompiledSpec {
  Formula formula;
  std::string text;
  std::vector<Node> nodes;  ///< operands first; the formula is nodes.back()
  std::vector<Atom> atoms;
  std::vector<std::vector<int>> state_signals;  ///< per state signal: its index in each location (−1: absent)
  int stack_depth = 1;
  bool past_time = false;
};

/// Robustness of an atom at a sample (`stack` holds at least stack_depth doubles).
double atom_robustness(const CompiledSpec& spec, const Atom& atom, const SpecSample& sample, double* stack);
/// The Boolean value of a comparison atom at a sample (its own evaluation of the relation).
bool atom_holds(const CompiledSpec& spec, const Atom& atom, const SpecSample& sample, double* stack);

/// Whether t lies at or after / at or before a window bound, with the tick grid's rounding rule.
inline bool at_or_after(double t, double bound) { return t >= bound || TickGrid::same_instant(t, bound); }
inline bool at_or_before(double t, double bound) { return t <= bound || TickGrid::same_instant(t, bound); }

/// H, O and S evaluated forward one sample at a time: the same code for a whole run and online.
class PastOperator {
 public:
  PastOperator() = default;
  PastOperator(Formula::Kind kind, Interval window) : kind_(kind), window_(window) { reset(); }
  void reset() noexcept;
  /// The operator's robustness at the new sample, from its operands' (right is unused by H and O).
  double update(double time_s, double left, double right);

 private:
  struct Entry {
    double time_s;
    double value;  ///< H, O: the operand; S: ψ at the entry
    double since;  ///< S: min φ over the samples after the entry
  };
  Formula::Kind kind_ = Formula::Kind::kHistorically;
  Interval window_;
  std::deque<Entry> pending_;  ///< samples not yet a seconds old
  std::deque<Entry> ready_;  ///< H, O: a monotonic deque of matured samples within b; S: every matured sample within b
  double folded_ = 0.0;      ///< the aggregate of matured samples when b = ∞
  double previous_ = 0.0;    ///< S with the window [0, ∞]: the value at the previous sample
};

}  // namespace trady::specs::detail
