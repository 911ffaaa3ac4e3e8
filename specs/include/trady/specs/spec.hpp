#pragma once
// A formula bound to one automaton's names and evaluated on its runs.
//
//   const Spec spec = Spec::parse("G(in(balance) -> abs(theta) < 0.3)", automaton);
//   const SpecEvaluation e = evaluate(spec, result);   // e.robustness, e.satisfied (at the start)
//
// Semantics (discrete time on the run record). A run is the sequence of its trace samples in
// order: the initial state, the output samples, and at every jump both the pre-jump and the
// post-jump state at the exact jump time (two samples with one time), then the final state. A
// formula holds of the run when it holds at the first sample.
//   - `a > b` has robustness a − b (so do >=; < and <= have b − a); an atom whose value is undefined
//     at a sample (a state component the current location does not have, sqrt of a negative
//     number) is false there, robustness −∞.
//   - in(ℓ) is true at samples in location ℓ (a pre-jump sample is in the source, a post-jump
//     sample in the target); event(label) is true at the pre- and post-jump samples of a jump with
//     that label. Their robustness is +∞ when true, −∞ when false; so are true and false.
//   - ¬ negates; ∧, G, H take the minimum; ∨, F, O the maximum; a → b is ¬a ∨ b; a ↔ b is
//     (a → b) ∧ (b → a).
//   - G[a,b] φ at sample i: φ at every sample j ≥ i with t_j − t_i in [a, b]; F[a,b] at some such j.
//     H and O look back: samples j ≤ i with t_i − t_j in [a, b]. Window bounds are inclusive, and
//     times within rounding of a bound (the tick grid's rule, 4 ulp) count as on it.
//   - φ U[a,b] ψ at i: ψ at some j ≥ i in the window and φ at every sample k with i ≤ k < j.
//     φ S[a,b] ψ at i: ψ at some j ≤ i in the window and φ at every sample k with j < k ≤ i.
//   - A window that reaches past the end of the run (or before its start) holds only the samples
//     the run has: G over an empty window is true (+∞), F is false (−∞).
//   - An unbounded future operator that decides *existence* (F, U; G under a negation) inside
//     another temporal operator is refused: on a finite run its value near the end depends on
//     what happens after the run. Give it a bound. At the outermost level `F φ` and `G φ` mean
//     "at some / every sample of the run".

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "trady/automata/hybrid_automaton.hpp"
#include "trady/automata/trace.hpp"
#include "trady/specs/formula.hpp"
#include "trady/specs/parser.hpp"

namespace trady::specs {

/// One sample of a run as a specification sees it.
struct SpecSample {
  double time_s = 0.0;
  LocationId location = 0;
  const StateVector* state = nullptr;     ///< dim n(location)
  const StateVector* discrete = nullptr;  ///< the automaton's discrete variables
  int edge = -1;                          ///< the jump this sample is the pre- or post-jump state of, or −1
};

/// The samples of a run record in the order the semantics reads them (pointers into `result`,
/// which must outlive them). A record without jump samples (a deploy log) gets them from its
/// events' pre- and post-states, placed before the trace samples at or after the jump time.
[[nodiscard]] std::vector<SpecSample> run_samples(const SimulationResult& result);

namespace detail {
struct CompiledSpec;
}

/// A formula whose names are resolved against an automaton: every signal is a state component of
/// at least one location (by the layouts' names, e.g. female.position_m.z or rotor_thrust_n[3]),
/// a discrete variable, or a declared parameter (a constant: its value in this automaton, e.g.
/// `G(x <= high_threshold)`); every in(...) is a location, every event(...) an edge label.
class Spec {
 public:
  /// @throws SpecError (with the position in `text`) for an unknown name, listing the known ones,
  /// and for an unbounded F or U inside another temporal operator.
  Spec(Formula formula, const HybridAutomaton& automaton, std::string text = "");
  /// parse_formula(text), then the constructor.
  [[nodiscard]] static Spec parse(std::string_view text, const HybridAutomaton& automaton);
  ~Spec();
  Spec(const Spec&);
  Spec& operator=(const Spec&);
  Spec(Spec&&) noexcept;
  Spec& operator=(Spec&&) noexcept;

  [[nodiscard]] const Formula& formula() const;
  /// The text it was parsed from, or the canonical text of the formula.
  [[nodiscard]] const std::string& text() const;
  /// No future operator: it can be monitored online (OnlineMonitor).
  [[nodiscard]] bool past_time() const;
  [[nodiscard]] const detail::CompiledSpec& compiled() const { return *compiled_; }

 private:
  std::unique_ptr<detail::CompiledSpec> compiled_;
};

/// Every signal name the automaton offers to specifications, sorted.
[[nodiscard]] std::vector<std::string> known_signals(const HybridAutomaton& automaton);

/// The robustness of the formula at every sample (space robustness, the semantics above).
[[nodiscard]] std::vector<double> robustness_signal(const Spec& spec, const std::vector<SpecSample>& samples);
/// The Boolean semantics at every sample, computed by a separate, direct evaluation of the
/// definitions (for testing the robustness against: where the robustness is not 0, its sign says
/// whether the formula holds).
[[nodiscard]] std::vector<bool> satisfaction_signal(const Spec& spec, const std::vector<SpecSample>& samples);

struct SpecEvaluation {
  double robustness = 0.0;  ///< at the first sample
  bool satisfied = false;   ///< robustness ≥ 0 … with the Boolean semantics deciding at 0
  /// For a spec G φ (or G[a,b] φ) at the outermost level: the time of the sample where φ is worst;
  /// otherwise the first sample's time.
  double witness_time_s = 0.0;
};

/// The spec on a whole run (an empty trace is refused with std::invalid_argument).
[[nodiscard]] SpecEvaluation evaluate(const Spec& spec, const SimulationResult& result);

/// Evaluates a past-time spec sample by sample, as a deployment sees its run: update() returns the
/// robustness at the new sample, equal to robustness_signal() at that sample of the whole run.
/// Memory is bounded by the samples within the spec's largest bounded past window.
class OnlineMonitor {
 public:
  /// @throws SpecError if the spec has a future operator (naming it and its position).
  explicit OnlineMonitor(const Spec& spec);
  ~OnlineMonitor();
  OnlineMonitor(OnlineMonitor&&) noexcept;
  OnlineMonitor& operator=(OnlineMonitor&&) noexcept;

  /// The next sample (times non-decreasing, of the automaton the spec was bound to); returns its
  /// robustness. Throws nothing but std::bad_alloc (a bounded window's buffer grows with the
  /// samples it holds).
  double update(const SpecSample& sample);
  void reset() noexcept;
  [[nodiscard]] const Spec& spec() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace trady::specs
