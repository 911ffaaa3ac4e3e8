// Fully-actuated controller of the docked pair: equation:des_f and the attitude law by hand,
// pseudo-inverse allocation of feasible wrenches, the two distributed copies against the full
// allocation, saturation reports, input errors, and a closed-loop flight of the nonlinear pair.

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "flight_simulation.hpp"
#include "trady/controllers/attitude.hpp"
#include "trady/controllers/dynamics_models.hpp"
#include "trady/controllers/fully_actuated_controller.hpp"

namespace trady {
namespace {

constexpr double kPeriod_s = 0.025;
constexpr double kG = 9.81;

AssembledModel pair() { return assemble(UnitModel::trady_unit(), UnitModel::trady_unit()); }
FullyActuatedModel pair_model() { return fully_actuated_model(pair()); }

TEST(FullyActuatedController, HoverUsesTheIntegralAndAllocatesAFeasibleThrust) {
  // GIVEN the pair level at its target with the z integral holding gravity
  const FullyActuatedModel m = pair_model();
  FullyActuatedController controller(m, {}, kPeriod_s);
  ControllerIntegrals integrals;
  integrals.position_accel_mps2 = Eigen::Vector3d(0, 0, kG);
  controller.import_integrals(integrals);
  // WHEN one cycle runs with zero errors
  const FullyActuatedOutput out = controller.update({}, {});
  // THEN f = (0, 0, mg), τ = 0, and the eight thrusts produce exactly that wrench within limits
  EXPECT_TRUE(out.force_body_n.isApprox(Eigen::Vector3d(0, 0, m.mass_kg * kG), 1e-12));
  EXPECT_LT(out.torque_body_nm.norm(), 1e-12);
  ASSERT_EQ(out.thrusts_n.size(), 8);
  Eigen::Matrix<double, 6, 1> wrench;
  wrench << out.force_body_n, out.torque_body_nm;
  EXPECT_LT((m.allocation * out.thrusts_n - wrench).norm(), 1e-12);
  EXPECT_EQ(out.clipped_rotors, 0);
  EXPECT_TRUE((out.thrusts_n.array() > 0.0).all());
}

TEST(FullyActuatedController, ForceFollowsEquationDesFInTheBodyFrame) {
  // f_des = m R⁻¹ (Kp e + Ki∫e + Kd ė): with yaw π/2, a world-x error becomes a body −y force.
  const FullyActuatedModel m = pair_model();
  FullyActuatedGains gains;
  gains.position = PidGains::uniform(3, 2.0, 0.0, 0.5);
  FullyActuatedController controller(m, gains, kPeriod_s);
  EstimatedState s;
  s.attitude = Eigen::Quaterniond(Eigen::AngleAxisd(0.5 * std::numbers::pi, Eigen::Vector3d::UnitZ()));
  s.velocity_mps = Eigen::Vector3d(0.0, 0.0, 0.4);
  FullyActuatedTarget target;
  target.position_m = Eigen::Vector3d(1.0, 0.0, 0.0);
  target.roll_pitch_yaw_rad.z() = 0.5 * std::numbers::pi;
  const FullyActuatedOutput out = controller.update(s, target);
  const Eigen::Vector3d world = m.mass_kg * Eigen::Vector3d(2.0, 0.0, -0.5 * 0.4);
  EXPECT_TRUE(out.force_world_n.isApprox(world, 1e-12));
  EXPECT_TRUE(out.force_body_n.isApprox(Eigen::Vector3d(0.0, -world.x(), world.z()), 1e-12));
  EXPECT_LT(out.attitude_error_rad.norm(), 1e-12);
}

TEST(FullyActuatedController, TorqueIsInertiaTimesPidPlusGyroscopicTerm) {
  const FullyActuatedModel m = pair_model();
  FullyActuatedGains gains;
  gains.attitude = PidGains::uniform(3, 50.0, 4.0, 10.0);
  FullyActuatedController controller(m, gains, kPeriod_s);
  EstimatedState s;
  s.body_rate_radps = Eigen::Vector3d(0.3, -0.2, 0.5);
  FullyActuatedTarget target;
  target.roll_pitch_yaw_rad = Eigen::Vector3d(0.1, -0.05, 0.2);
  const FullyActuatedOutput out = controller.update(s, target);
  const Eigen::Vector3d e = target.roll_pitch_yaw_rad;
  const Eigen::Vector3d w = s.body_rate_radps;
  const Eigen::Vector3d pid = 50.0 * e + 4.0 * e * kPeriod_s + 10.0 * (-w);
  const Eigen::Vector3d expected = m.inertia_kgm2 * pid + w.cross(m.inertia_kgm2 * w);
  EXPECT_TRUE(out.torque_body_nm.isApprox(expected, 1e-12));
}

TEST(FullyActuatedController, NormalisedAndPlainAllocationAgreeForTheFullRankPair) {
  const FullyActuatedModel m = pair_model();
  FullyActuatedGains plain;
  plain.scaling = AllocationScaling::kPlain;
  const FullyActuatedController a(m, {}, kPeriod_s);
  const FullyActuatedController b(m, plain, kPeriod_s);
  EXPECT_LT((a.allocation_inverse() - b.allocation_inverse()).norm(), 1e-12 * b.allocation_inverse().norm());
  EXPECT_EQ(a.pseudo_inverse_details().rank, 6);
}

RC_GTEST_PROP(FullyActuatedController, AllocationReproducesEveryFeasibleWrench, ()) {
  // Any wrench made by thrusts within [0, λ_max] is reproduced exactly by λ = Q⁺ w (equation:Qinv).
  static const FullyActuatedModel m = pair_model();
  static const FullyActuatedController controller(m, {}, kPeriod_s);
  std::mt19937_64 engine(*rc::gen::arbitrary<std::uint64_t>());
  std::uniform_real_distribution<double> thrust(0.0, m.max_thrust_n);
  ThrustVector feasible(8);
  for (int i = 0; i < 8; ++i) feasible[i] = thrust(engine);
  const Eigen::Matrix<double, 6, 1> wrench = m.allocation * feasible;
  const ThrustVector allocated = controller.allocation_inverse() * wrench;
  RC_ASSERT((m.allocation * allocated - wrench).norm() <= 1e-12 * (1.0 + wrench.norm()));
  // Q⁺ w is the least-norm thrust vector producing w.
  RC_ASSERT(allocated.norm() <= feasible.norm() + 1e-12);
}

RC_GTEST_PROP(FullyActuatedController, TwoDistributedCopiesTogetherEqualTheFullAllocation, ()) {
  // Each unit runs the whole assembled model and keeps its own four rotors; no communication.
  static const FullyActuatedModel m = pair_model();
  FullyActuatedController full(m, {}, kPeriod_s);
  FullyActuatedController female(m, {}, kPeriod_s, RotorSlice::trady_unit(0));
  FullyActuatedController male(m, {}, kPeriod_s, RotorSlice::trady_unit(1));
  std::mt19937_64 engine(*rc::gen::arbitrary<std::uint64_t>());
  std::normal_distribution<double> normal(0.0, 0.2);
  for (int cycle = 0; cycle < 20; ++cycle) {
    EstimatedState s;
    s.position_m = Eigen::Vector3d(normal(engine), normal(engine), 1.0 + normal(engine));
    s.velocity_mps = Eigen::Vector3d(normal(engine), normal(engine), normal(engine));
    s.attitude = Eigen::Quaterniond(
        rotation_from_roll_pitch_yaw(Eigen::Vector3d(normal(engine), normal(engine), 5.0 * normal(engine))));
    s.body_rate_radps = Eigen::Vector3d(normal(engine), normal(engine), normal(engine));
    FullyActuatedTarget target;
    target.position_m = Eigen::Vector3d(0.0, 0.0, 1.0);
    const FullyActuatedOutput all = full.update(s, target);
    const FullyActuatedOutput a = female.update(s, target);
    const FullyActuatedOutput b = male.update(s, target);
    RC_ASSERT(a.thrusts_n.size() == 4 && b.thrusts_n.size() == 4);
    RC_ASSERT((all.unclipped_thrusts_n.head(4) - a.unclipped_thrusts_n).norm() == 0.0);
    RC_ASSERT((all.unclipped_thrusts_n.tail(4) - b.unclipped_thrusts_n).norm() == 0.0);
    RC_ASSERT((all.thrusts_n.head(4) - a.thrusts_n).norm() == 0.0);
    RC_ASSERT((all.thrusts_n.tail(4) - b.thrusts_n).norm() == 0.0);
    RC_ASSERT(a.clipped_rotors + b.clipped_rotors == all.clipped_rotors);
    RC_ASSERT(std::abs(a.total_clip_n + b.total_clip_n - all.total_clip_n) <= 1e-12);
  }
}

TEST(FullyActuatedController, SaturationIsCountedAndMeasured) {
  const FullyActuatedModel m = pair_model();
  FullyActuatedController controller(m, {}, kPeriod_s);
  FullyActuatedTarget target;
  target.roll_pitch_yaw_rad = Eigen::Vector3d(0.0, 0.0, 1.5);  // a large yaw step from rest
  const FullyActuatedOutput out = controller.update({}, target);
  int clipped = 0;
  double largest = 0.0, total = 0.0;
  for (int i = 0; i < 8; ++i) {
    const double excess = std::max({0.0, -out.unclipped_thrusts_n[i], out.unclipped_thrusts_n[i] - m.max_thrust_n});
    if (excess > 0.0) ++clipped;
    largest = std::max(largest, excess);
    total += excess;
  }
  EXPECT_GT(clipped, 0);
  EXPECT_EQ(out.clipped_rotors, clipped);
  EXPECT_DOUBLE_EQ(out.max_clip_n, largest);
  EXPECT_NEAR(out.total_clip_n, total, 1e-12);
  EXPECT_TRUE((out.thrusts_n.array() >= 0.0).all() && (out.thrusts_n.array() <= m.max_thrust_n).all());
}

TEST(FullyActuatedController, RejectsAnUnderActuatedBodyAndBadSlices) {
  // One unit alone has a rank-4 Q: not fully actuated.
  const UnitModel unit = UnitModel::trady_unit();
  FullyActuatedModel one;
  one.mass_kg = unit.body.mass_kg;
  one.inertia_kgm2 = unit.body.inertia_kgm2;
  one.allocation = unit.rotors_about_center_of_mass().allocation();
  one.max_thrust_n = 7.0;
  try {
    FullyActuatedController(one, {}, kPeriod_s);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("rank 4 < 6"), std::string::npos) << e.what();
  }
  const FullyActuatedModel m = pair_model();
  EXPECT_THROW(FullyActuatedController(m, {}, kPeriod_s, RotorSlice{6, 4}), std::invalid_argument);
  EXPECT_THROW(FullyActuatedController(m, {}, kPeriod_s, RotorSlice{-1, 2}), std::invalid_argument);
  FullyActuatedModel bad = m;
  bad.inertia_kgm2(0, 0) = -1.0;
  EXPECT_THROW(FullyActuatedController(bad, {}, kPeriod_s), std::invalid_argument);
  FullyActuatedGains gains;
  gains.attitude = PidGains::uniform(2, 1, 1, 1);
  EXPECT_THROW(FullyActuatedController(m, gains, kPeriod_s), std::invalid_argument);
}

TEST(FullyActuatedController, TwoCopiesFlyTheNonlinearPairToATiltedHover) {
  // GIVEN the docked pair 0.3 m off, two controller copies each driving their own unit's rotors,
  // and a target attitude only a fully-actuated body can hold in place: roll 0.1 rad, yaw 0.4 rad
  const AssembledModel assembled = pair();
  const FullyActuatedModel m = fully_actuated_model(assembled);
  FullyActuatedController female(m, {}, kPeriod_s, RotorSlice::trady_unit(0));
  FullyActuatedController male(m, {}, kPeriod_s, RotorSlice::trady_unit(1));
  ControllerIntegrals hover;
  hover.position_accel_mps2 = Eigen::Vector3d(0.0, 0.0, kG);
  female.import_integrals(hover);
  male.import_integrals(hover);
  test::FlightSimulation sim(make_rigid_body_parameters(assembled.body.mass_kg, assembled.body.inertia_kgm2),
                             assembled.rotors, make_rigid_body_state(Eigen::Vector3d(0.3, -0.2, 0.8)));
  FullyActuatedTarget target;
  target.position_m = Eigen::Vector3d(0.0, 0.0, 1.0);
  target.roll_pitch_yaw_rad = Eigen::Vector3d(0.1, 0.0, 0.4);
  int max_clipped = 0;
  Eigen::VectorXd thrusts(8);
  for (int k = 0; k < static_cast<int>(12.0 / kPeriod_s); ++k) {
    const FullyActuatedOutput a = female.update(sim.estimate(), target);
    const FullyActuatedOutput b = male.update(sim.estimate(), target);
    thrusts << a.thrusts_n, b.thrusts_n;
    max_clipped = std::max(max_clipped, a.clipped_rotors + b.clipped_rotors);
    sim.advance(thrusts, kPeriod_s);
  }
  // THEN after 12 s it holds position within 1 mm and attitude within 1 mrad, without clipping
  const EstimatedState end = sim.estimate();
  EXPECT_LT((target.position_m - end.position_m).norm(), 1e-3) << end.position_m.transpose();
  const Eigen::Vector3d attitude_error =
      euler_error(target.roll_pitch_yaw_rad, roll_pitch_yaw(end.attitude.toRotationMatrix()));
  EXPECT_LT(attitude_error.norm(), 1e-3) << attitude_error.transpose();
  EXPECT_EQ(max_clipped, 0);
}

}  // namespace
}  // namespace trady
