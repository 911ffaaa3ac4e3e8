#include "trady/specs/spec.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "compiled_spec.hpp"
#include "trady/automata/names.hpp"

namespace trady::specs {

namespace detail {
namespace {

constexpr double kInf = kUnbounded;

double run_program(const CompiledSpec& spec, const Program& program, const SpecSample& sample, double* stack) {
  int top = 0;
  for (const Instruction& in : program.code) {
    using Op = Instruction::Op;
    switch (in.op) {
      case Op::kConstant:
        stack[top++] = in.value;
        break;
      case Op::kState: {
        const int i = spec.state_signals[static_cast<std::size_t>(in.index)][sample.location];
        stack[top++] = i < 0 ? std::nan("") : (*sample.state)[i];
        break;
      }
      case Op::kDiscrete:
        stack[top++] = (*sample.discrete)[in.index];
        break;
      case Op::kNegate:
        stack[top - 1] = -stack[top - 1];
        break;
      case Op::kAdd:
        --top;
        stack[top - 1] += stack[top];
        break;
      case Op::kSubtract:
        --top;
        stack[top - 1] -= stack[top];
        break;
      case Op::kMultiply:
        --top;
        stack[top - 1] *= stack[top];
        break;
      case Op::kDivide:
        --top;
        stack[top - 1] /= stack[top];
        break;
      case Op::kAbs:
        stack[top - 1] = std::abs(stack[top - 1]);
        break;
      case Op::kSqrt:
        stack[top - 1] = std::sqrt(stack[top - 1]);
        break;
      case Op::kExp:
        stack[top - 1] = std::exp(stack[top - 1]);
        break;
      case Op::kLog:
        stack[top - 1] = std::log(stack[top - 1]);
        break;
      case Op::kMin:
      case Op::kMax: {
        // NaN (an absent signal) propagates: std::min/max would drop it.
        double v = stack[top - in.count];
        for (int k = top - in.count + 1; k < top; ++k) {
          const double w = stack[k];
          v = (std::isnan(v) || std::isnan(w)) ? std::nan("") : in.op == Op::kMin ? std::min(v, w) : std::max(v, w);
        }
        top -= in.count;
        stack[top++] = v;
        break;
      }
    }
  }
  return stack[0];
}

}  // namespace

double atom_robustness(const CompiledSpec& spec, const Atom& atom, const SpecSample& sample, double* stack) {
  switch (atom.kind) {
    case Formula::Kind::kInLocation:
      return sample.location == atom.location ? kInf : -kInf;
    case Formula::Kind::kEvent:
      return sample.edge >= 0 && atom.edges[static_cast<std::size_t>(sample.edge)] != 0 ? kInf : -kInf;
    default: {
      const double l = run_program(spec, atom.lhs, sample, stack);
      const double r = run_program(spec, atom.rhs, sample, stack);
      const bool greater = atom.relation == Relation::kGreater || atom.relation == Relation::kGreaterEqual;
      const double rho = greater ? l - r : r - l;
      return std::isnan(rho) ? -kInf : rho;  // undefined (absent signal, ∞ − ∞): false
    }
  }
}

bool atom_holds(const CompiledSpec& spec, const Atom& atom, const SpecSample& sample, double* stack) {
  switch (atom.kind) {
    case Formula::Kind::kInLocation:
      return sample.location == atom.location;
    case Formula::Kind::kEvent:
      return sample.edge >= 0 && atom.edges[static_cast<std::size_t>(sample.edge)] != 0;
    default: {
      const double l = run_program(spec, atom.lhs, sample, stack);
      const double r = run_program(spec, atom.rhs, sample, stack);
      switch (atom.relation) {  // comparisons with NaN are false, as the robustness says
        case Relation::kLess:
          return l < r;
        case Relation::kLessEqual:
          return l <= r;
        case Relation::kGreater:
          return l > r;
        case Relation::kGreaterEqual:
          return l >= r;
      }
      return false;
    }
  }
}

namespace {

// The known names, sorted and each once (labels repeat over edges).
std::string listing(std::vector<std::string> names) {
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  return list_names(names, "(none)");
}

std::string hint(const std::string& name, const std::vector<std::string>& known) {
  // did_you_mean() says "; did you mean 'x'?"; here it goes in parentheses before the list.
  const std::string h = did_you_mean(name, known);
  return h.empty() ? "" : " (" + h.substr(2) + ")";
}

class Compiler {
 public:
  Compiler(const HybridAutomaton& automaton, std::string_view text, CompiledSpec& out)
      : automaton_(automaton), text_(text), out_(out) {}

