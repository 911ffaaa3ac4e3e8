// Gusts (Gauss–Markov force), sensor noise, and the interaction force between units.

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "test_support.hpp"
#include "trady/dynamics/disturbances.hpp"

namespace trady {
namespace {

using testing::in_range;

struct Moments {
  double mean = 0.0;
  double variance = 0.0;
};

Moments moments(const std::vector<double>& samples) {
  Moments m;
  for (double s : samples) m.mean += s;
  m.mean /= static_cast<double>(samples.size());
  for (double s : samples) m.variance += (s - m.mean) * (s - m.mean);
  m.variance /= static_cast<double>(samples.size() - 1);
  return m;
}

double correlation(const std::vector<double>& a, const std::vector<double>& b) {
  const Moments ma = moments(a);
  const Moments mb = moments(b);
  double covariance = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) covariance += (a[i] - ma.mean) * (b[i] - mb.mean);
  covariance /= static_cast<double>(a.size() - 1);
  return covariance / std::sqrt(ma.variance * mb.variance);
}

GustParameters gust_parameters() {
  GustParameters p;
  p.enabled = true;
  p.mean_n = Eigen::Vector3d(0.3, -0.1, 0.0);
  p.sigma_n = Eigen::Vector3d(0.5, 0.2, 0.1);
  p.correlation_time_s = 0.4;
  return p;
}

// GIVEN M independent gust streams started from the stationary law and stepped k times at the 40 Hz
// control period, THEN on every axis the mean is μ, the variance σ², and corr(X_0, X_k) = e^{−k dt/T}.
// Tolerances are 5 standard errors for M samples: σ/√M (mean), σ²√(2/M) (variance), (1 − ρ²)/√M
// (correlation).
TEST(Gust, StationaryVarianceAndCorrelationMatchTheParameters) {
  const GustParameters p = gust_parameters();
  constexpr int kStreams = 20000;
  constexpr int kSteps = 8;
  constexpr double kDt = 0.025;
  for (const std::uint64_t seed : {1u, 2024u, 77777u}) {
    SCOPED_TRACE("seed = " + std::to_string(seed));
    std::mt19937_64 engine(seed);
    std::vector<std::vector<double>> first(3, std::vector<double>(kStreams));
    std::vector<std::vector<double>> last = first;
    for (int s = 0; s < kStreams; ++s) {
      GustProcess gust(p);
      gust.reset(engine);
      for (int k = 0; k < 3; ++k) first[k][s] = gust.value_n()[k];
      for (int step = 0; step < kSteps; ++step) gust.step(kDt, engine);
      for (int k = 0; k < 3; ++k) last[k][s] = gust.value_n()[k];
    }
    const double rho = std::exp(-kSteps * kDt / p.correlation_time_s);
    const double root_m = std::sqrt(static_cast<double>(kStreams));
    for (int k = 0; k < 3; ++k) {
      SCOPED_TRACE("axis " + std::to_string(k));
      const double sigma = p.sigma_n[k];
      for (const auto* samples : {&first[k], &last[k]}) {
        const Moments m = moments(*samples);
        EXPECT_NEAR(m.mean, p.mean_n[k], 5.0 * sigma / root_m);
        EXPECT_NEAR(m.variance, sigma * sigma, 5.0 * sigma * sigma * std::sqrt(2.0) / root_m);
      }
      EXPECT_NEAR(correlation(first[k], last[k]), rho, 5.0 * (1.0 - rho * rho) / root_m);
    }
  }
}

// Started at the mean, the exact discretisation gives Var X_k = σ² (1 − e^{−2 k dt/T}) for any dt:
// one coarse step and many fine steps over the same time agree with it.
TEST(Gust, TransientVarianceIsExactForAnyStepSize) {
  GustParameters p = gust_parameters();
  constexpr int kStreams = 20000;
  const double horizon = 0.3;
  const double expected = p.sigma_n[0] * p.sigma_n[0] * (1.0 - std::exp(-2.0 * horizon / p.correlation_time_s));
  for (const int steps : {1, 12}) {
    const std::uint64_t seed = 99u + static_cast<std::uint64_t>(steps);
    SCOPED_TRACE("seed = " + std::to_string(seed) + ", steps = " + std::to_string(steps));
    std::mt19937_64 engine(seed);
    std::vector<double> samples(kStreams);
    for (int s = 0; s < kStreams; ++s) {
      GustProcess gust(p);
      gust.reset_to(p.mean_n);
      for (int k = 0; k < steps; ++k) gust.step(horizon / steps, engine);
      samples[s] = gust.value_n()[0];
    }
    EXPECT_NEAR(moments(samples).variance, expected, 5.0 * expected * std::sqrt(2.0 / kStreams));
  }
}

TEST(Gust, ForceHonoursEnabledAndScale) {
  GustParameters p = gust_parameters();
  p.scale = 2.0;
  GustProcess gust(p);
  gust.reset_to(Eigen::Vector3d(1.0, 2.0, 3.0));
  EXPECT_TRUE(gust.force_n().isApprox(Eigen::Vector3d(2.0, 4.0, 6.0)));
  p.enabled = false;
  GustProcess off(p);
  off.reset_to(Eigen::Vector3d(1.0, 2.0, 3.0));
  EXPECT_EQ(off.force_n(), Eigen::Vector3d::Zero());
  p.correlation_time_s = 0.0;
  EXPECT_THROW(GustProcess{p}, std::invalid_argument);
  std::mt19937_64 engine(5);
  EXPECT_THROW(gust.step(-0.1, engine), std::invalid_argument);
}

RC_GTEST_PROP(Interaction, VanishesBeyondItsRangeAndPushesDownWithin, ()) {
  InteractionParameters p;
  p.enabled = true;
  p.gain_n = in_range(0.0, 5.0);
  p.range_m = in_range(0.1, 2.0);
  const Eigen::Vector3d direction = rotor_direction(in_range(0.0, 3.14159), in_range(-3.14159, 3.14159));
  const double distance = in_range(0.0, 3.0);
  const Eigen::Vector3d force = interaction_force(p, distance * direction);
  if (distance >= p.range_m) {
    RC_ASSERT(force == Eigen::Vector3d::Zero());
  } else {
    RC_ASSERT(force.x() == 0.0 && force.y() == 0.0);
    RC_ASSERT(force.z() <= 0.0);
    RC_ASSERT(force.z() >= -p.gain_n);
  }
  // Continuous at the range: just inside, the force is below gain · (2ε)² for a relative gap ε.
  const double gap = 1e-4;
  const Eigen::Vector3d inside = interaction_force(p, (1.0 - gap) * p.range_m * direction);
  RC_ASSERT(inside.norm() <= p.gain_n * 4.0 * gap * gap + 1e-15);
}

TEST(Interaction, StrongestStraightBelowAndOffWhenDisabled) {
  InteractionParameters p;
  p.enabled = true;
  const Eigen::Vector3d below = interaction_force(p, Eigen::Vector3d(0.0, 0.0, -0.2));
  const Eigen::Vector3d level = interaction_force(p, Eigen::Vector3d(0.2, 0.0, 0.0));
  const Eigen::Vector3d above = interaction_force(p, Eigen::Vector3d(0.0, 0.0, 0.2));
  EXPECT_LT(below.z(), level.z());
  EXPECT_LT(level.z(), above.z());
  EXPECT_NEAR(level.z() / below.z(), 0.25 / std::pow((1.0 + 0.2 / std::hypot(0.2, 0.05)) / 2.0, 2), 1e-12);
  EXPECT_GT(interaction_force(p, Eigen::Vector3d::Zero()).z(), -p.gain_n);
  p.enabled = false;
  EXPECT_EQ(interaction_force(p, Eigen::Vector3d(0.0, 0.0, -0.2)), Eigen::Vector3d::Zero());
  p.range_m = 0.0;
  EXPECT_THROW(validate(p), std::invalid_argument);
}

// Noise levels: with N samples the sample standard deviation is within 5 σ/√(2N) of σ.
TEST(SensorNoise, CorruptsWithTheStatedStandardDeviations) {
  SensorNoiseParameters p;
  p.enabled = true;
  p.scale = 2.0;
  const std::uint64_t seed = 314159;
  SCOPED_TRACE("seed = " + std::to_string(seed));
  std::mt19937_64 engine(seed);
  const RigidBodyStateVector truth = make_rigid_body_state(
      {1.0, 2.0, 3.0}, {0.1, 0.0, 0.0},
      Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized())), {0.5, -0.5, 0.1});
  constexpr int kSamples = 20000;
  std::vector<double> position_x(kSamples), rate_z(kSamples);
  double squared_angle = 0.0;
  for (int s = 0; s < kSamples; ++s) {
    const RigidBodyStateVector measured = corrupt_measurement(p, truth, engine);
    position_x[s] = measured[RigidBodyState::kPosition] - truth[RigidBodyState::kPosition];
    rate_z[s] = measured[RigidBodyState::kAngularVelocity + 2] - truth[RigidBodyState::kAngularVelocity + 2];
    ASSERT_NEAR(attitude(measured).norm(), 1.0, 1e-12);
    const double angle = attitude(truth).angularDistance(attitude(measured));
    squared_angle += angle * angle;
  }
  const double tolerance = 5.0 / std::sqrt(2.0 * kSamples);
  EXPECT_NEAR(std::sqrt(moments(position_x).variance), 2.0 * p.position_sigma_m, tolerance * 2.0 * p.position_sigma_m);
  EXPECT_NEAR(std::sqrt(moments(rate_z).variance), 2.0 * p.angular_rate_sigma_radps,
              tolerance * 2.0 * p.angular_rate_sigma_radps);
  // The rotation angle of a 3-D Gaussian rotation vector has mean square 3 σ².
  const double sigma_angle = 2.0 * p.attitude_sigma_rad;
  EXPECT_NEAR(squared_angle / kSamples, 3.0 * sigma_angle * sigma_angle, 0.05 * 3.0 * sigma_angle * sigma_angle);
}

TEST(SensorNoise, DisabledLeavesTheStateAndTheEngineUntouched) {
  SensorNoiseParameters p;
  std::mt19937_64 engine(7);
  std::mt19937_64 reference(7);
  const RigidBodyStateVector truth = make_rigid_body_state({1.0, 2.0, 3.0});
  EXPECT_EQ(corrupt_measurement(p, truth, engine), truth);
  EXPECT_EQ(engine(), reference());
  EXPECT_THROW((void)corrupt_measurement(p, Eigen::VectorXd::Zero(12), engine), std::invalid_argument);
  p.position_sigma_m = -1.0;
  DisturbanceParameters all;
  all.sensor_noise = p;
  try {
    validate(all);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("DisturbanceParameters: SensorNoiseParameters"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace trady
