#include "trady/verification/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include <boost/math/distributions/normal.hpp>
#include <boost/math/special_functions/beta.hpp>

namespace trady {
namespace {

void require(bool condition, const std::string& message) {
  if (!condition) throw std::invalid_argument(message);
}

void check_counts(long successes, long trials, const char* what) {
  require(trials >= 0, std::string(what) + ": trials must be ≥ 0 (got " + std::to_string(trials) + ")");
  require(successes >= 0 && successes <= trials, std::string(what) + ": successes must be in [0, trials] (got " +
                                                     std::to_string(successes) + " of " + std::to_string(trials) + ")");
}

void check_confidence(double confidence, const char* what) {
  require(confidence > 0.0 && confidence < 1.0,
          std::string(what) + ": confidence must be in (0, 1), e.g. 0.95 (got " + std::to_string(confidence) + ")");
}

// log C(n, k) via log-gamma.
double log_choose(long n, long k) {
  return std::lgamma(static_cast<double>(n) + 1.0) - std::lgamma(static_cast<double>(k) + 1.0) -
         std::lgamma(static_cast<double>(n - k) + 1.0);
}

}  // namespace

double normal_quantile(double p) {
  require(p > 0.0 && p < 1.0, "normal_quantile: p must be in (0, 1) (got " + std::to_string(p) + ")");
  return boost::math::quantile(boost::math::normal_distribution<double>(0.0, 1.0), p);
}

BinomialInterval wilson_interval(long successes, long trials, double confidence) {
  check_counts(successes, trials, "wilson_interval");
  check_confidence(confidence, "wilson_interval");
  BinomialInterval interval{0.0, 1.0, confidence};
  if (trials == 0) return interval;
  const double n = static_cast<double>(trials);
  const double p_hat = static_cast<double>(successes) / n;
  const double z = normal_quantile(1.0 - 0.5 * (1.0 - confidence));
  const double z2 = z * z;
  const double denominator = 1.0 + z2 / n;
  const double centre = (p_hat + z2 / (2.0 * n)) / denominator;
  const double half = z * std::sqrt(p_hat * (1.0 - p_hat) / n + z2 / (4.0 * n * n)) / denominator;
  // At k = 0 and k = n the bounds are exactly 0 and 1; avoid rounding just beside them.
  interval.lower = successes == 0 ? 0.0 : std::max(0.0, centre - half);
  interval.upper = successes == trials ? 1.0 : std::min(1.0, centre + half);
  return interval;
}

BinomialInterval clopper_pearson_interval(long successes, long trials, double confidence) {
  check_counts(successes, trials, "clopper_pearson_interval");
  check_confidence(confidence, "clopper_pearson_interval");
  BinomialInterval interval{0.0, 1.0, confidence};
  if (trials == 0) return interval;
  const double alpha = 1.0 - confidence;
  const double k = static_cast<double>(successes);
  const double n = static_cast<double>(trials);
  if (successes > 0) interval.lower = boost::math::ibeta_inv(k, n - k + 1.0, 0.5 * alpha);
  if (successes < trials) interval.upper = boost::math::ibeta_inv(k + 1.0, n - k, 1.0 - 0.5 * alpha);
  return interval;
}

double fisher_exact_p_value(long k1, long n1, long k2, long n2) {
  check_counts(k1, n1, "fisher_exact_p_value (first sample)");
  check_counts(k2, n2, "fisher_exact_p_value (second sample)");
  // Given the margins, the first sample's successes X follow the hypergeometric law
  // P(X = x) = C(K, x) C(N − K, n1 − x) / C(N, n1), x in [max(0, n1 − (N − K)), min(n1, K)].
  const long total = n1 + n2;
  const long successes = k1 + k2;
  if (n1 == 0 || n2 == 0 || successes == 0 || successes == total) return 1.0;
  const double log_denominator = log_choose(total, n1);
  auto log_probability = [&](long x) {
    return log_choose(successes, x) + log_choose(total - successes, n1 - x) - log_denominator;
  };
  const long lo = std::max(0L, n1 - (total - successes));
  const long hi = std::min(n1, successes);
  const double observed = log_probability(k1);
  // Tables "at most as likely" as the observed one, with R's relative tolerance against rounding.
  const double cutoff = observed + std::log1p(1e-7);
  double p = 0.0;
  for (long x = lo; x <= hi; ++x) {
    const double lp = log_probability(x);
    if (lp <= cutoff) p += std::exp(lp);
  }
  return std::min(1.0, p);
}

bool consistent(long k, long n, const BinomialInterval& ours) {
  return clopper_pearson_interval(k, n, ours.confidence).overlaps(ours);
}

RateComparison compare_rates(long k, long n, long our_k, long our_n, double confidence) {
  RateComparison c;
  c.theirs = clopper_pearson_interval(k, n, confidence);
  c.ours = clopper_pearson_interval(our_k, our_n, confidence);
  c.intervals_overlap = c.theirs.overlaps(c.ours);
  c.fisher_p_value = fisher_exact_p_value(k, n, our_k, our_n);
  c.consistent = c.intervals_overlap;
  return c;
}

std::string_view to_string(SprtDecision decision) {
  switch (decision) {
    case SprtDecision::kAcceptH1:
      return "accept_h1";
    case SprtDecision::kAcceptH0:
      return "accept_h0";
    case SprtDecision::kUndecided:
      return "undecided";
  }
  return "undecided";
}

SprtResult sprt(const std::vector<bool>& outcomes, double p0, double p1, double alpha, double beta) {
  require(p0 > 0.0 && p0 < p1 && p1 < 1.0,
          "sprt: need 0 < p0 < p1 < 1 (got p0 = " + std::to_string(p0) + ", p1 = " + std::to_string(p1) + ")");
  require(alpha > 0.0 && alpha < 0.5, "sprt: alpha must be in (0, 0.5) (got " + std::to_string(alpha) + ")");
  require(beta > 0.0 && beta < 0.5, "sprt: beta must be in (0, 0.5) (got " + std::to_string(beta) + ")");
  SprtResult r;
  r.p0 = p0;
  r.p1 = p1;
  r.alpha = alpha;
  r.beta = beta;
  r.lower_threshold = std::log(beta / (1.0 - alpha));
  r.upper_threshold = std::log((1.0 - beta) / alpha);
  const double step_success = std::log(p1 / p0);
  const double step_failure = std::log((1.0 - p1) / (1.0 - p0));
  for (const bool success : outcomes) {
    ++r.runs_used;
    if (success) ++r.successes_used;
    r.log_likelihood_ratio += success ? step_success : step_failure;
    if (r.log_likelihood_ratio >= r.upper_threshold) {
      r.decision = SprtDecision::kAcceptH1;
      return r;
    }
    if (r.log_likelihood_ratio <= r.lower_threshold) {
      r.decision = SprtDecision::kAcceptH0;
      return r;
    }
  }
  return r;
}

SprtResult sprt_at_least(const std::vector<bool>& outcomes, double theta, double delta, double alpha, double beta) {
  require(delta > 0.0,
          "sprt_at_least: the indifference half-width delta must be > 0 (got " + std::to_string(delta) + ")");
  require(theta - delta > 0.0 && theta + delta < 1.0,
          "sprt_at_least: need 0 < theta − delta and theta + delta < 1 (got theta = " + std::to_string(theta) +
              ", delta = " + std::to_string(delta) + "); choose a smaller delta");
  return sprt(outcomes, theta - delta, theta + delta, alpha, beta);
}

double sample_quantile(std::vector<double> values, double q) {
  require(!values.empty(), "sample_quantile: the sample is empty");
  require(q >= 0.0 && q <= 1.0, "sample_quantile: q must be in [0, 1] (got " + std::to_string(q) + ")");
  for (const double v : values) require(std::isfinite(v), "sample_quantile: the sample holds a non-finite value");
  std::sort(values.begin(), values.end());
  const double h = static_cast<double>(values.size() - 1) * q;
  const auto i = static_cast<std::size_t>(std::floor(h));
  if (i + 1 >= values.size()) return values.back();
  return values[i] + (h - static_cast<double>(i)) * (values[i + 1] - values[i]);
}

DistributionSummary summarize_distribution(const std::vector<double>& values) {
  DistributionSummary s;
  if (values.empty()) return s;
  for (const double v : values) {
    require(std::isfinite(v), "summarize_distribution: the sample holds a non-finite value");
  }
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  s.count = static_cast<long>(sorted.size());
  s.min = sorted.front();
  s.max = sorted.back();
  s.median = sample_quantile(sorted, 0.5);
  s.p90 = sample_quantile(sorted, 0.9);
  s.mean = std::accumulate(sorted.begin(), sorted.end(), 0.0) / static_cast<double>(sorted.size());
  return s;
}

}  // namespace trady
