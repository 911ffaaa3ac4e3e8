// Capture (merge) and release (split) of two rigid bodies: momentum conservation checked by formulas
// written independently of the implementation, round trips through part_state(), the capture misfit,
// and the error paths. Case counts and seeds: RC_PARAMS="max_success=N seed=S".

#include <gtest/gtest.h>

#include <rapidcheck/gtest.h>
#include <random>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "test_support.hpp"
#include "trady/dynamics/assembly.hpp"
#include "trady/dynamics/body_properties.hpp"
#include "trady/dynamics/newton_euler.hpp"
#include "trady/dynamics/rigid_coupling.hpp"

namespace trady {
namespace {

// The properties draw the same cases on every run unless RC_PARAMS says otherwise (RapidCheck reads
// it on the first property, after static initialisation).
struct FixedRapidCheckSeed {
  FixedRapidCheckSeed() { ::setenv("RC_PARAMS", "seed=8086", /*overwrite=*/0); }
};
const FixedRapidCheckSeed fixed_rapidcheck_seed;

using Eigen::Vector3d;
using testing::in_range;
using testing::vector_in_box;

// A random physically valid inertia: principal moments obeying the triangle inequality, rotated.
Eigen::Matrix3d random_inertia() {
  const double a = in_range(0.005, 0.05);
  const double b = in_range(0.005, 0.05);
  const double c = in_range(std::abs(a - b) + 1e-3, a + b);
  const Eigen::Matrix3d r = testing::rotation().toRotationMatrix();
  return r * Vector3d(a, b, c).asDiagonal() * r.transpose();
}

RigidBodyStateVector random_state() {
  return make_rigid_body_state(vector_in_box(1.0), vector_in_box(1.0), testing::rotation(), vector_in_box(3.0));
}

// Two parts, their poses in the combined CoG frame (m_a t_a + m_b t_b = 0) and combined parameters
// consistent with them by the parallel-axis theorem.
struct Pair {
  RigidBodyParameters a, b, combined;
  Eigen::Isometry3d pose_a, pose_b;
};

Pair make_pair(double m_a, const Eigen::Matrix3d& i_a, double m_b, const Eigen::Matrix3d& i_b,
               const Eigen::Isometry3d& pose_a, const Eigen::Isometry3d& pose_b) {
  const BodyProperties whole = combine(BodyProperties{m_a, Vector3d::Zero(), i_a}.transformed(pose_a),
                                       BodyProperties{m_b, Vector3d::Zero(), i_b}.transformed(pose_b));
  return {make_rigid_body_parameters(m_a, i_a), make_rigid_body_parameters(m_b, i_b),
          make_rigid_body_parameters(whole.mass_kg, whole.inertia_kgm2), pose_a, pose_b};
}

Pair random_pair() {
  const double m_a = in_range(0.3, 3.0);
  const double m_b = in_range(0.3, 3.0);
  const Vector3d t_a = vector_in_box(0.5);
  Eigen::Isometry3d pose_a = Eigen::Translation3d(t_a) * testing::rotation();
  Eigen::Isometry3d pose_b = Eigen::Translation3d(-m_a / m_b * t_a) * testing::rotation();
  return make_pair(m_a, random_inertia(), m_b, random_inertia(), pose_a, pose_b);
}

// The docked TRADY pair: two units' CoG frames in the assembled CoG frame.
Pair trady_pair() {
  const UnitModel unit = UnitModel::trady_unit();
  const AssembledModel assembled = assemble(unit, unit);
  const Eigen::Isometry3d to_cog(Eigen::Translation3d(unit.body.center_of_mass_m));
  return {make_rigid_body_parameters(unit.body.mass_kg, unit.body.inertia_kgm2),
          make_rigid_body_parameters(unit.body.mass_kg, unit.body.inertia_kgm2),
          make_rigid_body_parameters(assembled.body.mass_kg, assembled.body.inertia_kgm2),
          assembled.female_pose * to_cog, assembled.male_pose * to_cog};
}

Vector3d position(const RigidBodyStateVector& x) { return x.segment<3>(RigidBodyState::kPosition); }
Vector3d velocity(const RigidBodyStateVector& x) { return x.segment<3>(RigidBodyState::kVelocity); }

// Linear and angular momentum of a set of bodies about a fixed point o, written from the definitions
// L_o = Σ m_i (r_i − o) × v_i + R_i I_i ω_i (a different grouping than the implementation's, which works
// with velocities relative to the centre of mass). `scale` collects the terms' magnitudes.
struct Momenta {
  Vector3d linear = Vector3d::Zero();
  Vector3d angular = Vector3d::Zero();
  double linear_scale = 0.0;
  double angular_scale = 0.0;
  void add(const RigidBodyParameters& p, const RigidBodyStateVector& x, const Vector3d& o) {
    const Vector3d p_lin = p.mass_kg * velocity(x);
    const Vector3d orbital = (position(x) - o).cross(p_lin);
    const Vector3d spin = angular_momentum_world(p, x);
    linear += p_lin;
    angular += orbital + spin;
    linear_scale += p_lin.norm();
    angular_scale += orbital.norm() + spin.norm();
  }
};

void expect_throws_with(const std::function<void()>& call, const std::string& fragment) {
  try {
    call();
    ADD_FAILURE() << "expected std::invalid_argument mentioning '" << fragment << "'";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find(fragment), std::string::npos) << error.what();
  }
}

// GIVEN arbitrary states of two parts (any relative velocity, not in the rigid configuration)
// THEN total linear momentum and angular momentum, about the world origin and about the combined CoG,
// are the same before and after capture, within 1e-12 of the terms' magnitudes.
RC_GTEST_PROP(RigidCoupling, CaptureConservesLinearAndAngularMomentum, ()) {
  const Pair pair = random_pair();
  const RigidBodyStateVector a = random_state();
  const RigidBodyStateVector b = random_state();
  const RigidBodyStateVector merged = merge_rigid_bodies(pair.a, a, pair.pose_a, pair.b, b, pair.pose_b, pair.combined);

  RC_ASSERT(std::abs(attitude(merged).norm() - 1.0) < 1e-14);
  const double m = pair.a.mass_kg + pair.b.mass_kg;
  const Vector3d center = (pair.a.mass_kg * position(a) + pair.b.mass_kg * position(b)) / m;
  RC_ASSERT((position(merged) - center).norm() <= 1e-14 * (1.0 + center.norm()));

  for (const Vector3d& o : {Vector3d::Zero().eval(), center}) {
    Momenta before;
    before.add(pair.a, a, o);
    before.add(pair.b, b, o);
    Momenta after;
    after.add(pair.combined, merged, o);
    RC_ASSERT((after.linear - before.linear).norm() <= 1e-12 * before.linear_scale + 1e-300);
    RC_ASSERT((after.angular - before.angular).norm() <= 1e-12 * before.angular_scale + 1e-300);
  }
}

// GIVEN two equal bodies at ±d on x moving at ∓u, ±u on y, without spin (a head-on glancing capture)
// THEN by hand: the pair is at rest at the origin and spins about z with
//   ω_z = L_z / I_zz = 2 m d u / (2 I_zz,part + 2 m d²).
TEST(RigidCoupling, GlancingCaptureSpinsAsComputedByHand) {
  const double m = 1.5, d = 0.2, u = 0.3;
  const Eigen::Matrix3d i_part = Vector3d(0.01, 0.02, 0.025).asDiagonal();
  const Pair pair = make_pair(m, i_part, m, i_part, Eigen::Isometry3d(Eigen::Translation3d(-d, 0.0, 0.0)),
                              Eigen::Isometry3d(Eigen::Translation3d(d, 0.0, 0.0)));
  const RigidBodyStateVector a = make_rigid_body_state({-d, 0.0, 0.0}, {0.0, -u, 0.0});
  const RigidBodyStateVector b = make_rigid_body_state({d, 0.0, 0.0}, {0.0, u, 0.0});
  const RigidBodyStateVector merged = merge_rigid_bodies(pair.a, a, pair.pose_a, pair.b, b, pair.pose_b, pair.combined);
  const double expected = 2.0 * m * d * u / (2.0 * 0.025 + 2.0 * m * d * d);
  const RigidBodyStateVector want =
      make_rigid_body_state(Vector3d::Zero(), Vector3d::Zero(), Eigen::Quaterniond::Identity(), {0.0, 0.0, expected});
  EXPECT_LT((merged - want).norm(), 1e-14) << merged.transpose();
}

// GIVEN parts built with part_state() from a body state (the rigid configuration)
// THEN merging returns that body state (same quaternion sign), splitting again returns the parts, and
// the misfit is zero.
void check_round_trip(const Pair& pair, const RigidBodyStateVector& body) {
  const RigidBodyStateVector a = part_state(body, pair.pose_a);
  const RigidBodyStateVector b = part_state(body, pair.pose_b);
  const RigidBodyStateVector merged = merge_rigid_bodies(pair.a, a, pair.pose_a, pair.b, b, pair.pose_b, pair.combined);
  RC_ASSERT((merged - body).norm() <= 1e-12 * (1.0 + body.norm()));
  RC_ASSERT((part_state(merged, pair.pose_a) - a).norm() <= 1e-12 * (1.0 + a.norm()));
  RC_ASSERT((part_state(merged, pair.pose_b) - b).norm() <= 1e-12 * (1.0 + b.norm()));
  const CaptureMisfit misfit = capture_misfit(a, pair.pose_a, b, pair.pose_b, merged);
  RC_ASSERT(misfit.position_m <= 1e-12);
  RC_ASSERT(misfit.angle_rad <= 1e-12);
}

RC_GTEST_PROP(RigidCoupling, RigidConfigurationRoundTripsForRandomBodies, ()) {
  check_round_trip(random_pair(), random_state());
}

RC_GTEST_PROP(RigidCoupling, RigidConfigurationRoundTripsForTheTradyPair, ()) {
  check_round_trip(trady_pair(), random_state());
}

// part_state() by hand: a body at r turning at ω about its z axis carries a part at p = (0.4, 0, 0)
// yawed by π/2 with velocity ω ẑ × p = (0, 0.4 ω, 0), and the part sees the spin about its own z.
TEST(RigidCoupling, PartStateMatchesTheHandComputation) {
  const double omega = 2.0;
  const RigidBodyStateVector body =
      make_rigid_body_state({1.0, 2.0, 3.0}, {0.1, 0.0, 0.0}, Eigen::Quaterniond::Identity(), {0.0, 0.0, omega});
  const Eigen::Isometry3d pose =
      Eigen::Translation3d(0.4, 0.0, 0.0) * Eigen::AngleAxisd(std::numbers::pi / 2.0, Vector3d::UnitZ());
  const RigidBodyStateVector part = part_state(body, pose);
  EXPECT_LT((position(part) - Vector3d(1.4, 2.0, 3.0)).norm(), 1e-15);
  EXPECT_LT((velocity(part) - Vector3d(0.1, 0.4 * omega, 0.0)).norm(), 1e-15);
  EXPECT_LT(
      attitude(part).angularDistance(Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi / 2.0, Vector3d::UnitZ()))),
      1e-15);
  EXPECT_LT((part.segment<3>(RigidBodyState::kAngularVelocity) - Vector3d(0.0, 0.0, omega)).norm(), 1e-15);
}

