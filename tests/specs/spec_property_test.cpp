// Properties of the STL specs on random formulas and random runs (RapidCheck; case counts and
// the seed from RC_PARAMS, e.g. RC_PARAMS="max_success=2000 seed=7"; a failure prints its seed):
//  - where the robustness is not 0, its sign and the separately computed Boolean semantics agree.
//    At robustness exactly 0 (an atom on its boundary decides) nothing is claimed: `x >= 0` and
//    `x > 0` have the same robustness 0 at x = 0 and different truth values;
//  - print → parse gives back the same formula;
//  - the online monitor gives, sample by sample, the robustness the whole-run evaluation gives.

#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include "spec_fixture.hpp"

namespace trady::specs {
namespace {

using testing::HandRun;
using testing::vec;

// Each case checks its formula on several runs (a formula is the costlier half to explore).
constexpr int kRunsPerFormula = 8;

// Values with many exact ties, so that robustness 0 and equal samples happen.
double value() {
  const int k = *rc::gen::inRange(0, 9);
  if (k < 8) return (k - 4) * 0.5;
  return *rc::gen::map(rc::gen::inRange(-2000, 2000), [](int v) { return v / 1000.0; });
}

Interval window(bool allow_unbounded) {
  static const double kLower[] = {0.0, 0.0, 0.5, 1.0};
  static const double kWidth[] = {0.0, 0.5, 1.0, 2.0};
  Interval w;
  w.lower = kLower[*rc::gen::inRange(0, 4)];
  if (allow_unbounded && *rc::gen::inRange(0, 3) == 0) return w;  // [lower, ∞] or [0, ∞]
  w.upper = w.lower + kWidth[*rc::gen::inRange(0, 4)];
  return w;
}

Expression signal(const char* name) {
  Expression e;
  e.kind = Expression::Kind::kSignal;
  e.name = name;
  return e;
}

Expression constant(double v) {
  Expression e;
  e.kind = Expression::Kind::kConstant;
  e.value = v;
  return e;
}

Formula atom() {
  Formula f;
  switch (*rc::gen::inRange(0, 8)) {
    case 0:
      f.kind = Formula::Kind::kInLocation;
      f.name = *rc::gen::element<std::string>("a", "b");
      return f;
    case 1:
      f.kind = Formula::Kind::kEvent;
      f.name = "go";
      return f;
    case 2:
      f.kind = *rc::gen::element(Formula::Kind::kTrue, Formula::Kind::kFalse);
      return f;
    default:
      f.kind = Formula::Kind::kCompare;
      f.relation =
          *rc::gen::element(Relation::kLess, Relation::kLessEqual, Relation::kGreater, Relation::kGreaterEqual);
      f.lhs = signal(*rc::gen::element("x", "y", "d"));
      f.rhs = constant(value());
      if (*rc::gen::inRange(0, 4) == 0) {  // some arithmetic
        Expression abs;
        abs.kind = Expression::Kind::kFunction;
        abs.name = "abs";
        abs.operands.push_back(std::move(f.lhs));
        f.lhs = std::move(abs);
      }
      return f;
  }
}

// Unbounded future operators only at the outermost level (the finite-run rule); `past_only`
// leaves out G, F and U.
Formula formula(int depth, bool outermost, bool past_only) {
  if (depth == 0 || *rc::gen::inRange(0, 8) == 0) return atom();
  Formula f;
  const int k = *rc::gen::inRange(0, past_only ? 8 : 11);
  static const Formula::Kind kKinds[] = {
      Formula::Kind::kNot,    Formula::Kind::kAnd,          Formula::Kind::kOr,   Formula::Kind::kImplies,
      Formula::Kind::kIff,    Formula::Kind::kHistorically, Formula::Kind::kOnce, Formula::Kind::kSince,
      Formula::Kind::kAlways, Formula::Kind::kEventually,   Formula::Kind::kUntil};
  f.kind = kKinds[k];
  if (is_temporal(f.kind)) f.interval = window(is_past(f.kind) || outermost);
  const bool binary = f.kind == Formula::Kind::kAnd || f.kind == Formula::Kind::kOr ||
                      f.kind == Formula::Kind::kImplies || f.kind == Formula::Kind::kIff ||
                      f.kind == Formula::Kind::kUntil || f.kind == Formula::Kind::kSince;
  // Below a connective the formula is still "outermost" only if no temporal operator is above it;
  // keep it simple: only the root may be unbounded.
  f.operands.push_back(formula(depth - 1, false, past_only));
  if (binary) f.operands.push_back(formula(depth - 1, false, past_only));
  return f;
}

// A run of the two-location automaton: times step by 0, ¼, ½ or 1 s (0 makes an instant with
// several samples), locations and events at random.
HandRun run() {
  HandRun r;
  const int n = *rc::gen::inRange(1, 40);
  double t = 0.0;
  static const double kSteps[] = {0.0, 0.25, 0.5, 1.0};
  for (int i = 0; i < n; ++i) {
    if (i > 0) t += kSteps[*rc::gen::inRange(0, 4)];
    const LocationId location = *rc::gen::inRange(0, 2);
    const int edge = *rc::gen::inRange(0, 4) == 0 ? 0 : -1;
    r.add(t, location, location == 0 ? vec({value(), value()}) : vec({value()}), value(), edge);
  }
  r.finish();
  return r;
}

RC_GTEST_PROP(SpecProperties, RobustnessSignAgreesWithTheBooleanSemantics, ()) {
  static const HybridAutomaton automaton = testing::two_locations();
  const Formula f = formula(5, true, false);
  const Spec spec(f, automaton);
  RC_LOG() << "formula: " << spec.text() << "\n";
  for (int k = 0; k < kRunsPerFormula; ++k) {
    HandRun r = run();
    const auto rho = robustness_signal(spec, r.samples);
    const auto holds = satisfaction_signal(spec, r.samples);
    for (std::size_t i = 0; i < rho.size(); ++i) {
      if (rho[i] == 0.0) continue;  // the boundary: the relation, not the sign, decides
      RC_ASSERT((rho[i] > 0.0) == static_cast<bool>(holds[i]));
    }
  }
}

RC_GTEST_PROP(SpecProperties, PrintThenParseGivesTheSameFormula, ()) {
  const Formula f = formula(5, true, false);
  const std::string text = to_string(f);
  RC_LOG() << "text: " << text << "\n";
  const Formula g = parse_formula(text);
  RC_ASSERT(g == f);
  RC_ASSERT(to_string(g) == text);
}

RC_GTEST_PROP(SpecProperties, OnlineMonitorAgreesWithTheWholeRun, ()) {
  static const HybridAutomaton automaton = testing::two_locations();
  const Spec spec(formula(5, false, true), automaton);
  RC_LOG() << "formula: " << spec.text() << "\n";
  OnlineMonitor monitor(spec);
  for (int k = 0; k < kRunsPerFormula; ++k) {
    HandRun r = run();
    const auto rho = robustness_signal(spec, r.samples);
    monitor.reset();
    for (std::size_t i = 0; i < r.samples.size(); ++i) RC_ASSERT(monitor.update(r.samples[i]) == rho[i]);
  }
}

}  // namespace
}  // namespace trady::specs