  int formula(const Formula& f) {
    Node node;
    node.kind = f.kind;
    node.window = f.interval;
    switch (f.kind) {
      case Formula::Kind::kCompare: {
        Atom atom;
        atom.relation = f.relation;
        atom.lhs = program(f.lhs);
        atom.rhs = program(f.rhs);
        out_.stack_depth = std::max({out_.stack_depth, atom.lhs.stack_depth, atom.rhs.stack_depth});
        node.atom = add(std::move(atom));
        break;
      }
      case Formula::Kind::kInLocation: {
        const auto id = automaton_.find_location(f.name);
        if (!id) {
          std::vector<std::string> names;
          for (LocationId l = 0; l < automaton_.location_count(); ++l) names.push_back(automaton_.location(l).name);
          fail(f.position, "unknown location '" + f.name + "'" + hint(f.name, names) + "; the locations of " +
                               automaton_.name() + " are: " + listing(names));
        }
        Atom atom;
        atom.kind = f.kind;
        atom.location = *id;
        node.atom = add(std::move(atom));
        break;
      }
      case Formula::Kind::kEvent: {
        Atom atom;
        atom.kind = f.kind;
        atom.edges.assign(automaton_.edge_count(), 0);
        std::vector<std::string> labels;
        bool found = false;
        for (EdgeId e = 0; e < automaton_.edge_count(); ++e) {
          labels.push_back(automaton_.edge(e).label);
          if (automaton_.edge(e).label == f.name) {
            atom.edges[e] = 1;
            found = true;
          }
        }
        if (!found) {
          fail(f.position, "no edge is labelled '" + f.name + "'" + hint(f.name, labels) + "; the edge labels of " +
                               automaton_.name() + " are: " + listing(labels));
        }
        node.atom = add(std::move(atom));
        break;
      }
      default:
        if (!f.operands.empty()) node.left = formula(f.operands[0]);
        if (f.operands.size() > 1) node.right = formula(f.operands[1]);
    }
    out_.nodes.push_back(node);
    return static_cast<int>(out_.nodes.size()) - 1;
  }

  // Refuses an unbounded existential future operator inside another temporal operator.
  void check_finite(const Formula& f, bool positive, const Formula* enclosing) {
    const bool unbounded = !f.interval.bounded();
    const bool existential = (f.kind == Formula::Kind::kEventually && positive) ||
                             (f.kind == Formula::Kind::kAlways && !positive) ||
                             (f.kind == Formula::Kind::kUntil && positive);
    if (existential && unbounded && enclosing != nullptr) {
      const char* op = f.kind == Formula::Kind::kUntil        ? "U"
                       : f.kind == Formula::Kind::kEventually ? "F"
                                                              : "G (negated)";
      fail(f.position, std::string("an unbounded ") + op + " inside " + operator_name(*enclosing) +
                           ": on a finite run its value near the end depends on what happens after the run; give "
                           "it a bound, e.g. " +
                           (f.kind == Formula::Kind::kUntil ? "U[0, 10]" : "F[0, 10]"));
    }
    const Formula* inner = is_temporal(f.kind) ? &f : enclosing;
    switch (f.kind) {
      case Formula::Kind::kNot:
        check_finite(f.operands[0], !positive, inner);
        return;
      case Formula::Kind::kImplies:
        check_finite(f.operands[0], !positive, inner);
        check_finite(f.operands[1], positive, inner);
        return;
      case Formula::Kind::kIff:
        for (const auto& o : f.operands) {
          check_finite(o, true, inner);
          check_finite(o, false, inner);
        }
        return;
      default:
        for (const auto& o : f.operands) check_finite(o, positive, inner);
    }
  }