// GIVEN the rigid configuration of a body x, then part b displaced by δ
// THEN against x the misfit is exactly ‖δ‖; against the merged state (whose CoG moved by m_b δ / M)
// it is max(m_a, m_b) ‖δ‖ / M, and the attitudes still fit.
RC_GTEST_PROP(RigidCoupling, MisfitEqualsAnImposedOffset, ()) {
  const Pair pair = random_pair();
  const RigidBodyStateVector body = random_state();
  const RigidBodyStateVector a = part_state(body, pair.pose_a);
  RigidBodyStateVector b = part_state(body, pair.pose_b);
  const Vector3d offset = vector_in_box(0.03);
  b.segment<3>(RigidBodyState::kPosition) += offset;

  const CaptureMisfit against_body = capture_misfit(a, pair.pose_a, b, pair.pose_b, body);
  RC_ASSERT(std::abs(against_body.position_m - offset.norm()) <= 1e-12);
  RC_ASSERT(against_body.angle_rad <= 1e-12);

  const RigidBodyStateVector merged = merge_rigid_bodies(pair.a, a, pair.pose_a, pair.b, b, pair.pose_b, pair.combined);
  const double m = pair.a.mass_kg + pair.b.mass_kg;
  const CaptureMisfit against_merged = capture_misfit(a, pair.pose_a, b, pair.pose_b, merged);
  RC_ASSERT(std::abs(against_merged.position_m - std::max(pair.a.mass_kg, pair.b.mass_kg) / m * offset.norm()) <=
            1e-12);
  RC_ASSERT(against_merged.angle_rad <= 1e-12);
}

