// Statistics for campaigns: intervals against published values and against a second method
// (binomial tails summed here, the score equation solved here), Fisher's exact test against exact
// fractions and brute-force enumeration, the SPRT's error rates on seeded Bernoulli streams, and
// sample quantiles. Case counts and seeds: RC_PARAMS="max_success=N seed=S".

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <random>
#include <stdexcept>
#include <vector>

#include "trady/verification/statistics.hpp"

namespace trady {
namespace {

// The properties draw the same cases on every run unless RC_PARAMS says otherwise (RapidCheck reads
// it on the first property, after static initialisation).
struct FixedRapidCheckSeed {
  FixedRapidCheckSeed() { ::setenv("RC_PARAMS", "seed=1729", /*overwrite=*/0); }
};
const FixedRapidCheckSeed fixed_rapidcheck_seed;

constexpr double kZ975 = 1.959963984540054;  // Φ⁻¹(0.975), from tables

// --- a second method, written independently of the library ---------------------------------

// C(n, k) as a double by the multiplicative formula (exact enough for n ≤ 200).
double choose(long n, long k) {
  double c = 1.0;
  for (long i = 1; i <= k; ++i) c = c * static_cast<double>(n - k + i) / static_cast<double>(i);
  return c;
}

// P(X ≥ k) and P(X ≤ k) for X ~ Binomial(n, p), summed term by term.
double tail_at_least(long k, long n, double p) {
  double s = 0.0;
  for (long i = k; i <= n; ++i) s += choose(n, i) * std::pow(p, i) * std::pow(1.0 - p, n - i);
  return s;
}
double tail_at_most(long k, long n, double p) {
  double s = 0.0;
  for (long i = 0; i <= k; ++i) s += choose(n, i) * std::pow(p, i) * std::pow(1.0 - p, n - i);
  return s;
}

// Fisher's two-sided p by enumerating every table with the observed margins.
double fisher_by_enumeration(long k1, long n1, long k2, long n2) {
  const long total = n1 + n2;
  const long successes = k1 + k2;
  auto probability = [&](long x) {
    return choose(successes, x) * choose(total - successes, n1 - x) / choose(total, n1);
  };
  const double observed = probability(k1);
  double p = 0.0;
  for (long x = 0; x <= n1; ++x) {
    if (x > successes || n1 - x > total - successes) continue;
    const double q = probability(x);
    if (q <= observed * (1.0 + 1e-7)) p += q;
  }
  return std::min(1.0, p);
}

// --- published values --------------------------------------------------------------------------

struct Published {
  long k;
  long n;
  double cp_lower, cp_upper;  // Clopper–Pearson 95 %
  double w_lower, w_upper;    // Wilson 95 %
};

// Standard tabulated values (e.g. R's binom.test and prop.test(correct = FALSE), to four places).
const Published kPublished[] = {
    {13, 15, 0.5954, 0.9834, 0.6212, 0.9626},
    {15, 15, 0.7820, 1.0000, 0.7961, 1.0000},
    {0, 10, 0.0000, 0.3085, 0.0000, 0.2775},
    {50, 100, 0.3983, 0.6017, 0.4038, 0.5962},
};

TEST(NormalQuantile, MatchesTables) {
  EXPECT_NEAR(normal_quantile(0.975), kZ975, 1e-12);
  EXPECT_NEAR(normal_quantile(0.995), 2.5758293035489, 1e-10);
  EXPECT_NEAR(normal_quantile(0.5), 0.0, 1e-15);
  EXPECT_NEAR(normal_quantile(0.025), -kZ975, 1e-12);
  EXPECT_THROW(normal_quantile(0.0), std::invalid_argument);
  EXPECT_THROW(normal_quantile(1.0), std::invalid_argument);
}

TEST(ClopperPearson, MatchesPublishedValues) {
  for (const Published& c : kPublished) {
    const BinomialInterval i = clopper_pearson_interval(c.k, c.n);
    EXPECT_NEAR(i.lower, c.cp_lower, 5e-5) << c.k << "/" << c.n;
    EXPECT_NEAR(i.upper, c.cp_upper, 5e-5) << c.k << "/" << c.n;
    EXPECT_DOUBLE_EQ(i.confidence, 0.95);
  }
  // 15/15: the lower bound has the closed form (α/2)^(1/n).
  EXPECT_NEAR(clopper_pearson_interval(15, 15).lower, std::pow(0.025, 1.0 / 15.0), 1e-12);
  EXPECT_EQ(clopper_pearson_interval(15, 15).upper, 1.0);
  EXPECT_EQ(clopper_pearson_interval(0, 10).lower, 0.0);
}

TEST(ClopperPearson, BoundsSolveTheBinomialTailEquations) {
  // Second method: at the bounds, P(X ≥ k | lower) = α/2 and P(X ≤ k | upper) = α/2.
  for (const Published& c : kPublished) {
    const BinomialInterval i = clopper_pearson_interval(c.k, c.n);
    if (c.k > 0) {
      EXPECT_NEAR(tail_at_least(c.k, c.n, i.lower), 0.025, 1e-9) << c.k << "/" << c.n;
    }
    if (c.k < c.n) {
      EXPECT_NEAR(tail_at_most(c.k, c.n, i.upper), 0.025, 1e-9) << c.k << "/" << c.n;
    }
  }
  const BinomialInterval i99 = clopper_pearson_interval(7, 40, 0.99);
  EXPECT_NEAR(tail_at_least(7, 40, i99.lower), 0.005, 1e-9);
  EXPECT_NEAR(tail_at_most(7, 40, i99.upper), 0.005, 1e-9);
}

TEST(Wilson, MatchesPublishedValues) {
  for (const Published& c : kPublished) {
    const BinomialInterval i = wilson_interval(c.k, c.n);
    EXPECT_NEAR(i.lower, c.w_lower, 5e-5) << c.k << "/" << c.n;
    EXPECT_NEAR(i.upper, c.w_upper, 5e-5) << c.k << "/" << c.n;
  }
}

TEST(Wilson, BoundsSolveTheScoreEquation) {
  // Second method: the bounds are the roots of (p̂ − p)² = z² p (1 − p) / n, a quadratic in p.
  for (const Published& c : kPublished) {
    const double n = static_cast<double>(c.n);
    const double ph = static_cast<double>(c.k) / n;
    const double z2 = kZ975 * kZ975;
    const double a = 1.0 + z2 / n;
    const double b = -(2.0 * ph + z2 / n);
    const double cc = ph * ph;
    const double root = std::sqrt(std::max(0.0, b * b - 4.0 * a * cc));
    const BinomialInterval i = wilson_interval(c.k, c.n);
    EXPECT_NEAR(i.lower, (-b - root) / (2.0 * a), 1e-12) << c.k << "/" << c.n;
    EXPECT_NEAR(i.upper, (-b + root) / (2.0 * a), 1e-12) << c.k << "/" << c.n;
  }
}

TEST(Intervals, NoTrialsMeansNoInformation) {
  for (const BinomialInterval& i : {wilson_interval(0, 0), clopper_pearson_interval(0, 0)}) {
    EXPECT_EQ(i.lower, 0.0);
    EXPECT_EQ(i.upper, 1.0);
  }
}

TEST(Intervals, RejectImpossibleCountsAndLevels) {
  EXPECT_THROW(wilson_interval(3, 2), std::invalid_argument);
  EXPECT_THROW(wilson_interval(-1, 2), std::invalid_argument);
  EXPECT_THROW(clopper_pearson_interval(0, -1), std::invalid_argument);
  EXPECT_THROW(clopper_pearson_interval(1, 2, 1.0), std::invalid_argument);
  EXPECT_THROW(wilson_interval(1, 2, 0.0), std::invalid_argument);
}

TEST(Fisher, MatchesExactFractions) {
  // [[13, 2], [15, 0]]: P(x) = C(28, x) C(2, 15 − x) / C(30, 15); two-sided p = P(13) + P(15)
  // = 2 · 37442160 / 155117520.
  EXPECT_NEAR(fisher_exact_p_value(13, 15, 15, 15), 2.0 * 37442160.0 / 155117520.0, 1e-12);
  // The lady tasting tea, [[3, 1], [1, 3]]: p = (1 + 16 + 16 + 1) / 70.
  EXPECT_NEAR(fisher_exact_p_value(3, 4, 1, 4), 34.0 / 70.0, 1e-12);
  // Equal rates: p = 1.
  EXPECT_NEAR(fisher_exact_p_value(5, 10, 5, 10), 1.0, 1e-12);
  // Empty margins.
  EXPECT_EQ(fisher_exact_p_value(0, 0, 3, 5), 1.0);
  EXPECT_EQ(fisher_exact_p_value(4, 4, 5, 5), 1.0);
  EXPECT_THROW(fisher_exact_p_value(5, 4, 1, 1), std::invalid_argument);
}

TEST(Consistency, PaperFiguresAgainstCampaignRates) {
  // 13/15 against 170/200 (85 %): clearly consistent.
  EXPECT_TRUE(consistent(13, 15, clopper_pearson_interval(170, 200)));
  // 13/15 against 0/100: the intervals are far apart.
  EXPECT_FALSE(consistent(13, 15, clopper_pearson_interval(0, 100)));
  const RateComparison c = compare_rates(13, 15, 170, 200);
  EXPECT_TRUE(c.intervals_overlap);
  EXPECT_TRUE(c.consistent);
  EXPECT_NEAR(c.fisher_p_value, fisher_by_enumeration(13, 15, 170, 200), 1e-9);
  EXPECT_GT(c.fisher_p_value, 0.5);
  const RateComparison far = compare_rates(13, 15, 20, 200);
  EXPECT_FALSE(far.consistent);
  EXPECT_LT(far.fisher_p_value, 1e-6);
}

RC_GTEST_PROP(Fisher, AgreesWithEnumeration, ()) {
  const long n1 = *rc::gen::inRange(1L, 40L);
  const long n2 = *rc::gen::inRange(1L, 40L);
  const long k1 = *rc::gen::inRange(0L, n1 + 1);
  const long k2 = *rc::gen::inRange(0L, n2 + 1);
  const double p = fisher_exact_p_value(k1, n1, k2, n2);
  RC_ASSERT(p > 0.0);
  RC_ASSERT(p <= 1.0);
  RC_ASSERT(std::abs(p - fisher_by_enumeration(k1, n1, k2, n2)) < 1e-9);
  // Symmetric in the two samples.
  RC_ASSERT(std::abs(p - fisher_exact_p_value(k2, n2, k1, n1)) < 1e-9);
}

RC_GTEST_PROP(Intervals, ContainTheObservedRate, ()) {
  const long n = *rc::gen::inRange(1L, 2000L);
  const long k = *rc::gen::inRange(0L, n + 1);
  const double confidence = *rc::gen::element(0.8, 0.9, 0.95, 0.99);
  const double rate = static_cast<double>(k) / static_cast<double>(n);
  for (const BinomialInterval& i : {wilson_interval(k, n, confidence), clopper_pearson_interval(k, n, confidence)}) {
    RC_ASSERT(i.lower >= 0.0);
    RC_ASSERT(i.upper <= 1.0);
    RC_ASSERT(i.contains(rate));
  }
}

RC_GTEST_PROP(Intervals, ShrinkWithMoreTrialsAtTheSameRate, ()) {
  const long n = *rc::gen::inRange(1L, 500L);
  const long k = *rc::gen::inRange(0L, n + 1);
  const long m = *rc::gen::inRange(2L, 5L);
  RC_ASSERT(wilson_interval(m * k, m * n).width() < wilson_interval(k, n).width());
  RC_ASSERT(clopper_pearson_interval(m * k, m * n).width() < clopper_pearson_interval(k, n).width());
}

RC_GTEST_PROP(Intervals, WidenWithTheConfidenceLevel, ()) {
  const long n = *rc::gen::inRange(1L, 500L);
  const long k = *rc::gen::inRange(0L, n + 1);
  RC_ASSERT(wilson_interval(k, n, 0.99).width() > wilson_interval(k, n, 0.9).width());
  RC_ASSERT(clopper_pearson_interval(k, n, 0.99).width() > clopper_pearson_interval(k, n, 0.9).width());
}

// --- SPRT --------------------------------------------------------------------------------------

// A seeded Bernoulli(p) stream of length n (the engine's raw bits, so the same on every platform).
std::vector<bool> bernoulli_stream(double p, long n, std::mt19937_64& engine) {
  std::vector<bool> out(static_cast<std::size_t>(n));
  for (long i = 0; i < n; ++i) out[static_cast<std::size_t>(i)] = static_cast<double>(engine() >> 11) * 0x1.0p-53 < p;
  return out;
}

struct ErrorRates {
  double accept_h1 = 0.0;
  double accept_h0 = 0.0;
  double undecided = 0.0;
  double mean_runs = 0.0;
};

ErrorRates simulate_sprt(double true_p, double p0, double p1, int repetitions, std::uint64_t seed) {
  std::mt19937_64 engine(seed);
  ErrorRates r;
  for (int k = 0; k < repetitions; ++k) {
    const SprtResult s = sprt(bernoulli_stream(true_p, 2000, engine), p0, p1, 0.05, 0.05);
    r.accept_h1 += s.decision == SprtDecision::kAcceptH1 ? 1.0 : 0.0;
    r.accept_h0 += s.decision == SprtDecision::kAcceptH0 ? 1.0 : 0.0;
    r.undecided += s.decision == SprtDecision::kUndecided ? 1.0 : 0.0;
    r.mean_runs += static_cast<double>(s.runs_used);
  }
  r.accept_h1 /= repetitions;
  r.accept_h0 /= repetitions;
  r.undecided /= repetitions;
  r.mean_runs /= repetitions;
  return r;
}

TEST(Sprt, ErrorRatesAreNearAlphaAndBeta) {
  // H0: p ≤ 0.80 vs H1: p ≥ 0.90 (θ = 0.85, δ = 0.05), α = β = 0.05. Wald's bounds: the true error
  // rates are at most α/(1 − β) and β/(1 − α) (≈ 0.0526), and usually a little below α, β because
  // the log-likelihood ratio overshoots the thresholds. 4000 repetitions: standard error ≈ 0.0035.
  constexpr int kRepetitions = 4000;
  const double bound = 0.05 / 0.95 + 3.0 * std::sqrt(0.05 * 0.95 / kRepetitions);
  const ErrorRates at_p0 = simulate_sprt(0.80, 0.80, 0.90, kRepetitions, 11);
  EXPECT_LE(at_p0.accept_h1, bound);
  EXPECT_GE(at_p0.accept_h1, 0.02);
  EXPECT_LT(at_p0.undecided, 1e-3);
  const ErrorRates at_p1 = simulate_sprt(0.90, 0.80, 0.90, kRepetitions, 12);
  EXPECT_LE(at_p1.accept_h0, bound);
  EXPECT_GE(at_p1.accept_h0, 0.02);
  // Far from the indifference region the test is nearly always right, and quick.
  const ErrorRates high = simulate_sprt(0.97, 0.80, 0.90, 1000, 13);
  EXPECT_GE(high.accept_h1, 0.999);
  EXPECT_LT(high.mean_runs, 50.0);
  const ErrorRates low = simulate_sprt(0.6, 0.80, 0.90, 1000, 14);
  EXPECT_GE(low.accept_h0, 0.999);
}

TEST(Sprt, AllSuccessesAcceptH1AtTheFirstCrossing) {
  // Each success adds log(0.7/0.5); log A = log(0.95/0.05) is crossed at the 9th (8.75 steps).
  const SprtResult r = sprt(std::vector<bool>(30, true), 0.5, 0.7, 0.05, 0.05);
  EXPECT_EQ(r.decision, SprtDecision::kAcceptH1);
  EXPECT_EQ(r.runs_used, 9);
  EXPECT_EQ(r.successes_used, 9);
  EXPECT_NEAR(r.log_likelihood_ratio, 9.0 * std::log(1.4), 1e-12);
  EXPECT_NEAR(r.upper_threshold, std::log(19.0), 1e-12);
  EXPECT_NEAR(r.lower_threshold, -std::log(19.0), 1e-12);
  const SprtResult none = sprt({}, 0.5, 0.7, 0.05, 0.05);
  EXPECT_EQ(none.decision, SprtDecision::kUndecided);
  EXPECT_EQ(none.runs_used, 0);
  EXPECT_EQ(to_string(SprtDecision::kAcceptH1), "accept_h1");
}

TEST(Sprt, AtLeastUsesTheIndifferenceRegion) {
  const SprtResult r = sprt_at_least(std::vector<bool>(100, false), 0.85);
  EXPECT_DOUBLE_EQ(r.p0, 0.80);
  EXPECT_DOUBLE_EQ(r.p1, 0.90);
  EXPECT_EQ(r.decision, SprtDecision::kAcceptH0);
  EXPECT_EQ(r.runs_used, 5);  // each failure adds log(0.1/0.2) = −0.693; log B = −2.944
  EXPECT_THROW(sprt_at_least({}, 0.97, 0.05), std::invalid_argument);
  EXPECT_THROW(sprt_at_least({}, 0.5, 0.0), std::invalid_argument);
  EXPECT_THROW(sprt({}, 0.9, 0.8, 0.05, 0.05), std::invalid_argument);
  EXPECT_THROW(sprt({}, 0.8, 0.9, 0.5, 0.05), std::invalid_argument);
}

// --- quantiles ---------------------------------------------------------------------------------

TEST(Quantiles, FollowHyndmanFanType7) {
  // numpy.percentile([1, 2, 3, 4], [0, 50, 90, 100]) = 1, 2.5, 3.7, 4.
  const std::vector<double> v{4.0, 1.0, 3.0, 2.0};
  EXPECT_DOUBLE_EQ(sample_quantile(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(sample_quantile(v, 0.5), 2.5);
  EXPECT_NEAR(sample_quantile(v, 0.9), 3.7, 1e-12);
  EXPECT_DOUBLE_EQ(sample_quantile(v, 1.0), 4.0);
  EXPECT_DOUBLE_EQ(sample_quantile({7.0}, 0.9), 7.0);
  EXPECT_THROW(sample_quantile({}, 0.5), std::invalid_argument);
  EXPECT_THROW(sample_quantile(v, 1.5), std::invalid_argument);
  EXPECT_THROW(sample_quantile({1.0, std::nan("")}, 0.5), std::invalid_argument);

  const DistributionSummary s = summarize_distribution({3.0, 15.0, 10.0, 4.0, 8.0});
  EXPECT_EQ(s.count, 5);
  EXPECT_DOUBLE_EQ(s.min, 3.0);
  EXPECT_DOUBLE_EQ(s.median, 8.0);
  EXPECT_NEAR(s.p90, 10.0 + 0.6 * 5.0, 1e-12);  // h = 3.6
  EXPECT_DOUBLE_EQ(s.max, 15.0);
  EXPECT_DOUBLE_EQ(s.mean, 8.0);
  EXPECT_EQ(summarize_distribution({}).count, 0);
}

}  // namespace
}  // namespace trady