 private:
  static std::string operator_name(const Formula& f) {
    switch (f.kind) {
      case Formula::Kind::kAlways:
        return "G";
      case Formula::Kind::kEventually:
        return "F";
      case Formula::Kind::kHistorically:
        return "H";
      case Formula::Kind::kOnce:
        return "O";
      case Formula::Kind::kUntil:
        return "U";
      default:
        return "S";
    }
  }

  [[noreturn]] void fail(std::size_t position, const std::string& problem) const {
    throw SpecError(text_, position, problem);
  }

  int add(Atom atom) {
    out_.atoms.push_back(std::move(atom));
    return static_cast<int>(out_.atoms.size()) - 1;
  }

  Program program(const Expression& e) {
    Program p;
    int depth = 0;
    emit(e, p, depth);
    return p;
  }

  void emit(const Expression& e, Program& p, int& depth) {
    using Op = Instruction::Op;
    const auto push = [&](Instruction in, int delta) {
      p.code.push_back(in);
      depth += delta;
      p.stack_depth = std::max(p.stack_depth, depth);
    };
    switch (e.kind) {
      case Expression::Kind::kConstant:
        push({Op::kConstant, e.value, 0, 0}, 1);
        return;
      case Expression::Kind::kSignal:
        push(signal(e), 1);
        return;
      case Expression::Kind::kNegate:
        emit(e.operands[0], p, depth);
        push({Op::kNegate, 0, 0, 0}, 0);
        return;
      case Expression::Kind::kFunction: {
        for (const auto& o : e.operands) emit(o, p, depth);
        const int n = static_cast<int>(e.operands.size());
        if (e.name == "min" || e.name == "max") {
          push({e.name == "min" ? Op::kMin : Op::kMax, 0, 0, n}, 1 - n);
        } else {
          push({e.name == "abs"    ? Op::kAbs
                : e.name == "sqrt" ? Op::kSqrt
                : e.name == "exp"  ? Op::kExp
                                   : Op::kLog,
                0, 0, 0},
               0);
        }
        return;
      }
      default: {
        emit(e.operands[0], p, depth);
        emit(e.operands[1], p, depth);
        const Op op = e.kind == Expression::Kind::kAdd        ? Op::kAdd
                      : e.kind == Expression::Kind::kSubtract ? Op::kSubtract
                      : e.kind == Expression::Kind::kMultiply ? Op::kMultiply
                                                              : Op::kDivide;
        push({op, 0, 0, 0}, -1);
      }
    }
  }

  Instruction signal(const Expression& e) {
    using Op = Instruction::Op;
    std::vector<int> per_location(automaton_.location_count(), -1);
    bool in_state = false;
    for (LocationId l = 0; l < automaton_.location_count(); ++l) {
      if (const auto i = automaton_.location(l).layout.find_component(e.name)) {
        per_location[l] = *i;
        in_state = true;
      }
    }
    const auto discrete = automaton_.discrete_layout().find_component(e.name);
    if (in_state && discrete) {
      fail(e.position, "'" + e.name + "' names both a state component and a discrete variable of " + automaton_.name() +
                           "; rename one of them in the model");
    }
    const auto& parameters = automaton_.declarations().parameters;
    const auto parameter =
        std::find_if(parameters.begin(), parameters.end(), [&](const ParameterSpec& p) { return p.name == e.name; });
    if ((in_state || discrete) && parameter != parameters.end()) {
      fail(e.position, "'" + e.name + "' names both a signal and a parameter of " + automaton_.name() +
                           "; rename one of them in the model");
    }
    if (discrete) return {Op::kDiscrete, 0, *discrete, 0};
    // A declared parameter is a constant of the run: its value in this automaton.
    if (parameter != parameters.end()) return {Op::kConstant, parameter->default_value, 0, 0};
    if (!in_state) {
      const auto known = known_signals(automaton_);
      std::vector<std::string> names;
      for (const auto& p : parameters) names.push_back(p.name);
      std::vector<std::string> all = known;
      all.insert(all.end(), names.begin(), names.end());
      fail(e.position, "unknown signal '" + e.name + "'" + hint(e.name, all) + "; the signals of " + automaton_.name() +
                           " are: " + listing(known) + (names.empty() ? "" : "; its parameters: " + listing(names)));
    }
    const auto found = std::find(out_.state_signals.begin(), out_.state_signals.end(), per_location);
    if (found != out_.state_signals.end())
      return {Op::kState, 0, static_cast<int>(found - out_.state_signals.begin()), 0};
    out_.state_signals.push_back(std::move(per_location));
    return {Op::kState, 0, static_cast<int>(out_.state_signals.size()) - 1, 0};
  }