// GIVEN the TRADY pair in rigid configuration, then the male turned by θ about a random axis
// THEN against the body the angle misfit is θ; the merged attitude is the equal-mass mean, half-way,
// so each unit is θ/2 from its rigid attitude.
RC_GTEST_PROP(RigidCoupling, MisfitEqualsAnImposedRotation, ()) {
  const Pair pair = trady_pair();
  const RigidBodyStateVector body = random_state();
  const RigidBodyStateVector a = part_state(body, pair.pose_a);
  RigidBodyStateVector b = part_state(body, pair.pose_b);
  const double angle = in_range(0.0, 0.5);
  Vector3d axis = vector_in_box(1.0);
  RC_PRE(axis.norm() > 1e-3);
  axis.normalize();
  set_attitude(b, attitude(b) * Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis)));

  RC_ASSERT(std::abs(capture_misfit(a, pair.pose_a, b, pair.pose_b, body).angle_rad - angle) <= 1e-12);
  const RigidBodyStateVector merged = merge_rigid_bodies(pair.a, a, pair.pose_a, pair.b, b, pair.pose_b, pair.combined);
  RC_ASSERT(std::abs(capture_misfit(a, pair.pose_a, b, pair.pose_b, merged).angle_rad - angle / 2.0) <= 1e-12);
}

