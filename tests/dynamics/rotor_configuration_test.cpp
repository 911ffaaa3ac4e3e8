// Rotor geometry and the allocation matrix Q (equation:allocation … equation:defin_v).

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "test_support.hpp"
#include "trady/dynamics/rotor_configuration.hpp"

namespace trady {
namespace {

using testing::in_range;

// The wrench written out rotor by rotor, independently of the library.
Wrench wrench_by_hand(const RotorConfiguration& config, const Eigen::VectorXd& thrusts, bool counter_torque) {
  Wrench w;
  for (int i = 0; i < config.size(); ++i) {
    const Rotor& r = config.rotor(i);
    w.force_n += thrusts[i] * r.direction;
    w.torque_nm += thrusts[i] * r.position_m.cross(r.direction);
    if (counter_torque) {
      w.torque_nm += config.counter_torque_coefficient_m() * r.spin * thrusts[i] * r.direction;
    }
  }
  return w;
}

RC_GTEST_PROP(RotorConfiguration, AllocationReproducesTheRotorByRotorWrench, ()) {
  // GIVEN a random configuration and feasible thrusts 0 ≤ λ_i ≤ λ_max
  const int n = *rc::gen::inRange(1, 13);
  const RotorConfiguration config = testing::rotor_configuration(n);
  Eigen::VectorXd thrusts(n);
  for (int i = 0; i < n; ++i) thrusts[i] = in_range(0.0, config.max_thrust_n());
  RC_ASSERT(config.is_feasible(thrusts));
  for (const bool with_counter_torque : {false, true}) {
    const CounterTorque flag = with_counter_torque ? CounterTorque::kInclude : CounterTorque::kOmit;
    // WHEN the wrench is computed as Q λ and as wrench()
    const Eigen::Matrix<double, 6, 1> q_lambda = config.allocation(flag) * thrusts;
    const Wrench summed = config.wrench(thrusts, flag);
    // THEN both agree with the sum over rotors
    const Wrench expected = wrench_by_hand(config, thrusts, with_counter_torque);
    RC_ASSERT((q_lambda.head<3>() - expected.force_n).norm() < 1e-12);
    RC_ASSERT((q_lambda.tail<3>() - expected.torque_nm).norm() < 1e-12);
    RC_ASSERT((summed.force_n - expected.force_n).norm() < 1e-12);
    RC_ASSERT((summed.torque_nm - expected.torque_nm).norm() < 1e-12);
  }
  RC_ASSERT((config.translational_allocation() - config.allocation().topRows<3>()).norm() == 0.0);
}

RC_GTEST_PROP(RotorConfiguration, SphericalAnglesRoundTrip, ()) {
  const double alpha = in_range(0.01, std::numbers::pi - 0.01);
  const double beta = in_range(-std::numbers::pi + 0.01, std::numbers::pi);
  const Eigen::Vector3d u = rotor_direction(alpha, beta);
  RC_ASSERT(std::abs(u.norm() - 1.0) < 1e-14);
  const Eigen::Vector2d angles = rotor_angles(3.0 * u);
  RC_ASSERT(std::abs(angles[0] - alpha) < 1e-9);
  RC_ASSERT(std::abs(angles[1] - beta) < 1e-9);
}

RC_GTEST_PROP(RotorConfiguration, TransformedWrenchIsTheRigidTransformOfTheWrench, ()) {
  // GIVEN a configuration placed by a pose (R, t)
  const int n = *rc::gen::inRange(1, 9);
  const RotorConfiguration config = testing::rotor_configuration(n);
  const Eigen::Isometry3d pose = Eigen::Translation3d(testing::vector_in_box(1.0)) * testing::rotation();
  const RotorConfiguration moved = config.transformed(pose);
  Eigen::VectorXd thrusts(n);
  for (int i = 0; i < n; ++i) thrusts[i] = in_range(0.0, config.max_thrust_n());
  // THEN f' = R f and τ' = R τ + t × R f (torque about the new origin)
  const Wrench before = config.wrench(thrusts);
  const Wrench after = moved.wrench(thrusts);
  const Eigen::Vector3d rotated_force = pose.linear() * before.force_n;
  RC_ASSERT((after.force_n - rotated_force).norm() < 1e-12);
  RC_ASSERT((after.torque_nm - (pose.linear() * before.torque_nm + pose.translation().cross(rotated_force))).norm() <
            1e-12);
}

RC_GTEST_PROP(RotorConfiguration, RebuildingFromItsRotorsKeepsTheDirectionsBitForBit, ()) {
  // GIVEN rotors with arbitrary non-zero directions (not unit)
  const int n = *rc::gen::inRange(1, 9);
  std::vector<Rotor> rotors(static_cast<std::size_t>(n));
  for (Rotor& r : rotors) {
    r.position_m = testing::vector_in_box(0.3);
    r.direction = in_range(0.1, 10.0) * rotor_direction(in_range(0.0, std::numbers::pi), in_range(-3.14159, 3.14159));
    r.spin = *rc::gen::element(-1, 1);
  }
  // WHEN they are normalised by one configuration and copied into another (as a scenario's written
  // directions are read back, or λ_max is replaced)
  const RotorConfiguration first(rotors, -0.011, 7.0);
  const RotorConfiguration second(first.rotors(), -0.011, 8.0);
  for (int i = 0; i < n; ++i) {
    // THEN the first normalised them, and the second kept them bit for bit (normalising again would
    // change the last bit of about a third of them)
    RC_ASSERT(std::abs(first.rotor(i).direction.norm() - 1.0) <= 4.0 * std::numeric_limits<double>::epsilon());
    RC_ASSERT(second.rotor(i).direction == first.rotor(i).direction);
    RC_ASSERT(second.allocation().col(i) == first.allocation().col(i));
  }
}

TEST(RotorConfiguration, UnitDirectionsAreKeptAsGiven) {
  // A direction unit within rounding is used as given; one that is not is normalised.
  const Eigen::Vector3d u = rotor_direction(0.45, 0.73);
  const RotorConfiguration c({{{0.1, 0.0, 0.0}, u, 1}, {{-0.1, 0.0, 0.0}, Eigen::Vector3d(0.0, 0.0, 2.0), -1}}, -0.011,
                             7.0);
  EXPECT_TRUE(c.rotor(0).direction == u);
  EXPECT_TRUE(c.rotor(1).direction == Eigen::Vector3d::UnitZ());
}

TEST(RotorConfiguration, TradyUnitMatchesThePublishedAnglesAndLimits) {
  const RotorConfiguration unit = RotorConfiguration::trady_unit();
  ASSERT_EQ(unit.size(), 4);
  EXPECT_DOUBLE_EQ(unit.max_thrust_n(), 7.0);
  EXPECT_DOUBLE_EQ(unit.counter_torque_coefficient_m(), -0.011);
  const double angles[4][2] = {{0.45, 0.73}, {0.52, -2.1}, {0.52, 2.1}, {0.45, -0.73}};
  const double corners[4][2] = {{0.12, 0.12}, {-0.12, 0.12}, {-0.12, -0.12}, {0.12, -0.12}};
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector2d recovered = rotor_angles(unit.rotor(i).direction);
    EXPECT_NEAR(recovered[0], angles[i][0], 1e-12) << "rotor " << i + 1;
    EXPECT_NEAR(recovered[1], angles[i][1], 1e-12) << "rotor " << i + 1;
    EXPECT_DOUBLE_EQ(unit.rotor(i).position_m.x(), corners[i][0]);
    EXPECT_DOUBLE_EQ(unit.rotor(i).position_m.y(), corners[i][1]);
  }
}

// Constraint ∗4 (equation:constraint_3): Q_rot·1 ≈ 0 for the published (2-digit) angles.
// Measured: (0, −0.00783, 0) N·m per N without the counter torque, (0, +0.00799, 0) with it. Roll and
// yaw balance exactly by the mirror symmetry of the layout; the pitch residual comes from the +x rotors
// being more upright (α = 0.45) than the −x ones (α = 0.52): 0.24 (cos 0.52 − cos 0.45).
TEST(RotorConfiguration, TradyUnitIsTorqueBalancedUnderEqualThrust) {
  const RotorConfiguration unit = RotorConfiguration::trady_unit();
  const Eigen::Vector4d ones = Eigen::Vector4d::Ones();
  const Eigen::Vector3d without = unit.rotational_allocation(CounterTorque::kOmit) * ones;
  const Eigen::Vector3d with = unit.rotational_allocation(CounterTorque::kInclude) * ones;
  EXPECT_NEAR(without.x(), 0.0, 1e-12);
  EXPECT_NEAR(without.z(), 0.0, 1e-12);
  EXPECT_NEAR(without.y(), 0.24 * (std::cos(0.52) - std::cos(0.45)), 1e-12);
  EXPECT_LT(without.norm(), 0.0080);
  EXPECT_LT(with.norm(), 0.0081);
  // Scale: the moment arms |p_i × u_i| sum to ≈ 0.6 N·m per N, so the residual is about 1.3 % of that.
  double arm_sum = 0.0;
  for (const Rotor& r : unit.rotors()) arm_sum += r.position_m.cross(r.direction).norm();
  EXPECT_LT(without.norm() / arm_sum, 0.015);
}

// Constraints ∗3/∗5: Q_tran·1 leans towards +x about y. Measured 0.0414 rad; the design target
// atan(1/9.81) = 0.10 rad is not reached by the published angles in any azimuth convention, because
// the lean depends only on |Σ sin α_i (cos β_i, sin β_i)| / Σ cos α_i.
TEST(RotorConfiguration, TradyUnitEqualThrustLeansTowardsPlusX) {
  const RotorConfiguration unit = RotorConfiguration::trady_unit();
  const Eigen::Vector3d force = unit.translational_allocation() * Eigen::Vector4d::Ones();
  EXPECT_NEAR(force.y(), 0.0, 1e-12);
  EXPECT_GT(force.x(), 0.0);
  EXPECT_NEAR(std::atan2(force.x(), force.z()), 0.0414, 5e-4);
}

TEST(RotorConfiguration, CombineKeepsOrderAndPlacesBothParts) {
  const RotorConfiguration unit = RotorConfiguration::trady_unit();
  const Eigen::Isometry3d left(Eigen::Translation3d(-0.2, 0.0, 0.0));
  const Eigen::Isometry3d right =
      Eigen::Translation3d(0.2, 0.0, 0.0) * Eigen::AngleAxisd(-std::numbers::pi, Eigen::Vector3d::UnitZ());
  const RotorConfiguration both = RotorConfiguration::combine(unit, left, unit, right);
  ASSERT_EQ(both.size(), 8);
  EXPECT_TRUE(both.rotor(0).position_m.isApprox(Eigen::Vector3d(-0.08, 0.12, 0.0)));
  EXPECT_TRUE(both.rotor(4).position_m.isApprox(Eigen::Vector3d(0.08, -0.12, 0.0)));
  EXPECT_TRUE(both.rotor(4).direction.isApprox(Eigen::Vector3d(-1, -1, 1).cwiseProduct(unit.rotor(0).direction)));
  EXPECT_EQ(both.rotor(4).spin, unit.rotor(0).spin);
  // Equation:constraint_1: the male's directions are the female's, yawed by π.
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(both.rotor(i + 4).direction.z(), both.rotor(i).direction.z(), 1e-15);
  }
}