  const HybridAutomaton& automaton_;
  std::string_view text_;
  CompiledSpec& out_;
};

}  // namespace
}  // namespace detail

using detail::CompiledSpec;
using detail::Node;

std::vector<std::string> known_signals(const HybridAutomaton& automaton) {
  std::vector<std::string> names;
  for (LocationId l = 0; l < automaton.location_count(); ++l) {
    for (auto& n : automaton.location(l).layout.component_names()) names.push_back(std::move(n));
  }
  for (auto& n : automaton.discrete_layout().component_names()) names.push_back(std::move(n));
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  return names;
}

Spec::Spec(Formula formula, const HybridAutomaton& automaton, std::string text)
    : compiled_(std::make_unique<CompiledSpec>()) {
  CompiledSpec& c = *compiled_;
  c.text = text.empty() ? to_string(formula) : std::move(text);
  detail::Compiler compiler(automaton, c.text, c);
  compiler.check_finite(formula, true, nullptr);
  compiler.formula(formula);
  c.past_time = is_past_time(formula);
  c.formula = std::move(formula);
}

Spec Spec::parse(std::string_view text, const HybridAutomaton& automaton) {
  return Spec(parse_formula(text), automaton, std::string(text));
}

Spec::~Spec() = default;
Spec::Spec(const Spec& other) : compiled_(std::make_unique<CompiledSpec>(*other.compiled_)) {}
Spec& Spec::operator=(const Spec& other) {
  if (this != &other) compiled_ = std::make_unique<CompiledSpec>(*other.compiled_);
  return *this;
}
Spec::Spec(Spec&&) noexcept = default;
Spec& Spec::operator=(Spec&&) noexcept = default;

const Formula& Spec::formula() const { return compiled_->formula; }
const std::string& Spec::text() const { return compiled_->text; }
bool Spec::past_time() const { return compiled_->past_time; }

std::vector<SpecSample> run_samples(const SimulationResult& result) {
  std::vector<SpecSample> samples;
  samples.reserve(result.trace.size() + 2 * result.events.size());
  std::size_t jump_samples = 0;
  for (const auto& s : result.trace) {
    jump_samples += s.kind == SampleKind::kPreJump || s.kind == SampleKind::kPostJump ? 1 : 0;
  }
  const bool from_trace = jump_samples == 2 * result.events.size();
  std::size_t next_event = 0;
  const auto add_event_samples = [&](double before) {
    // A record without jump samples: the events' own pre- and post-states, in time order.
    while (!from_trace && next_event < result.events.size() && result.events[next_event].time_s <= before) {
      const EventRecord& e = result.events[next_event];
      const int edge = static_cast<int>(e.edge);
      samples.push_back({e.time_s, e.from, &e.pre_state, &e.pre_discrete, edge});
      samples.push_back({e.time_s, e.to, &e.post_state, &e.post_discrete, edge});
      ++next_event;
    }
  };
  for (const auto& s : result.trace) {
    const bool jump = s.kind == SampleKind::kPreJump || s.kind == SampleKind::kPostJump;
    if (!from_trace && jump) continue;
    if (!from_trace && s.kind != SampleKind::kInitial) add_event_samples(s.time_s);
    int edge = -1;
    if (from_trace && jump) {
      edge = static_cast<int>(result.events[next_event].edge);
      if (s.kind == SampleKind::kPostJump) ++next_event;
    }
    samples.push_back({s.time_s, s.location, &s.state, &s.discrete, edge});
  }
  add_event_samples(kUnbounded);
  return samples;
}

namespace {

using detail::at_or_after;
using detail::at_or_before;
constexpr double kInf = kUnbounded;

// G[a,b] / F[a,b] over every sample: a sliding window [lo(i), hi(i)] (both non-decreasing in i)
// with a monotonic deque, O(n).
void future_window(const std::vector<SpecSample>& s, const std::vector<double>& in, Interval w, bool minimum,
                   std::vector<double>& out) {
  const std::size_t n = s.size();
  std::deque<std::size_t> best;  // indices in the window, values monotone (the best in front)
  std::size_t lo = 0;
  std::size_t hi = 0;  // next index to enter the window
  const auto better = [&](double a, double b) { return minimum ? a <= b : a >= b; };
  for (std::size_t i = 0; i < n; ++i) {
    const double t = s[i].time_s;
    lo = std::max(lo, i);
    while (lo < n && !at_or_after(s[lo].time_s, t + w.lower)) ++lo;
    hi = std::max(hi, lo);
    while (hi < n && at_or_before(s[hi].time_s, t + w.upper)) {
      while (!best.empty() && better(in[hi], in[best.back()])) best.pop_back();
      best.push_back(hi++);
    }
    while (!best.empty() && best.front() < lo) best.pop_front();
    out[i] = best.empty() || lo >= hi ? (minimum ? kInf : -kInf) : in[best.front()];
  }
}

void until_window(const std::vector<SpecSample>& s, const std::vector<double>& phi, const std::vector<double>& psi,
                  Interval w, std::vector<double>& out) {
  const std::size_t n = s.size();
  if (w.lower == 0.0 && !w.bounded()) {
    // y_i = max(ψ_i, min(φ_i, y_{i+1})), y_n = −∞.
    double next = -kInf;
    for (std::size_t i = n; i-- > 0;) next = out[i] = std::max(psi[i], std::min(phi[i], next));
    return;
  }
  if (w.lower == 0.0) {
    // φ U[0,b] ψ = F[0,b] ψ ∧ (φ U ψ), exactly (for robustness too): if the unbounded witness j lies
    // beyond the window, the window's best ψ sample comes earlier and φ holds up to it. O(n).
    std::vector<double> within(n);
    future_window(s, psi, w, /*minimum=*/false, within);
    until_window(s, phi, psi, Interval{}, out);
    for (std::size_t i = 0; i < n; ++i) out[i] = std::min(out[i], within[i]);
    return;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double t = s[i].time_s;
    double best = -kInf;
    double prefix = kInf;  // min φ over [i, j)
    for (std::size_t j = i; j < n && at_or_before(s[j].time_s, t + w.upper); ++j) {
      if (at_or_after(s[j].time_s, t + w.lower)) best = std::max(best, std::min(psi[j], prefix));
      prefix = std::min(prefix, phi[j]);
      if (prefix <= best) break;  // no later j can do better
    }
    out[i] = best;
  }
}

}  // namespace

namespace {

// The robustness of node `upto` at every sample. Nodes are in operand-first order and a node's
// first operand's subtree is the range that ends at it, so nodes [0, upto] hold all it needs.
std::vector<double> node_signal(const CompiledSpec& c, const std::vector<SpecSample>& samples, std::size_t upto) {
  const std::size_t n = samples.size();
  std::vector<std::vector<double>> values(upto + 1);
  std::vector<double> stack(static_cast<std::size_t>(c.stack_depth) + 1);
  for (std::size_t k = 0; k <= upto; ++k) {
    values[k].resize(n);
    const Node& node = c.nodes[k];
    std::vector<double>& out = values[k];
    const auto operand = [&](int index) -> const std::vector<double>& {
      return values[static_cast<std::size_t>(index)];
    };
    switch (node.kind) {
      case Formula::Kind::kTrue:
      case Formula::Kind::kFalse:
        std::fill(out.begin(), out.end(), node.kind == Formula::Kind::kTrue ? kInf : -kInf);
        break;
      case Formula::Kind::kCompare:
      case Formula::Kind::kInLocation:
      case Formula::Kind::kEvent: {
        const detail::Atom& atom = c.atoms[static_cast<std::size_t>(node.atom)];
        for (std::size_t i = 0; i < n; ++i) out[i] = detail::atom_robustness(c, atom, samples[i], stack.data());
        break;
      }
      case Formula::Kind::kNot:
        for (std::size_t i = 0; i < n; ++i) out[i] = -operand(node.left)[i];
        break;
      case Formula::Kind::kAnd:
      case Formula::Kind::kOr:
      case Formula::Kind::kImplies:
      case Formula::Kind::kIff: {
        const auto& a = operand(node.left);
        const auto& b = operand(node.right);
        for (std::size_t i = 0; i < n; ++i) {
          switch (node.kind) {
            case Formula::Kind::kAnd:
              out[i] = std::min(a[i], b[i]);
              break;
            case Formula::Kind::kOr:
              out[i] = std::max(a[i], b[i]);
              break;
            case Formula::Kind::kImplies:
              out[i] = std::max(-a[i], b[i]);
              break;
            default:
              out[i] = std::min(std::max(-a[i], b[i]), std::max(a[i], -b[i]));
          }
        }
        break;
      }
      case Formula::Kind::kAlways:
      case Formula::Kind::kEventually:
        future_window(samples, operand(node.left), node.window, node.kind == Formula::Kind::kAlways, out);
        break;
      case Formula::Kind::kUntil:
        until_window(samples, operand(node.left), operand(node.right), node.window, out);
        break;
      case Formula::Kind::kHistorically:
      case Formula::Kind::kOnce:
      case Formula::Kind::kSince: {
        detail::PastOperator op(node.kind, node.window);
        const auto& a = operand(node.left);
        const std::vector<double>* b = node.right >= 0 ? &operand(node.right) : nullptr;
        for (std::size_t i = 0; i < n; ++i) out[i] = op.update(samples[i].time_s, a[i], b != nullptr ? (*b)[i] : 0.0);
        break;
      }
    }
    // Operands are not needed once their operator has its values.
    if (node.left >= 0) std::vector<double>().swap(values[static_cast<std::size_t>(node.left)]);
    if (node.right >= 0) std::vector<double>().swap(values[static_cast<std::size_t>(node.right)]);
  }
  return std::move(values[upto]);
}

}  // namespace

std::vector<double> robustness_signal(const Spec& spec, const std::vector<SpecSample>& samples) {
  return node_signal(spec.compiled(), samples, spec.compiled().nodes.size() - 1);
}

namespace {

// The Boolean semantics, evaluated directly from the definitions (memoised per node and sample).
class BooleanEvaluation {
 public:
  BooleanEvaluation(const CompiledSpec& c, const std::vector<SpecSample>& s)
      : c_(c), s_(s), memo_(c.nodes.size(), std::vector<signed char>(s.size(), -1)), stack_(c.stack_depth + 1) {}