TEST(RigidCoupling, RejectsMalformedInputsNamingTheArgument) {
  const Pair pair = trady_pair();
  const RigidBodyStateVector x = part_state(make_rigid_body_state(Vector3d::Zero()), pair.pose_a);
  const RigidBodyStateVector y = part_state(make_rigid_body_state(Vector3d::Zero()), pair.pose_b);
  const auto merge = [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b, const Eigen::Isometry3d& pose_a,
                         const RigidBodyParameters& combined) {
    merge_rigid_bodies(pair.a, a, pose_a, pair.b, b, pair.pose_b, combined);
  };
  expect_throws_with([&] { merge(x.head<12>(), y, pair.pose_a, pair.combined); }, "a must have 13 entries");
  Eigen::VectorXd bad = y;
  bad[4] = std::numeric_limits<double>::quiet_NaN();
  expect_throws_with([&] { merge(x, bad, pair.pose_a, pair.combined); }, "b has a non-finite entry");
  Eigen::VectorXd zero_q = x;
  zero_q.segment<4>(RigidBodyState::kQuaternion).setZero();
  expect_throws_with([&] { merge(zero_q, y, pair.pose_a, pair.combined); }, "a: the attitude quaternion is zero");
  Eigen::Isometry3d scaled = pair.pose_a;
  scaled.linear() *= 1.01;
  expect_throws_with([&] { merge(x, y, scaled, pair.combined); }, "pose_a must be a finite proper rigid transform");
  Eigen::Isometry3d shifted = pair.pose_a;
  shifted.translation().x() += 0.01;
  expect_throws_with([&] { merge(x, y, shifted, pair.combined); }, "pose_a and pose_b must place the combined CoG");
  RigidBodyParameters heavy = pair.combined;
  heavy.mass_kg += 0.1;
  expect_throws_with([&] { merge(x, y, pair.pose_a, heavy); }, "combined.mass_kg");
  RigidBodyParameters flat = pair.combined;
  flat.inertia_kgm2(2, 2) = -1.0;
  expect_throws_with([&] { merge(x, y, pair.pose_a, flat); }, "combined.inertia_kgm2");
  RigidBodyParameters massless = pair.a;
  massless.mass_kg = 0.0;
  expect_throws_with([&] { merge_rigid_bodies(massless, x, pair.pose_a, pair.b, y, pair.pose_b, pair.combined); },
                     "part_a.mass_kg");
  expect_throws_with([&] { part_state(x.head<10>(), pair.pose_a); }, "part_state: body must have 13 entries");
  expect_throws_with([&] { part_state(x, scaled); }, "part_state: pose");
  expect_throws_with([&] { capture_misfit(x, pair.pose_a, y, pair.pose_b, bad); }, "capture_misfit: merged");
}

}  // namespace
}  // namespace trady

namespace trady {
namespace {

// body_state_from_part inverts part_state for any body state and rigid pose.
TEST(RigidCoupling, BodyStateFromPartInvertsPartState) {
  std::mt19937_64 rng(20261215);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 200; ++k) {
    const Eigen::Quaterniond q = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng) + 2.0).normalized();
    const RigidBodyStateVector body =
        make_rigid_body_state(Eigen::Vector3d(u(rng), u(rng), u(rng)), Eigen::Vector3d(u(rng), u(rng), u(rng)), q,
                              Eigen::Vector3d(u(rng), u(rng), u(rng)));
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = Eigen::AngleAxisd(3.0 * u(rng), Eigen::Vector3d(u(rng), u(rng), 1.0).normalized()).matrix();
    pose.translation() = Eigen::Vector3d(0.3 * u(rng), 0.3 * u(rng), 0.1 * u(rng));
    const RigidBodyStateVector back = body_state_from_part(part_state(body, pose), pose);
    RigidBodyStateVector expected = body;
    if (attitude(back).coeffs().dot(attitude(body).coeffs()) < 0.0)
      set_attitude(expected, Eigen::Quaterniond(-q.coeffs()));
    EXPECT_LT((back - expected).cwiseAbs().maxCoeff(), 1e-12) << "case " << k << " (seed 20261215)";
  }
}

}  // namespace
}  // namespace trady
