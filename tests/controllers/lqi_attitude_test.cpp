// LQI attitude design for the TRADY unit: weights, Riccati residual, closed-loop stability of the
// linear 9-state model (continuous and sampled at 40 Hz), gyroscopic feed-forward, input errors.

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>

#include "trady/controllers/dynamics_models.hpp"
#include "trady/controllers/lqi_attitude.hpp"

namespace trady {
namespace {

struct UnitDesign {
  UnderActuatedModel model = under_actuated_model(UnitModel::trady_unit());
  Eigen::Matrix3d inertia_c = model.rotation_c * model.inertia_kgm2 * model.rotation_c.transpose();
};

TEST(LqiAttitude, CostMatricesFollowTheMakersWeightsAndEquationWeight) {
  const UnitDesign unit;
  const LqiAttitude lqi(unit.inertia_c, unit.model.q_tran_c, unit.model.q_rot_c);
  // M = diag(p, d, p, d, p, d, i, i, i) in the state order [e, ė] per axis, then ∫e.
  Eigen::Matrix<double, 9, 1> expected_m;
  expected_m << 300, 1, 300, 1, 250, 50, 2, 2, 0.5;
  EXPECT_TRUE(lqi.state_weight().diagonal().isApprox(expected_m));
  EXPECT_TRUE((lqi.state_weight() - Eigen::Matrix<double, 9, 9>(expected_m.asDiagonal())).isZero());
  // N = W1 + Q'_tranᵀ W2 Q'_tran (equation:weight)
  const Eigen::Matrix4d n = Eigen::Matrix4d::Identity() + 100.0 * unit.model.q_tran_c.transpose() * unit.model.q_tran_c;
  EXPECT_TRUE(lqi.input_weight().isApprox(n, 1e-14));
}

TEST(LqiAttitude, InputMatrixPlacesTheAngularAccelerationRowsUnderTheRates) {
  const UnitDesign unit;
  const LqiAttitude lqi(unit.inertia_c, unit.model.q_tran_c, unit.model.q_rot_c);
  const Eigen::Matrix<double, 3, 4> accel = unit.inertia_c.inverse() * unit.model.q_rot_c;
  for (int axis = 0; axis < 3; ++axis) {
    EXPECT_TRUE(lqi.input_matrix().row(2 * axis).isZero());
    EXPECT_TRUE(lqi.input_matrix().row(2 * axis + 1).isApprox(accel.row(axis), 1e-12));
  }
  EXPECT_TRUE(lqi.input_matrix().bottomRows(3).isZero());
  const auto a = LqiAttitude::state_matrix();
  EXPECT_EQ(a(0, 1), 1.0);
  EXPECT_EQ(a(6, 0), 1.0);
  EXPECT_EQ(a(8, 4), 1.0);
  EXPECT_EQ(a.sum(), 6.0);
}

TEST(LqiAttitude, TradyUnitGainSolvesTheRiccatiEquationAndStabilisesTheLinearModel) {
  const UnitDesign unit;
  const LqiAttitude lqi(unit.inertia_c, unit.model.q_tran_c, unit.model.q_rot_c);
  // GIVEN the makers' weights on the trady unit
  // THEN the CARE residual is at rounding level and A − BK is Hurwitz
  EXPECT_LT(lqi.riccati().relative_residual, 1e-12);
  EXPECT_LT(care_relative_residual(LqiAttitude::state_matrix(), lqi.input_matrix(), lqi.state_weight(),
                                   lqi.input_weight(), Eigen::MatrixXd(), lqi.riccati().p),
            1e-12);
  EXPECT_GT(lqi.stability_margin(), 0.0);
  // The slowest poles are the integral ones, near √(i/p): √(0.5/250) ≈ 0.045 (yaw), √(2/300) ≈ 0.082.
  EXPECT_NEAR(lqi.stability_margin(), std::sqrt(0.5 / 250.0), 2e-3);
  // λ_rot = +K x with error = desired − actual: a positive roll error raises the +y rotors (1, 2)
  // and lowers the −y rotors (3, 4), which rolls the unit positively.
  EXPECT_GT(lqi.gain()(0, 0), 0.0);
  EXPECT_GT(lqi.gain()(1, 0), 0.0);
  EXPECT_LT(lqi.gain()(2, 0), 0.0);
  EXPECT_LT(lqi.gain()(3, 0), 0.0);
  EXPECT_GT((unit.model.q_rot_c * lqi.gain().col(0))(0), 0.0);
}

TEST(LqiAttitude, SampledAt40HzTheLinearClosedLoopStaysStable) {
  // Zero-order hold at the paper's 0.025 s control period: x⁺ = (A_d − B_d K) x.
  const UnitDesign unit;
  const LqiAttitude lqi(unit.inertia_c, unit.model.q_tran_c, unit.model.q_rot_c);
  for (const double period_s : {0.001, 0.025}) {
    Eigen::Matrix<double, 13, 13> augmented = Eigen::Matrix<double, 13, 13>::Zero();
    augmented.topLeftCorner<9, 9>() = LqiAttitude::state_matrix() * period_s;
    augmented.topRightCorner<9, 4>() = -lqi.input_matrix() * period_s;
    const Eigen::Matrix<double, 13, 13> exponential = augmented.exp();
    const Eigen::Matrix<double, 9, 9> closed =
        exponential.topLeftCorner<9, 9>() + exponential.topRightCorner<9, 4>() * lqi.gain();
    EXPECT_LT(Eigen::EigenSolver<Eigen::MatrixXd>(closed).eigenvalues().cwiseAbs().maxCoeff(), 1.0) << period_s;
  }
}

TEST(LqiAttitude, ForceWeightReducesTheForceOfTheAttitudeThrusts) {
  // equation:force_norm: the W2 term penalises ‖Q'_tran λ_rot‖²; a heavier weight means less force.
  const UnitDesign unit;
  LqiWeights light;
  light.force = Eigen::Vector3d::Zero();
  const LqiAttitude without(unit.inertia_c, unit.model.q_tran_c, unit.model.q_rot_c, light);
  const LqiAttitude with(unit.inertia_c, unit.model.q_tran_c, unit.model.q_rot_c);
  const double force_without = (unit.model.q_tran_c * without.gain()).norm();
  const double force_with = (unit.model.q_tran_c * with.gain()).norm();
  EXPECT_LT(force_with, 0.5 * force_without);
  EXPECT_GT(without.stability_margin(), 0.0);
}

TEST(LqiAttitude, GyroscopicFeedForwardCancelsOmegaCrossIOmega) {
  const UnitDesign unit;
  const LqiAttitude lqi(unit.inertia_c, unit.model.q_tran_c, unit.model.q_rot_c);
  const Eigen::Vector3d w(1.5, -0.7, 2.0);
  const Eigen::Vector3d torque = unit.model.q_rot_c * lqi.gyroscopic_compensation(w);
  EXPECT_TRUE(torque.isApprox(w.cross(unit.inertia_c * w), 1e-12));
  EXPECT_TRUE(lqi.rotational_thrust(LqiState::Zero(), w).isApprox(lqi.gyroscopic_compensation(w)));
}

TEST(LqiAttitude, RejectsInvalidDesigns) {
  const UnitDesign unit;
  UnitAllocation flat = unit.model.q_rot_c;
  flat.row(2).setZero();  // no yaw torque
  try {
    LqiAttitude(unit.inertia_c, unit.model.q_tran_c, flat);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("rank 2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(LqiAttitude(-unit.inertia_c, unit.model.q_tran_c, unit.model.q_rot_c), std::invalid_argument);
  LqiWeights bad;
  bad.input = 0.0;
  EXPECT_THROW(LqiAttitude(unit.inertia_c, unit.model.q_tran_c, unit.model.q_rot_c, bad), std::invalid_argument);
  bad = LqiWeights{};
  bad.angle.x() = -1.0;
  EXPECT_THROW(LqiAttitude(unit.inertia_c, unit.model.q_tran_c, unit.model.q_rot_c, bad), std::invalid_argument);
}

RC_GTEST_PROP(LqiAttitude, StableForRandomWeightsOnTheTradyUnit, ()) {
  // Any positive weights give a stabilising design (equation:cost_func guarantees it).
  const UnitDesign unit;
  auto positive = [](double lo, double hi) {
    return rc::gen::map(rc::gen::inRange(0, 1001), [lo, hi](int k) { return lo * std::pow(hi / lo, k / 1000.0); });
  };
  LqiWeights w;
  w.angle = Eigen::Vector3d(*positive(1.0, 1e3), *positive(1.0, 1e3), *positive(1.0, 1e3));
  w.rate = Eigen::Vector3d(*positive(0.1, 1e2), *positive(0.1, 1e2), *positive(0.1, 1e2));
  w.integral = Eigen::Vector3d(*positive(0.01, 10.0), *positive(0.01, 10.0), *positive(0.01, 10.0));
  w.input = *positive(0.1, 10.0);
  w.force = Eigen::Vector3d::Constant(*positive(0.01, 1e3));
  const LqiAttitude lqi(unit.inertia_c, unit.model.q_tran_c, unit.model.q_rot_c, w);
  RC_ASSERT(lqi.riccati().relative_residual < 1e-9);
  RC_ASSERT(lqi.stability_margin() > 0.0);
}

}  // namespace
}  // namespace trady