  bool holds(std::size_t k, std::size_t i) {
    signed char& m = memo_[k][i];
    if (m < 0) m = compute(k, i) ? 1 : 0;
    return m == 1;
  }

 private:
  bool in_future(std::size_t i, std::size_t j, Interval w) const {
    return at_or_after(s_[j].time_s, s_[i].time_s + w.lower) && at_or_before(s_[j].time_s, s_[i].time_s + w.upper);
  }
  bool in_past(std::size_t i, std::size_t j, Interval w) const {
    return at_or_before(s_[j].time_s, s_[i].time_s - w.lower) && at_or_after(s_[j].time_s, s_[i].time_s - w.upper);
  }
  bool before_end(std::size_t i, std::size_t j, Interval w) const {
    return at_or_before(s_[j].time_s, s_[i].time_s + w.upper);
  }
  bool after_start(std::size_t i, std::size_t j, Interval w) const {
    return at_or_after(s_[j].time_s, s_[i].time_s - w.upper);
  }

  bool compute(std::size_t k, std::size_t i) {
    const Node& node = c_.nodes[k];
    const auto l = static_cast<std::size_t>(node.left);
    const auto r = static_cast<std::size_t>(node.right);
    const std::size_t n = s_.size();
    switch (node.kind) {
      case Formula::Kind::kTrue:
        return true;
      case Formula::Kind::kFalse:
        return false;
      case Formula::Kind::kCompare:
      case Formula::Kind::kInLocation:
      case Formula::Kind::kEvent:
        return detail::atom_holds(c_, c_.atoms[static_cast<std::size_t>(node.atom)], s_[i], stack_.data());
      case Formula::Kind::kNot:
        return !holds(l, i);
      case Formula::Kind::kAnd:
        return holds(l, i) && holds(r, i);
      case Formula::Kind::kOr:
        return holds(l, i) || holds(r, i);
      case Formula::Kind::kImplies:
        return !holds(l, i) || holds(r, i);
      case Formula::Kind::kIff:
        return holds(l, i) == holds(r, i);
      // The loops stop at the window's far end (samples are in time order).
      case Formula::Kind::kAlways:
      case Formula::Kind::kEventually: {
        const bool every = node.kind == Formula::Kind::kAlways;
        for (std::size_t j = i; j < n && before_end(i, j, node.window); ++j) {
          if (in_future(i, j, node.window) && holds(l, j) != every) return !every;
        }
        return every;
      }
      case Formula::Kind::kHistorically:
      case Formula::Kind::kOnce: {
        const bool every = node.kind == Formula::Kind::kHistorically;
        for (std::size_t j = i + 1; j-- > 0 && after_start(i, j, node.window);) {
          if (in_past(i, j, node.window) && holds(l, j) != every) return !every;
        }
        return every;
      }
      case Formula::Kind::kUntil: {
        // φ must hold on [i, j): walk j forward and stop at the first sample where φ fails.
        for (std::size_t j = i; j < n && before_end(i, j, node.window); ++j) {
          if (in_future(i, j, node.window) && holds(r, j)) return true;
          if (!holds(l, j)) return false;
        }
        return false;
      }
      case Formula::Kind::kSince:
        // φ must hold on (j, i]: walk j back and stop once φ fails at j (it must hold at j for j − 1).
        for (std::size_t j = i + 1; j-- > 0 && after_start(i, j, node.window);) {
          if (in_past(i, j, node.window) && holds(r, j)) return true;
          if (!holds(l, j)) return false;
        }
        return false;
    }
    return false;
  }

