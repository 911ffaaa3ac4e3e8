#pragma once
// Statistics for Monte Carlo campaigns: confidence intervals for a success probability (Wilson,
// Clopper–Pearson), Wald's sequential probability ratio test for a Bernoulli rate, Fisher's exact
// test for two observed rates, and order-statistic summaries of a sample.
//
// All functions are pure and deterministic; none of them draws random numbers.

#include <string_view>
#include <vector>

namespace trady {

/// A two-sided confidence interval [lower, upper] ⊆ [0, 1] for a binomial success probability.
struct BinomialInterval {
  double lower = 0.0;
  double upper = 1.0;
  double confidence = 0.95;  ///< nominal coverage, in (0, 1)

  [[nodiscard]] bool contains(double p) const { return lower <= p && p <= upper; }
  [[nodiscard]] double width() const { return upper - lower; }
  /// Whether the two intervals share at least one point (closed intervals).
  [[nodiscard]] bool overlaps(const BinomialInterval& other) const {
    return lower <= other.upper && other.lower <= upper;
  }
};

/// Φ⁻¹(p): the p-quantile of the standard normal distribution, p in (0, 1)
/// (e.g. normal_quantile(0.975) = 1.959964).
/// @throws std::invalid_argument for p outside (0, 1).
double normal_quantile(double p);

/// Wilson's score interval: the p with |k/n − p| ≤ z √(p(1 − p)/n), z = Φ⁻¹(1 − (1 − confidence)/2).
/// Good coverage even for small n and rates near 0 or 1 (unlike the Wald interval k/n ± z·se).
/// For n = 0 (no trials, no information) the interval is [0, 1].
/// @throws std::invalid_argument unless 0 ≤ successes ≤ trials and confidence is in (0, 1).
BinomialInterval wilson_interval(long successes, long trials, double confidence = 0.95);

/// The exact (Clopper–Pearson) interval: lower = B⁻¹(α/2; k, n − k + 1) (0 for k = 0) and
/// upper = B⁻¹(1 − α/2; k + 1, n − k) (1 for k = n), B⁻¹ the inverse regularized incomplete beta
/// function, α = 1 − confidence. Equivalently P(X ≥ k | lower) = α/2 and P(X ≤ k | upper) = α/2 for
/// X ~ Binomial(n, p). Its coverage is at least `confidence` for every p (it is conservative).
/// For n = 0 the interval is [0, 1].
/// @throws std::invalid_argument as wilson_interval().
BinomialInterval clopper_pearson_interval(long successes, long trials, double confidence = 0.95);

/// Fisher's exact test for the 2×2 table [[k1, n1 − k1], [k2, n2 − k2]] (two samples of Bernoulli
/// trials): the two-sided p-value, i.e. the probability under the hypergeometric law of the table
/// given its margins (H0: equal rates) of every table at most as likely as the observed one (with
/// a relative tolerance of 1e-7 for ties, as R's fisher.test). 1 when a margin is empty.
/// @throws std::invalid_argument unless 0 ≤ k1 ≤ n1 and 0 ≤ k2 ≤ n2.
double fisher_exact_p_value(long k1, long n1, long k2, long n2);

/// Whether an observed k/n (e.g. the paper's 13/15 assemblies) is consistent with a rate we
/// estimated: the Clopper–Pearson interval of k/n at ours.confidence overlaps `ours`.
/// @throws std::invalid_argument as clopper_pearson_interval().
bool consistent(long k, long n, const BinomialInterval& ours);

/// Two observed rates side by side: k/n (e.g. published) against ours (e.g. a campaign's).
struct RateComparison {
  BinomialInterval theirs;  ///< Clopper–Pearson of k/n
  BinomialInterval ours;    ///< Clopper–Pearson of our k/n
  bool intervals_overlap = false;
  double fisher_p_value = 1.0;  ///< two-sided, fisher_exact_p_value(k, n, our_k, our_n)
  /// intervals_overlap (the definition of consistent(); the p-value is reported beside it).
  bool consistent = false;
};

/// Both Clopper–Pearson intervals at `confidence`, their overlap and Fisher's p-value.
/// @throws std::invalid_argument as clopper_pearson_interval() and fisher_exact_p_value().
RateComparison compare_rates(long k, long n, long our_k, long our_n, double confidence = 0.95);

/// What a sequential probability ratio test concluded.
enum class SprtDecision {
  kAcceptH1,   ///< "P ≥ p1": the rate is at least the upper hypothesis
  kAcceptH0,   ///< "P ≤ p0": the rate is at most the lower hypothesis
  kUndecided,  ///< the outcomes ran out before the log-likelihood ratio left (log B, log A)
};

/// "accept_h1", "accept_h0", "undecided".
std::string_view to_string(SprtDecision decision);

struct SprtResult {
  SprtDecision decision = SprtDecision::kUndecided;
  /// Σ log(P(xᵢ | p1) / P(xᵢ | p0)) over the outcomes used.
  double log_likelihood_ratio = 0.0;
  long runs_used = 0;  ///< outcomes read until the decision (all of them when undecided)
  long successes_used = 0;
  double lower_threshold = 0.0;  ///< log B = log(β / (1 − α)): accept H0 at or below it
  double upper_threshold = 0.0;  ///< log A = log((1 − β) / α): accept H1 at or above it
  double p0 = 0.0;
  double p1 = 0.0;
  double alpha = 0.0;
  double beta = 0.0;
};

/// Wald's SPRT for a Bernoulli success probability P, reading `outcomes` (true = success) in order:
/// H0: P ≤ p0 against H1: P ≥ p1, with error probabilities α = P(accept H1 | P = p0) and
/// β = P(accept H0 | P = p1) (approximately, by Wald's bounds A = (1 − β)/α, B = β/(1 − α)). The test
/// stops at the first outcome at which the log-likelihood ratio leaves (log B, log A); later
/// outcomes are ignored. Because the outcomes of a campaign are independent and identically
/// distributed, reading a finished campaign in run order is the same as running it sequentially.
///
/// To answer "is P(success) ≥ θ?" use p0 = θ − δ and p1 = θ + δ with an indifference half-width δ
/// (default 0.05, see sprt_at_least()): rates within (θ − δ, θ + δ) may go either way.
/// @throws std::invalid_argument unless 0 < p0 < p1 < 1 and α, β are in (0, 0.5).
SprtResult sprt(const std::vector<bool>& outcomes, double p0, double p1, double alpha, double beta);

/// sprt(outcomes, θ − δ, θ + δ, α, β): "is P(success) ≥ θ?" with indifference half-width δ.
/// @throws std::invalid_argument unless 0 < θ − δ and θ + δ < 1, δ > 0, and as sprt().
SprtResult sprt_at_least(const std::vector<bool>& outcomes, double theta, double delta = 0.05, double alpha = 0.05,
                         double beta = 0.05);

/// The q-quantile of a sample, q in [0, 1], by linear interpolation between order statistics
/// (Hyndman & Fan type 7, the default of R and NumPy): with the sorted values x₀ ≤ … ≤ x_{n−1} and
/// h = (n − 1) q, Q(q) = x_⌊h⌋ + (h − ⌊h⌋)(x_⌊h⌋+1 − x_⌊h⌋). Q(0) is the minimum, Q(1) the maximum,
/// Q(0.5) the usual median.
/// @throws std::invalid_argument for an empty sample, a non-finite value, or q outside [0, 1].
double sample_quantile(std::vector<double> values, double q);

/// Order statistics of a sample (quantiles as sample_quantile()).
struct DistributionSummary {
  long count = 0;
  double min = 0.0;
  double median = 0.0;
  double p90 = 0.0;  ///< the 0.9-quantile
  double max = 0.0;
  double mean = 0.0;
};

/// min / median / p90 / max and mean of `values`; all zero with count 0 for an empty sample.
/// @throws std::invalid_argument for a non-finite value.
DistributionSummary summarize_distribution(const std::vector<double>& values);

}  // namespace trady
