// Static hover thrust λ_s and the tilted frame {C} (equation:force_condition … equation:final2).

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>

#include "test_support.hpp"
#include "trady/dynamics/assembly.hpp"
#include "trady/dynamics/static_thrust.hpp"

namespace trady {
namespace {

using testing::in_range;

void expect_rotation(const Eigen::Matrix3d& r) {
  RC_ASSERT((r.transpose() * r - Eigen::Matrix3d::Identity()).norm() < 1e-12);
  RC_ASSERT(std::abs(r.determinant() - 1.0) < 1e-12);
}

RC_GTEST_PROP(StaticHover, LeastNormThrustIsTorqueFreeAndCarriesTheWeight, ()) {
  // GIVEN a random configuration of 4–8 upward rotors and a mass
  const int n = *rc::gen::inRange(4, 9);
  const RotorConfiguration config = testing::rotor_configuration(n);
  const double mass = in_range(0.2, 5.0);
  const double weight = mass * kGravity_mps2;
  const CounterTorque flag = *rc::gen::element(CounterTorque::kOmit, CounterTorque::kInclude);
  // The 4×n system must be regular; skip the (measure-zero, but possible on a grid) degenerate draws.
  Eigen::MatrixXd system(4, n);
  system << config.rotational_allocation(flag), config.translational_allocation().row(2);
  RC_PRE(Eigen::JacobiSVD<Eigen::MatrixXd>(system).singularValues()[3] > 1e-6);
  // WHEN λ_s is the least-norm solution
  const StaticHover hover = static_hover(config, mass, StaticThrustMethod::kLeastNorm, flag);
  // THEN Q_rot λ_s = 0 (equation:torquecondition2) and ‖Q_tran λ_s‖ = mg (equation:forcecondition2)
  const double scale = std::max(1.0, hover.lambda_s_n.norm());
  RC_ASSERT((config.rotational_allocation(flag) * hover.lambda_s_n).norm() < 1e-9 * scale);
  RC_ASSERT(std::abs((config.translational_allocation() * hover.lambda_s_n).norm() - weight) < 1e-9 * weight);
  // AND R_C is a rotation with R_C F_z = (0, 0, mg) (equation:define_rc)
  expect_rotation(hover.rotation_c);
  RC_ASSERT((hover.rotation_c * hover.hover_force_n - Eigen::Vector3d(0, 0, weight)).norm() < 1e-9 * weight);
  // AND in {C}: Q'_tran λ_s = (0, 0, mg), Q'_rot λ_s = 0 (equation:force_condition, equation:torque_condition)
  RC_ASSERT((hover.q_tran_c * hover.lambda_s_n - Eigen::Vector3d(0, 0, weight)).norm() < 1e-9 * weight);
  RC_ASSERT((hover.q_rot_c * hover.lambda_s_n).norm() < 1e-9 * scale);
  // AND for n > 4 no torque-free thrust with the same vertical force has a smaller norm: λ_s is
  // orthogonal to the null space of the 4×n system (up to the final rescaling, which keeps direction).
  const Eigen::MatrixXd kernel = Eigen::FullPivLU<Eigen::MatrixXd>(system).kernel();
  if (kernel.cols() > 0 && kernel.norm() > 0.0) {
    RC_ASSERT((kernel.transpose() * hover.lambda_s_n).norm() < 1e-8 * scale);
  }
}

RC_GTEST_PROP(StaticHover, UniformThrustCarriesTheWeightAndTiltsMatchTheForce, ()) {
  const int n = *rc::gen::inRange(3, 9);
  const RotorConfiguration config = testing::rotor_configuration(n);
  const double mass = in_range(0.2, 5.0);
  const double weight = mass * kGravity_mps2;
  const StaticHover hover = static_hover(config, mass, StaticThrustMethod::kUniform);
  RC_ASSERT((hover.lambda_s_n.array() == hover.lambda_s_n[0]).all());
  RC_ASSERT(std::abs(hover.hover_force_n.norm() - weight) < 1e-9 * weight);
  expect_rotation(hover.rotation_c);
  RC_ASSERT((hover.rotation_c * hover.hover_force_n - Eigen::Vector3d(0, 0, weight)).norm() < 1e-9 * weight);
  // F_z = R_y(θ_y) R_x(θ_x) ẑ mg
  const Eigen::Vector3d rebuilt =
      weight * (Eigen::AngleAxisd(hover.tilt_about_y_rad, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(hover.tilt_about_x_rad, Eigen::Vector3d::UnitX()) * Eigen::Vector3d::UnitZ());
  RC_ASSERT((rebuilt - hover.hover_force_n).norm() < 1e-9 * weight);
  // R_C is the least rotation: its axis is perpendicular to both F_z and z
  const Eigen::AngleAxisd axis_angle(hover.rotation_c);
  if (axis_angle.angle() > 1e-9) {
    RC_ASSERT(std::abs(axis_angle.axis().dot(Eigen::Vector3d::UnitZ())) < 1e-9);
    RC_ASSERT(std::abs(axis_angle.axis().dot(hover.hover_force_n.normalized())) < 1e-9);
  }
}

// The paper's unit: λ_s = λ_s·1 (constraint ∗3), measured λ_s = 3.049 N, F_z leans 0.0414 rad towards
// +x about y; R_C rotates it back about y by −0.0414 rad. The torque it leaves is λ_s Q_rot·1 ≈
// (0, −0.024, 0) N·m (without the counter torque), small against τ_min,unit = 0.64 N·m.
TEST(StaticHover, TradyUnitUniformThrust) {
  const StaticHover hover = static_hover(RotorConfiguration::trady_unit(), kTradyUnitMass_kg);
  EXPECT_NEAR(hover.lambda_s_n[0], 3.049, 1e-3);
  EXPECT_NEAR(hover.tilt_about_x_rad, 0.0, 1e-12);
  EXPECT_NEAR(hover.tilt_about_y_rad, 0.0414, 1e-4);
  EXPECT_TRUE(hover.rotation_c.isApprox(
      Eigen::AngleAxisd(-hover.tilt_about_y_rad, Eigen::Vector3d::UnitY()).toRotationMatrix(), 1e-12));
  EXPECT_NEAR(hover.torque_residual_nm.norm(), 0.0239, 1e-4);
  EXPECT_TRUE(hover.feasible);
}

// For n = 4 the torque-free λ_s is unique: about ±2 % around 3.05 N, tilt 0.035 rad (omit) or
// 0.047 rad (with the counter torque).
TEST(StaticHover, TradyUnitTorqueFreeThrustIsCloseToUniform) {
  for (const CounterTorque flag : {CounterTorque::kOmit, CounterTorque::kInclude}) {
    const StaticHover hover =
        static_hover(RotorConfiguration::trady_unit(), kTradyUnitMass_kg, StaticThrustMethod::kLeastNorm, flag);
    EXPECT_LT(hover.torque_residual_nm.norm(), 1e-12);
    EXPECT_LT((hover.lambda_s_n.array() / 3.049 - 1.0).abs().maxCoeff(), 0.025);
    EXPECT_GT(hover.tilt_about_y_rad, 0.03);
    EXPECT_LT(hover.tilt_about_y_rad, 0.05);
    EXPECT_TRUE(hover.feasible);
  }
}

// Assembled: the two units' leans cancel, so {C} coincides with {CoG}.
TEST(StaticHover, AssembledPairHoversLevel) {
  const AssembledModel pair = assemble(UnitModel::trady_unit(), UnitModel::trady_unit());
  const StaticHover hover =
      static_hover(pair.rotors, pair.body.mass_kg, StaticThrustMethod::kLeastNorm, CounterTorque::kInclude);
  EXPECT_NEAR(hover.tilt_about_x_rad, 0.0, 1e-12);
  EXPECT_NEAR(hover.tilt_about_y_rad, 0.0, 1e-12);
  EXPECT_TRUE(hover.rotation_c.isApprox(Eigen::Matrix3d::Identity(), 1e-12));
  EXPECT_NEAR(hover.hover_force_n.z(), 2.2 * kGravity_mps2, 1e-9);
  EXPECT_TRUE(hover.feasible);
}

TEST(StaticHover, RejectsBadInput) {
  const RotorConfiguration unit = RotorConfiguration::trady_unit();
  EXPECT_THROW((void)static_hover(unit, 0.0), std::invalid_argument);
  EXPECT_THROW((void)static_hover(unit, 1.0, StaticThrustMethod::kUniform, CounterTorque::kOmit, -9.81),
               std::invalid_argument);
  const RotorConfiguration downward({Rotor{Eigen::Vector3d::Zero(), -Eigen::Vector3d::UnitZ(), 1}}, 0.0, 7.0);
  try {
    (void)static_hover(downward, 1.0);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("point up"), std::string::npos) << e.what();
  }
  const RotorConfiguration two(
      {Rotor{{0.1, 0, 0}, Eigen::Vector3d::UnitZ(), 1}, Rotor{{-0.1, 0, 0}, Eigen::Vector3d::UnitZ(), -1}}, 0.0, 7.0);
  try {
    (void)static_hover(two, 1.0, StaticThrustMethod::kLeastNorm);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("has rank"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)minimal_rotation_to_z(Eigen::Vector3d::Zero()), std::invalid_argument);
  EXPECT_THROW((void)minimal_rotation_to_z(-Eigen::Vector3d::UnitZ()), std::invalid_argument);
}

}  // namespace
}  // namespace trady
