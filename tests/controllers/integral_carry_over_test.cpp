// Integral carry-over between the under-actuated unit controllers and the fully-actuated copies.

#include <gtest/gtest.h>

#include <numbers>

#include "trady/controllers/dynamics_models.hpp"
#include "trady/controllers/integral_carry_over.hpp"

namespace trady {
namespace {

constexpr double kPeriod_s = 0.025;
constexpr double kG = 9.81;

struct Pair {
  AssembledModel assembled = assemble(UnitModel::trady_unit(), UnitModel::trady_unit());
  UnderActuatedModel unit = under_actuated_model(UnitModel::trady_unit());
  FullyActuatedModel whole = fully_actuated_model(assembled);
};

EstimatedState level_unit(const UnderActuatedModel& m) {
  EstimatedState s;
  s.attitude = Eigen::Quaterniond(m.rotation_c);  // {C} level
  return s;
}

TEST(IntegralCarryOver, DockingKeepsTheGravityCompensatingForce) {
  // GIVEN two units hovering on their integrals (a little heavier than modelled: 1.02 g)
  const Pair p;
  UnderActuatedController female_unit(p.unit, {}, kPeriod_s);
  UnderActuatedController male_unit(p.unit, {}, kPeriod_s);
  female_unit.set_position_integral_term(Eigen::Vector3d(0.0, 0.0, 1.02 * kG));
  male_unit.set_position_integral_term(Eigen::Vector3d(0.0, 0.0, 1.02 * kG));
  const double unit_force = female_unit.update(level_unit(p.unit), {}).desired_force_world_n.z();
  const double both_units = unit_force + male_unit.update(level_unit(p.unit), {}).desired_force_world_n.z();
  // WHEN each unit's copy of the assembled controller imports its own unit's integrals
  FullyActuatedController female(p.whole, {}, kPeriod_s, RotorSlice::trady_unit(0));
  FullyActuatedController male(p.whole, {}, kPeriod_s, RotorSlice::trady_unit(1));
  female.import_integrals(carry_over(female_unit.export_integrals()));
  male.import_integrals(carry_over(male_unit.export_integrals()));
  // THEN at zero error both copies ask for the weight the two units were holding together
  const FullyActuatedOutput out = female.update({}, {});
  EXPECT_NEAR(out.force_world_n.z(), both_units, 1e-12);
  EXPECT_NEAR(male.update({}, {}).force_world_n.z(), both_units, 1e-12);
  EXPECT_NEAR(out.force_world_n.z(), 2.0 * p.unit.mass_kg * 1.02 * kG, 1e-12);
  // and by default the attitude integral starts from zero
  EXPECT_TRUE(female.export_integrals().attitude_torque_nm.isZero());
}

TEST(IntegralCarryOver, UndockingGivesEachUnitItsShareOfTheWeight) {
  const Pair p;
  FullyActuatedController whole(p.whole, {}, kPeriod_s);
  ControllerIntegrals hover;
  hover.position_accel_mps2 = Eigen::Vector3d(0.01, -0.02, 0.98 * kG);
  whole.import_integrals(hover);
  const double pair_force = whole.update({}, {}).force_world_n.z();
  UnderActuatedController unit(p.unit, {}, kPeriod_s);
  unit.import_integrals(carry_over(whole.export_integrals()));
  const UnderActuatedOutput out = unit.update(level_unit(p.unit), {});
  EXPECT_NEAR(out.desired_force_world_n.z(), 0.5 * pair_force, 1e-12);
  EXPECT_TRUE(unit.position_integral_term().isApprox(hover.position_accel_mps2, 1e-12));
}

TEST(IntegralCarryOver, AttitudeTorqueIsPreservedWhenEnabled) {
  // The male unit sits yawed by π in the assembled frame.
  const Pair p;
  UnderActuatedController male_unit(p.unit, {}, kPeriod_s);
  male_unit.set_attitude_integral(Eigen::Vector3d(0.02, -0.01, 0.05));
  const ControllerIntegrals exported = male_unit.export_integrals();
  ASSERT_GT(exported.attitude_torque_nm.norm(), 0.0);
  const Eigen::Matrix3d unit_to_pair = p.assembled.male_pose.rotation();
  const CarryOverPolicy keep_all{true, true};
  FullyActuatedController male(p.whole, {}, kPeriod_s, RotorSlice::trady_unit(1));
  male.import_integrals(carry_over(exported, keep_all, unit_to_pair));
  EXPECT_TRUE(male.export_integrals().attitude_torque_nm.isApprox(unit_to_pair * exported.attitude_torque_nm, 1e-12));
  // and back: the unit's LQI integral reproduces the same torque
  UnderActuatedController again(p.unit, {}, kPeriod_s);
  again.import_integrals(carry_over(male.export_integrals(), keep_all, unit_to_pair.transpose()));
  EXPECT_TRUE(again.attitude_integral().isApprox(male_unit.attitude_integral(), 1e-9));
}

TEST(IntegralCarryOver, PolicyDropsWhatItDoesNotCarry) {
  ControllerIntegrals in;
  in.position_accel_mps2 = Eigen::Vector3d(1, 2, 3);
  in.attitude_torque_nm = Eigen::Vector3d(0.1, 0.2, 0.3);
  EXPECT_TRUE(carry_over(in).attitude_torque_nm.isZero());
  EXPECT_EQ(carry_over(in).position_accel_mps2, in.position_accel_mps2);
  EXPECT_TRUE(carry_over(in, {false, false}).position_accel_mps2.isZero());
  const Eigen::Matrix3d yaw_pi = Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_TRUE(carry_over(in, {true, true}, yaw_pi).attitude_torque_nm.isApprox(Eigen::Vector3d(-0.1, -0.2, 0.3)));
}

TEST(IntegralCarryOver, MakersRuleCarriesOnlyTheZErrorIntegralTimesTheNewGain) {
  ControllerIntegrals in;
  in.position_accel_mps2 = Eigen::Vector3d(1, 2, 3);
  in.attitude_torque_nm = Eigen::Vector3d(0.1, 0.2, 0.3);
  in.position_ki = Eigen::Vector3d(1, 1, 2);  // ∫e_z = 3 / 2 = 1.5 m·s
  CarryOverPolicy makers;
  makers.rule = CarryOverRule::kMakers;
  makers.attitude = true;  // ignored by the makers' rule
  const ControllerIntegrals out = carry_over(in, makers, Eigen::Matrix3d::Identity(), Eigen::Vector3d(5, 5, 4));
  EXPECT_EQ(out.position_accel_mps2, Eigen::Vector3d(0, 0, 6));  // 4 × 1.5
  EXPECT_TRUE(out.attitude_torque_nm.isZero());
  EXPECT_EQ(out.position_ki, Eigen::Vector3d(5, 5, 4));
  // the error integral is clamped at ≥ 0, and an exporter without a z gain carries nothing
  in.position_accel_mps2.z() = -3.0;
  EXPECT_EQ(carry_over(in, makers, Eigen::Matrix3d::Identity(), Eigen::Vector3d(5, 5, 4)).position_accel_mps2.z(), 0.0);
  in.position_accel_mps2.z() = 3.0;
  in.position_ki.z() = 0.0;
  EXPECT_EQ(carry_over(in, makers, Eigen::Matrix3d::Identity(), Eigen::Vector3d(5, 5, 4)).position_accel_mps2.z(), 0.0);
  // the controllers export their gains
  const Pair p;
  UnderActuatedController unit(p.unit, {}, kPeriod_s);
  EXPECT_EQ(unit.export_integrals().position_ki, Eigen::Vector3d(UnderActuatedGains::default_position_gains().ki));
  FullyActuatedController whole(p.whole, {}, kPeriod_s);
  EXPECT_EQ(whole.export_integrals().position_ki, Eigen::Vector3d(FullyActuatedGains::default_position_gains().ki));
}

TEST(IntegralCarryOver, AsFlownAllocationSettlesAtGOverEtaAndTheAssembledPairPaysTheSurplus) {
  // η = m g / Σλ_s, the tilted rotors' vertical efficiency, from the model alone.
  const Pair p;
  const double eta = p.unit.mass_kg * p.unit.gravity_mps2 / p.unit.static_thrust_n.sum();
  ASSERT_LT(eta, 1.0);
  UnderActuatedGains as_flown;
  as_flown.z_allocation = UnitZAllocation::kAsFlown;
  UnderActuatedController equation_unit(p.unit, {}, kPeriod_s);
  UnderActuatedController flown_unit(p.unit, as_flown, kPeriod_s);
  EXPECT_DOUBLE_EQ(equation_unit.collective_gain(), 1.0 / (p.unit.mass_kg * p.unit.gravity_mps2));
  EXPECT_DOUBLE_EQ(flown_unit.collective_gain(), 1.0 / p.unit.static_thrust_n.sum());
  // GIVEN each unit hovering on its z integral: g with equation:lambda_z, g/η as flown
  equation_unit.set_position_integral_term(Eigen::Vector3d(0.0, 0.0, kG));
  flown_unit.set_position_integral_term(Eigen::Vector3d(0.0, 0.0, kG / eta));
  const UnderActuatedOutput eq = equation_unit.update(level_unit(p.unit), {});
  const UnderActuatedOutput af = flown_unit.update(level_unit(p.unit), {});
  // THEN both put λ_s on the rotors: Σλ_z = Σλ_s
  EXPECT_TRUE(eq.collective_thrusts_n.isApprox(p.unit.static_thrust_n, 1e-12));
  EXPECT_TRUE(af.collective_thrusts_n.isApprox(p.unit.static_thrust_n, 1e-12));
  EXPECT_NEAR(af.collective_thrusts_n.sum(), af.collective_force_n, 1e-12);
  // WHEN the as-flown integral carries into the assembled controller (either rule: equal z gains)
  for (const CarryOverRule rule : {CarryOverRule::kOurs, CarryOverRule::kMakers}) {
    CarryOverPolicy policy;
    policy.rule = rule;
    FullyActuatedController whole(p.whole, {}, kPeriod_s);
    whole.import_integrals(carry_over(flown_unit.export_integrals(), policy, Eigen::Matrix3d::Identity(),
                                      FullyActuatedGains::default_position_gains().ki));
    // THEN the pair asks for m_pair g/η: a surplus of m_pair g (1/η − 1) over its weight
    const FullyActuatedOutput out = whole.update({}, {});
    EXPECT_NEAR(out.force_world_n.z(), p.whole.mass_kg * kG / eta, 1e-9) << to_string(rule);
  }
}

}  // namespace
}  // namespace trady
