// Rigid-body dynamics with a quaternion attitude (equation:translation, equation:rotation),
// integrated here with a plain fixed-step RK4.

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>

#include "test_support.hpp"
#include "trady/dynamics/body_properties.hpp"
#include "trady/dynamics/newton_euler.hpp"

namespace trady {
namespace {

using testing::in_range;

// One RK4 step under a constant body-frame wrench.
void rk4_step(const RigidBodyParameters& p, RigidBodyStateVector& x, const Eigen::Vector3d& f,
              const Eigen::Vector3d& tau, double dt) {
  RigidBodyStateVector k1, k2, k3, k4;
  rigid_body_derivative(p, x, f, tau, k1);
  rigid_body_derivative(p, RigidBodyStateVector(x + 0.5 * dt * k1), f, tau, k2);
  rigid_body_derivative(p, RigidBodyStateVector(x + 0.5 * dt * k2), f, tau, k3);
  rigid_body_derivative(p, RigidBodyStateVector(x + dt * k3), f, tau, k4);
  x += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

// A random physically valid inertia: principal moments obeying the triangle inequality, rotated.
Eigen::Matrix3d random_inertia() {
  const double a = in_range(0.005, 0.05);
  const double b = in_range(0.005, 0.05);
  const double c = in_range(std::abs(a - b) + 1e-3, a + b);
  const Eigen::Matrix3d r = testing::rotation().toRotationMatrix();
  return r * Eigen::Vector3d(a, b, c).asDiagonal() * r.transpose();
}

// A torque-free body: world-frame angular momentum and rotational energy are invariants.
// Over 2 s at dt = 1 ms with |ω| ≤ 6 rad/s, RK4 keeps both within 1e-8 relative (observed: ≤ 7e-12 over 200 random
// bodies).
RC_GTEST_PROP(NewtonEuler, TorqueFreeBodyConservesMomentumAndEnergy, ()) {
  const RigidBodyParameters p = make_rigid_body_parameters(in_range(0.5, 3.0), random_inertia());
  RigidBodyStateVector x = make_rigid_body_state(testing::vector_in_box(1.0), testing::vector_in_box(1.0),
                                                 testing::rotation(), testing::vector_in_box(3.5));
  const Eigen::Vector3d momentum0 = angular_momentum_world(p, x);
  const double energy0 = rotational_kinetic_energy(p, x);
  RC_PRE(energy0 > 1e-6);
  const double dt = 1e-3;
  double worst_norm_error = 0.0;
  for (int step = 0; step < 2000; ++step) {
    rk4_step(p, x, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), dt);
    worst_norm_error = std::max(worst_norm_error, std::abs(normalize_attitude(x) - 1.0));
  }
  RC_ASSERT((angular_momentum_world(p, x) - momentum0).norm() <= 1e-8 * momentum0.norm());
  RC_ASSERT(std::abs(rotational_kinetic_energy(p, x) - energy0) <= 1e-8 * energy0);
  // The quaternion drifts from unit length by less than 1e-10 per step before renormalisation.
  RC_ASSERT(worst_norm_error < 1e-10);
}

TEST(NewtonEuler, QuaternionStaysUnitWithoutRenormalisation) {
  const RigidBodyParameters p = make_rigid_body_parameters(1.1, trady_unit_body().inertia_kgm2);
  RigidBodyStateVector x = make_rigid_body_state(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                                 Eigen::Quaterniond::Identity(), Eigen::Vector3d(2.0, -1.0, 4.0));
  for (int step = 0; step < 5000; ++step) {
    rk4_step(p, x, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 1e-3);
  }
  EXPECT_NEAR(attitude(x).norm(), 1.0, 1e-8);
}

// Free fall from rest: z(t) = z0 − g t²/2, exact for RK4 (a quadratic) up to round-off; spinning does
// not change the translation.
TEST(NewtonEuler, FreeFallMatchesTheClosedForm) {
  const RigidBodyParameters p = make_rigid_body_parameters(2.2, Eigen::Vector3d(0.01, 0.1, 0.11).asDiagonal());
  const double z0 = 10.0;
  RigidBodyStateVector x = make_rigid_body_state({0.0, 0.0, z0}, Eigen::Vector3d(0.5, 0.0, 0.0),
                                                 Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX())),
                                                 Eigen::Vector3d(1.0, 2.0, 3.0));
  const double dt = 0.01;
  for (int step = 1; step <= 100; ++step) {
    rk4_step(p, x, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), dt);
    normalize_attitude(x);
    const double t = step * dt;
    ASSERT_NEAR(x[RigidBodyState::kPosition + 2], z0 - 0.5 * kGravity_mps2 * t * t, 1e-10) << "t = " << t;
    ASSERT_NEAR(x[RigidBodyState::kPosition + 0], 0.5 * t, 1e-12);
    ASSERT_NEAR(x[RigidBodyState::kVelocity + 2], -kGravity_mps2 * t, 1e-10);
  }
}

