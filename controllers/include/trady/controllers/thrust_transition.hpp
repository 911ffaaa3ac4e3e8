#pragma once
// Thrust transition at a model switch (equation:trans_lambda, equation:trans_sum, equation:weight_func).

#include <Eigen/Core>

#include "trady/controllers/thrust_vector.hpp"

namespace trady {

/// Settings of the transition. The paper uses a = 0.9 per control cycle at 40 Hz (0.025 s), which
/// gives W = 0.99 after 120 cycles, about 3 s.
struct ThrustTransitionOptions {
  double rate_per_cycle = 0.9;  ///< a in W(k) = 1 − 1/(a k + 1), [1/cycle], > 0
  bool enabled = true;          ///< false: apply() passes the thrusts through unchanged (ablation)
};

/// Blends the total thrust from the value frozen at a switch to that of the new controller.
///
/// At the switch, start() freezes S_before = Σ|λ_i| of the thrusts commanded just before it (the
/// paper's S_unit when docking; when undocking the assembled total). Each later control cycle k =
/// 0, 1, 2, … calls apply(λ_new) once: with S_new = Σ|λ_new,i| (S_assem) and W = W(k),
///   S_trans = W S_new + (1 − W) S_before          (equation:trans_sum)
///   λ_trans = (S_trans / S_new) λ_new             (equation:trans_lambda)
/// so the direction of the new command is kept and only its total is blended. The two vectors
/// may have different lengths (4 rotors ↔ 8 rotors); they must describe the same set of physical
/// rotors for the totals to be comparable (e.g. one unit's four rotors on both sides, or all eight).
/// Scaling can push a rotor beyond its limit: saturate after apply(). At most kMaxRotors rotors.
class ThrustTransition {
 public:
  /// @throws std::invalid_argument if rate_per_cycle is not a finite number > 0.
  explicit ThrustTransition(const ThrustTransitionOptions& options = {});

  /// W(k) = 1 − 1/(a k + 1) for k ≥ 0 control cycles since the switch (equation:weight_func).
  [[nodiscard]] static double weight(double cycles, double rate_per_cycle);
  [[nodiscard]] double weight(double cycles) const { return weight(cycles, options_.rate_per_cycle); }

  /// Freezes S_before = Σ|λ_i| and restarts the cycle count at 0.
  /// @throws std::invalid_argument if an entry is not finite.
  void start(const Eigen::Ref<const Eigen::VectorXd>& thrusts_before_switch_n);
  /// Freezes S_before directly [N] (≥ 0) and restarts the cycle count at 0.
  void start(double total_thrust_before_switch_n);
  /// Ends the transition: apply() passes through from now on.
  void stop() { active_ = false; }

  /// λ_trans for this cycle, then advances the cycle count. Passes λ_new through unchanged when
  /// disabled, not started, or S_new = 0 (nothing to scale).
  /// @throws std::invalid_argument if an entry is not finite or there are more than kMaxRotors.
  ThrustVector apply(const Eigen::Ref<const Eigen::VectorXd>& new_thrusts_n);

  /// S_trans for a given S_new at the current cycle, without advancing (equation:trans_sum).
  [[nodiscard]] double blended_total(double new_total_n) const;

  [[nodiscard]] bool active() const { return active_ && options_.enabled; }
  [[nodiscard]] long cycles_since_start() const { return cycles_; }
  [[nodiscard]] double frozen_total_n() const { return frozen_total_n_; }
  [[nodiscard]] double current_weight() const { return weight(static_cast<double>(cycles_)); }
  [[nodiscard]] const ThrustTransitionOptions& options() const { return options_; }

 private:
  ThrustTransitionOptions options_;
  double frozen_total_n_ = 0.0;
  long cycles_ = 0;
  bool active_ = false;
};

}  // namespace trady
