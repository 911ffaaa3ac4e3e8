#pragma once
// Wind gusts as a coloured-noise force: a 3-D first-order Gauss–Markov (Ornstein–Uhlenbeck) process.
//
// Each axis k follows dX = −(X − μ_k)/T dt + σ_k √(2/T) dW, whose stationary law is N(μ_k, σ_k²) and
// whose autocorrelation is Cov(X(t), X(t + h)) = σ_k² e^{−|h|/T}. It is stepped with its exact
// discretisation X ← μ + φ (X − μ) + σ √(1 − φ²) w, φ = e^{−dt/T}, w ~ N(0, 1), so any step size
// (for instance the 40 Hz control period) gives the right statistics at the sample times.

#include <Eigen/Core>
#include <random>

namespace trady {

/// Gust parameters (force in {W} [N]).
struct GustParameters {
  bool enabled = false;
  double scale = 1.0;                                        ///< multiplies the whole force (mean too)
  Eigen::Vector3d mean_n = Eigen::Vector3d::Zero();          ///< μ [N]
  Eigen::Vector3d sigma_n = Eigen::Vector3d(0.2, 0.2, 0.1);  ///< stationary standard deviation σ ≥ 0 [N]
  double correlation_time_s = 1.0;                           ///< T > 0 [s]
};

/// @throws std::invalid_argument for σ < 0, T ≤ 0, or non-finite values.
void validate(const GustParameters& parameters);

/// One gust stream. Holds only its current value; the random engine is passed in by the caller
/// (one seeded engine per run, never a global one).
class GustProcess {
 public:
  /// @throws std::invalid_argument via validate().
  explicit GustProcess(GustParameters parameters);

  /// Draws the state from the stationary law N(μ, σ²) (the natural start of a run).
  void reset(std::mt19937_64& engine);
  /// Sets the state to a given value [N] (before scaling).
  void reset_to(const Eigen::Vector3d& value_n) { value_n_ = value_n; }
  /// Advances by dt ≥ 0 [s] with the exact discretisation. @throws std::invalid_argument for dt < 0.
  void step(double dt_s, std::mt19937_64& engine);

  /// The force to apply [N] in {W}: scale · X if enabled, else zero.
  [[nodiscard]] Eigen::Vector3d force_n() const;
  /// The process value X [N] (unscaled, regardless of `enabled`).
  [[nodiscard]] const Eigen::Vector3d& value_n() const { return value_n_; }
  [[nodiscard]] const GustParameters& parameters() const { return parameters_; }

 private:
  GustParameters parameters_;
  Eigen::Vector3d value_n_;
};

}  // namespace trady