  const CompiledSpec& c_;
  const std::vector<SpecSample>& s_;
  std::vector<std::vector<signed char>> memo_;
  std::vector<double> stack_;
};

}  // namespace

std::vector<bool> satisfaction_signal(const Spec& spec, const std::vector<SpecSample>& samples) {
  BooleanEvaluation b(spec.compiled(), samples);
  std::vector<bool> out(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) out[i] = b.holds(spec.compiled().nodes.size() - 1, i);
  return out;
}

SpecEvaluation evaluate(const Spec& spec, const SimulationResult& result) {
  if (result.trace.empty() && result.events.empty()) {
    throw std::invalid_argument("spec '" + spec.text() + "': the run has no samples to evaluate it on");
  }
  const std::vector<SpecSample> samples = run_samples(result);
  const CompiledSpec& c = spec.compiled();
  const Node& root = c.nodes.back();
  SpecEvaluation e;
  e.witness_time_s = samples.front().time_s;
  if (root.kind == Formula::Kind::kAlways) {
    // The operand's worst sample within the window: where the run comes closest to breaking it.
    const std::vector<double> operand = node_signal(c, samples, static_cast<std::size_t>(root.left));
    e.robustness = kInf;
    const double t0 = samples.front().time_s;
    for (std::size_t j = 0; j < samples.size() && at_or_before(samples[j].time_s, t0 + root.window.upper); ++j) {
      if (at_or_after(samples[j].time_s, t0 + root.window.lower) && operand[j] < e.robustness) {
        e.robustness = operand[j];
        e.witness_time_s = samples[j].time_s;
      }
    }
  } else {
    e.robustness = robustness_signal(spec, samples).front();
  }
  if (e.robustness != 0.0) {
    e.satisfied = e.robustness > 0.0;
  } else {
    BooleanEvaluation b(c, samples);
    e.satisfied = b.holds(c.nodes.size() - 1, 0);
  }
  return e;
}

}  // namespace trady::specs