TEST(RotorConfiguration, RejectsBadInputWithActionableMessages) {
  const auto expect_message = [](auto&& make, const std::string& fragment) {
    try {
      make();
      ADD_FAILURE() << "expected std::invalid_argument containing '" << fragment << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  expect_message([] { RotorConfiguration({}, 0.0, 7.0); }, "at least one rotor");
  expect_message(
      [] {
        RotorConfiguration({Rotor{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 1}}, 0.0, 7.0);
      },
      "rotor 1 needs a finite, non-zero thrust direction");
  expect_message(
      [] {
        RotorConfiguration({Rotor{Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 0}}, 0.0, 7.0);
      },
      "use +1");
  expect_message([] { RotorConfiguration({Rotor{}}, 0.0, 0.0); }, "lambda_max");
  expect_message([] { (void)RotorConfiguration::from_angles({Eigen::Vector3d::Zero()}, {}, {1}, 0.0, 7.0); },
                 "as many positions (1), angle pairs (0)");
  expect_message(
      [] {
        (void)RotorConfiguration::combine(RotorConfiguration({Rotor{}}, 0.0, 7.0), Eigen::Isometry3d::Identity(),
                                          RotorConfiguration({Rotor{}}, 0.0, 8.0), Eigen::Isometry3d::Identity());
      },
      "share sigma and lambda_max");
  expect_message(
      [] {
        Eigen::Isometry3d mirror = Eigen::Isometry3d::Identity();
        mirror.linear()(0, 0) = -1.0;
        (void)RotorConfiguration::trady_unit().transformed(mirror);
      },
      "proper rigid transform");
  expect_message([] { (void)RotorConfiguration::trady_unit().wrench(Eigen::VectorXd::Ones(3)); },
                 "expected 4 thrusts, got 3");
}

}  // namespace
}  // namespace trady