// Thrust mg along the body z of a level body is an equilibrium; tilted, the force is rotated into {W}.
TEST(NewtonEuler, ForceIsRotatedIntoTheWorldFrame) {
  const RigidBodyParameters p = make_rigid_body_parameters(1.1, Eigen::Matrix3d::Identity() * 0.01);
  RigidBodyStateVector x_dot;
  const RigidBodyStateVector level = make_rigid_body_state(Eigen::Vector3d::Zero());
  rigid_body_derivative(p, level, Eigen::Vector3d(0, 0, 1.1 * kGravity_mps2), Eigen::Vector3d::Zero(), x_dot);
  EXPECT_LT(x_dot.norm(), 1e-12);
  // Pitched by +90° about y, body z points along world +x.
  const RigidBodyStateVector pitched =
      make_rigid_body_state(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                            Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2.0, Eigen::Vector3d::UnitY())));
  rigid_body_derivative(p, pitched, Eigen::Vector3d(0, 0, 1.1), Eigen::Vector3d::Zero(), x_dot);
  EXPECT_TRUE(x_dot.segment<3>(RigidBodyState::kVelocity).isApprox(Eigen::Vector3d(1.0, 0.0, -kGravity_mps2)));
  // Torque about body x gives ω̇ = I⁻¹ τ.
  rigid_body_derivative(p, level, Eigen::Vector3d::Zero(), Eigen::Vector3d(0.02, 0, 0), x_dot);
  EXPECT_TRUE(x_dot.segment<3>(RigidBodyState::kAngularVelocity).isApprox(Eigen::Vector3d(2.0, 0.0, 0.0)));
}

TEST(NewtonEuler, DerivativeWorksOnMappedMemory) {
  // The simulator hands raw solver arrays; Eigen::Map must bind to the Ref arguments without copies.
  double state[13] = {0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 1};
  double derivative[13] = {};
  const RigidBodyParameters p = make_rigid_body_parameters(1.0, Eigen::Matrix3d::Identity());
  rigid_body_derivative(p, Eigen::Map<const Eigen::VectorXd>(state, 13), Eigen::Vector3d::Zero(),
                        Eigen::Vector3d::Zero(), Eigen::Map<Eigen::VectorXd>(derivative, 13));
  EXPECT_DOUBLE_EQ(derivative[5], -kGravity_mps2);
  EXPECT_DOUBLE_EQ(derivative[9], 0.5);  // q̇_z = ½ w ω_z
}

TEST(NewtonEuler, RejectsBadParameters) {
  EXPECT_THROW((void)make_rigid_body_parameters(0.0, Eigen::Matrix3d::Identity()), std::invalid_argument);
  try {
    (void)make_rigid_body_parameters(1.0, Eigen::Vector3d(1.0, 1.0, 0.0).asDiagonal());
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("positive definite"), std::string::npos) << e.what();
  }
  Eigen::Matrix3d asymmetric = Eigen::Matrix3d::Identity();
  asymmetric(0, 1) = 0.1;
  EXPECT_THROW((void)make_rigid_body_parameters(1.0, asymmetric), std::invalid_argument);
}

}  // namespace
}  // namespace trady
