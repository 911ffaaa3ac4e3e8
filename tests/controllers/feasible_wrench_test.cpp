// Guaranteed force/torque (inscribed ball of the feasible-wrench zonotope): closed-form polytopes,
// error paths, and properties checked against an independent exact membership test.
// Case counts and seeds: RC_PARAMS="max_success=N seed=S".

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <cstdlib>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>

#include <Eigen/Dense>

#include "trady/controllers/feasible_wrench.hpp"
#include "trady/dynamics/assembly.hpp"

namespace trady {
namespace {

// The properties draw the same cases on every run unless RC_PARAMS says otherwise (RapidCheck reads
// it on the first property, after static initialisation).
struct FixedRapidCheckSeed {
  FixedRapidCheckSeed() { ::setenv("RC_PARAMS", "seed=4242", /*overwrite=*/0); }
};
const FixedRapidCheckSeed fixed_rapidcheck_seed;

using Eigen::Matrix3Xd;
using Eigen::Vector3d;

// Exact membership test for Z = {Uλ : 0 ≤ λ ≤ λ_max}, written without the support function. A vertex
// of the thrust polytope {λ : Uλ = p, 0 ≤ λ ≤ λ_max} has at most rank U = 3 entries strictly between
// the bounds, on linearly independent columns; so when p ∈ Z, some independent triple of "free" columns
// with every other thrust at 0 or λ_max solves Uλ = p within the bounds. Returns that λ, or nothing.
std::optional<Eigen::VectorXd> thrusts_reaching(const Matrix3Xd& u, double lambda_max, const Vector3d& p) {
  const int n = static_cast<int>(u.cols());
  const double bound_slack = 1e-9 * std::max(1.0, lambda_max);
  for (int a = 0; a < n; ++a) {
    for (int b = a + 1; b < n; ++b) {
      for (int c = b + 1; c < n; ++c) {
        Eigen::Matrix3d basis;
        basis << u.col(a), u.col(b), u.col(c);
        const Eigen::FullPivLU<Eigen::Matrix3d> lu(basis);
        if (lu.rank() < 3) continue;
        const int others = n - 3;
        for (long pattern = 0; pattern < (1L << others); ++pattern) {
          Eigen::VectorXd lambda = Eigen::VectorXd::Zero(n);
          int bit = 0;
          for (int k = 0; k < n; ++k) {
            if (k == a || k == b || k == c) continue;
            lambda(k) = ((pattern >> bit++) & 1L) != 0 ? lambda_max : 0.0;
          }
          const Vector3d free = lu.solve(p - u * lambda);
          if ((free.array() < -bound_slack).any() || (free.array() > lambda_max + bound_slack).any()) continue;
          lambda(a) = std::clamp(free(0), 0.0, lambda_max);
          lambda(b) = std::clamp(free(1), 0.0, lambda_max);
          lambda(c) = std::clamp(free(2), 0.0, lambda_max);
          if ((u * lambda - p).norm() <= 1e-6) return lambda;
        }
      }
    }
  }
  return std::nullopt;
}

bool reachable(const Matrix3Xd& u, double lambda_max, const Vector3d& p) {
  return thrusts_reaching(u, lambda_max, p).has_value();
}

// ---- closed forms ----------------------------------------------------------------------------------

TEST(InscribedBall, OrthogonalDirectionsGiveABox) {
  // GIVEN three mutually orthogonal unit directions and λ_max = 2: Z is the box [0, 2]³.
  const Matrix3Xd u = Eigen::Matrix3d::Identity();
  // WHEN the offset is (1, 0.7, 1.2)
  const InscribedBall ball = inscribed_ball(u, 2.0, Vector3d(1.0, 0.7, 1.2));
  // THEN the nearest face is y = 0, at distance 0.7, with outward normal −e_y.
  EXPECT_NEAR(ball.radius, 0.7, 1e-12);
  EXPECT_NEAR((ball.normal - Vector3d(0.0, -1.0, 0.0)).norm(), 0.0, 1e-12);
  EXPECT_EQ(ball.rank, 3);
  EXPECT_EQ(ball.normals_tested, 6);  // three pairs, two orientations each
}

TEST(InscribedBall, OpposedPairsGiveACentredCubeAndParallelPairsAreSkipped) {
  // GIVEN ±e_x, ±e_y, ±e_z with λ_max = 1.5: Z = [−1.5, 1.5]³; (e_x, −e_x) etc. are parallel pairs.
  Matrix3Xd u(3, 6);
  u << 1, -1, 0, 0, 0, 0,  //
      0, 0, 1, -1, 0, 0,   //
      0, 0, 0, 0, 1, -1;
  const InscribedBall ball = inscribed_ball(u, 1.5, Vector3d::Zero());
  EXPECT_NEAR(ball.radius, 1.5, 1e-12);
  EXPECT_EQ(ball.normals_tested, 2 * (15 - 3));
}

TEST(InscribedBall, ParallelepipedAtItsCentreHasHalfTheSmallestHeight) {
  // GIVEN a = (1,0,0), b = (1,1,0), c = (0,0,2), λ_max = 1: a parallelepiped of volume 2 whose face
  // areas are |a×b| = 1, |b×c| = 2√2, |a×c| = 2, so its heights are 2, 1/√2 and 1.
  Matrix3Xd u(3, 3);
  u << 1, 1, 0,  //
      0, 1, 0,   //
      0, 0, 2;
  const Vector3d centre = 0.5 * u.rowwise().sum();
  // WHEN the offset is the centre THEN the ball touches the pair of faces spanned by b and c.
  const InscribedBall ball = inscribed_ball(u, 1.0, centre);
  EXPECT_NEAR(ball.radius, 0.5 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(std::abs(ball.normal.dot(Vector3d(1.0, -1.0, 0.0).normalized())), 1.0, 1e-12);
}

TEST(InscribedBall, OffsetOutsideGivesMinusTheDistanceToTheViolatedFace) {
  const Matrix3Xd u = Eigen::Matrix3d::Identity();
  const InscribedBall ball = inscribed_ball(u, 2.0, Vector3d(3.0, 1.0, 1.0));
  EXPECT_NEAR(ball.radius, -1.0, 1e-12);
  EXPECT_NEAR((ball.normal - Vector3d::UnitX()).norm(), 0.0, 1e-12);
}

TEST(InscribedBall, HoverOffsetOfFourVerticalRotorsIsOnTheBoundary) {
  // GIVEN four rotors pointing up (the columns are parallel, rank 1) and an offset m g on the z-axis.
  const Matrix3Xd u = Vector3d::UnitZ().replicate(1, 4);
  const InscribedBall ball = inscribed_ball(u, 7.0, Vector3d(0.0, 0.0, 10.0));
  // THEN no ball fits: the zonotope is a segment and the offset lies on its line.
  EXPECT_EQ(ball.rank, 1);
  EXPECT_EQ(ball.radius, 0.0);
}

TEST(InscribedBall, CoplanarColumnsGiveZeroInThePlaneAndMinusTheDistanceOffIt) {
  Matrix3Xd u(3, 4);
  u << 1, 0, -1, 1,  //
      0, 1, 0, 1,    //
      0, 0, 0, 0;
  const InscribedBall in_plane = inscribed_ball(u, 1.0, Vector3d(0.2, 0.3, 0.0));
  EXPECT_EQ(in_plane.rank, 2);
  EXPECT_EQ(in_plane.radius, 0.0);
  EXPECT_EQ(in_plane.normals_tested, 0);
  const InscribedBall off_plane = inscribed_ball(u, 1.0, Vector3d(0.2, 0.3, -1.5));
  EXPECT_NEAR(off_plane.radius, -1.5, 1e-12);
  EXPECT_NEAR((off_plane.normal + Vector3d::UnitZ()).norm(), 0.0, 1e-12);
}

TEST(InscribedBall, NoColumnsIsAPoint) {
  const InscribedBall ball = inscribed_ball(Matrix3Xd(3, 0), 7.0, Vector3d(0.0, 3.0, 4.0));
  EXPECT_EQ(ball.rank, 0);
  EXPECT_NEAR(ball.radius, -5.0, 1e-12);
}

TEST(ZonotopeSupport, SumsThePositiveParts) {
  Matrix3Xd u(3, 3);
  u << 1, -1, 0,  //
      0, 0, 1,    //
      0, 0, 0;
  EXPECT_DOUBLE_EQ(zonotope_support(u, 2.0, Vector3d(1.0, 0.5, 0.0)), 2.0 * 1.0 + 0.0 + 2.0 * 0.5);
}

TEST(InscribedBall, RejectsBadInputWithAMessage) {
  const Matrix3Xd u = Eigen::Matrix3d::Identity();
  const auto message_of = [](auto&& call) -> std::string {
    try {
      call();
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "no exception";
  };
  EXPECT_NE(message_of([&] { (void)inscribed_ball(u, -1.0, Vector3d::Zero()); }).find("lambda_max"), std::string::npos);
  EXPECT_NE(message_of([&] { (void)inscribed_ball(u, NAN, Vector3d::Zero()); }).find("lambda_max"), std::string::npos);
  Matrix3Xd bad = u;
  bad(1, 1) = INFINITY;
  EXPECT_NE(message_of([&] { (void)inscribed_ball(bad, 1.0, Vector3d::Zero()); }).find("column"), std::string::npos);
  EXPECT_NE(message_of([&] { (void)inscribed_ball(u, 1.0, Vector3d(NAN, 0, 0)); }).find("offset"), std::string::npos);
  InscribedBallOptions options;
  options.parallel_tolerance = 1.0;
  EXPECT_NE(message_of([&] { (void)inscribed_ball(u, 1.0, Vector3d::Zero(), options); }).find("parallel_tolerance"),
            std::string::npos);
}

TEST(ThrustsReaching, OracleAgreesWithTheBox) {
  // The test oracle itself, on the box [0, 2]³.
  const Matrix3Xd u = Eigen::Matrix3d::Identity();
  EXPECT_TRUE(reachable(u, 2.0, Vector3d(1.0, 2.0, 0.0)));
  EXPECT_FALSE(reachable(u, 2.0, Vector3d(1.0, 2.001, 0.0)));
  EXPECT_FALSE(reachable(u, 2.0, Vector3d(-0.001, 1.0, 1.0)));
}

// ---- rotor configurations -------------------------------------------------------------------------

TEST(GuaranteedWrench, UprightQuadrotorHasNoGuaranteedForce) {
  // GIVEN a plain quadrotor (every u_i = +z): its forces span only the z-axis.
  const double a = 0.12;
  const RotorConfiguration upright = RotorConfiguration::from_angles(
      {{a, a, 0}, {-a, a, 0}, {-a, -a, 0}, {a, -a, 0}}, {{0, 0}, {0, 0}, {0, 0}, {0, 0}}, {-1, 1, -1, 1}, -0.011, 7.0);
  const GuaranteedWrench w = guaranteed_wrench(upright, 1.1, CounterTorque::kInclude);
  // THEN f_min = 0 (rank 1, hover force on the line), while its torques span all three axes.
  EXPECT_EQ(w.force.rank, 1);
  EXPECT_EQ(w.force_n(), 0.0);
  EXPECT_EQ(w.torque.rank, 3);
  EXPECT_GT(w.torque_nm(), 0.0);
  // Without the counter torque it cannot yaw at all: τ_min = 0.
  EXPECT_EQ(guaranteed_wrench(upright, 1.1, CounterTorque::kOmit).torque.rank, 2);
}

TEST(GuaranteedWrench, UsesTheHoverForceOffsetAndLambdaMax) {
  const RotorConfiguration unit = RotorConfiguration::trady_unit();
  const GuaranteedWrench w = guaranteed_wrench(unit, 1.1, CounterTorque::kOmit, 9.81);
  const InscribedBall force =
      inscribed_ball(unit.translational_allocation(), 7.0, Eigen::Vector3d(0.0, 0.0, 1.1 * 9.81));
  EXPECT_DOUBLE_EQ(w.force_n(), force.radius);
  EXPECT_DOUBLE_EQ(w.torque_nm(),
                   inscribed_ball(unit.rotational_allocation(CounterTorque::kOmit), 7.0, Vector3d::Zero()).radius);
  EXPECT_NE(guaranteed_wrench(unit, 1.1, CounterTorque::kInclude).torque_nm(), w.torque_nm());
  // A heavier body has less force margin around its larger hover force.
  EXPECT_LT(guaranteed_wrench(unit, 1.5, CounterTorque::kOmit).force_n(), w.force_n());
}

TEST(GuaranteedWrench, AssembledForceMatchesTheStackedDirections) {
  // Second construction of the assembled body's force columns: the female's u_i and the male's u_i
  // turned by π about z (rotor positions do not enter f_min).
  const UnitModel unit = UnitModel::trady_unit();
  const AssembledModel pair = assemble(unit, unit);
  Matrix3Xd stacked(3, 8);
  const Eigen::Matrix3d half_turn = Eigen::AngleAxisd(std::numbers::pi, Vector3d::UnitZ()).toRotationMatrix();
  stacked << unit.rotors.translational_allocation(), half_turn * unit.rotors.translational_allocation();
  const double expected = inscribed_ball(stacked, 7.0, Vector3d(0.0, 0.0, 2.2 * 9.81)).radius;
  EXPECT_NEAR(guaranteed_wrench(pair.rotors, pair.body.mass_kg, CounterTorque::kOmit).force_n(), expected, 1e-12);
}

TEST(GuaranteedWrench, RejectsANonPositiveMassOrGravity) {
  const RotorConfiguration unit = RotorConfiguration::trady_unit();
  EXPECT_THROW((void)guaranteed_wrench(unit, 0.0, CounterTorque::kOmit), std::invalid_argument);
  EXPECT_THROW((void)guaranteed_wrench(unit, 1.1, CounterTorque::kOmit, -9.81), std::invalid_argument);
}

// ---- properties ------------------------------------------------------------------------------------

// A double uniformly in [lo, hi] with 1e-6 resolution (shrinks towards lo).
rc::Gen<double> in_range(double lo, double hi) {
  return rc::gen::map(rc::gen::inRange<int>(0, 1'000'001),
                      [lo, hi](int k) { return lo + (hi - lo) * static_cast<double>(k) / 1e6; });
}

Vector3d unit_vector() {
  const double z = *in_range(-1.0, 1.0);
  const double azimuth = *in_range(-M_PI, M_PI);
  const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  return {r * std::cos(azimuth), r * std::sin(azimuth), z};
}

struct RandomZonotope {
  Matrix3Xd columns;
  double lambda_max = 1.0;
  Vector3d offset;
};

// Rotor-like columns (directions of length 0.2–1.5 with a positive z-bias, like thrust or torque
// columns) and an offset near the zonotope's centre, so that both inside and outside cases occur.
RandomZonotope random_zonotope() {
  RandomZonotope z;
  const int n = *rc::gen::inRange(3, 9);
  z.columns.resize(3, n);
  for (int k = 0; k < n; ++k) {
    Vector3d d = unit_vector();
    d.z() += *in_range(0.0, 1.5);
    z.columns.col(k) = *in_range(0.2, 1.5) * d.normalized();
  }
  z.lambda_max = *in_range(0.5, 8.0);
  const Vector3d centre = 0.5 * z.lambda_max * z.columns.rowwise().sum();
  z.offset = centre + *in_range(0.0, 0.6) * z.lambda_max * unit_vector();
  RC_LOG() << "columns\n" << z.columns << "\nlambda_max " << z.lambda_max << " offset " << z.offset.transpose();
  return z;
}

RC_GTEST_PROP(InscribedBallProperty, SignOfTheRadiusTellsWhetherTheOffsetIsReachable, ()) {
  const RandomZonotope z = random_zonotope();
  const InscribedBall ball = inscribed_ball(z.columns, z.lambda_max, z.offset);
  RC_LOG() << "radius " << ball.radius << " rank " << ball.rank;
  RC_PRE(ball.rank == 3);
  const double margin = 1e-7 * z.lambda_max;
  if (ball.radius > margin) RC_ASSERT(reachable(z.columns, z.lambda_max, z.offset));
  if (ball.radius < -margin) RC_ASSERT(!reachable(z.columns, z.lambda_max, z.offset));
}

RC_GTEST_PROP(InscribedBallProperty, EveryPointInsideTheBallIsReachable, ()) {
  const RandomZonotope z = random_zonotope();
  const InscribedBall ball = inscribed_ball(z.columns, z.lambda_max, z.offset);
  RC_PRE(ball.rank == 3 && ball.radius > 1e-6);
  // GIVEN a point of the ball, on a random ray, up to 0.999 of the radius (or on its surface)
  const bool on_surface = *rc::gen::arbitrary<bool>();
  const double r = (on_surface ? 0.999 : *in_range(0.0, 0.999)) * ball.radius;
  const Vector3d point = z.offset + r * unit_vector();
  RC_LOG() << "radius " << ball.radius << " point " << point.transpose();
  // THEN thrusts in [0, λ_max] reproduce it to 1e-6.
  const auto lambda = thrusts_reaching(z.columns, z.lambda_max, point);
  RC_ASSERT(lambda.has_value());
  RC_ASSERT((lambda->array() >= 0.0).all() && (lambda->array() <= z.lambda_max).all());
  RC_ASSERT((z.columns * *lambda - point).norm() <= 1e-6);
}

RC_GTEST_PROP(InscribedBallProperty, JustBeyondTheRadiusAlongTheNormalIsUnreachable, ()) {
  const RandomZonotope z = random_zonotope();
  const InscribedBall ball = inscribed_ball(z.columns, z.lambda_max, z.offset);
  RC_PRE(ball.rank == 3);
  const double step = 1e-4 * z.lambda_max;
  // The point on the minimising normal's plane is on the boundary: a little further out is unreachable,
  // a little less far (when that is still inside the ball) is reachable.
  RC_ASSERT(!reachable(z.columns, z.lambda_max, z.offset + (ball.radius + step) * ball.normal));
  if (ball.radius > step) RC_ASSERT(reachable(z.columns, z.lambda_max, z.offset + (ball.radius - step) * ball.normal));
}

RC_GTEST_PROP(InscribedBallProperty, SupportOfEveryUnitDirectionBoundsTheRadius, ()) {
  // Cross-check of the facet enumeration: for an offset inside Z and any unit direction h,
  // support(h) − hᵀ·offset is at least the radius (the ball lies in every supporting half-space), with
  // equality along the normal. (Outside Z the nearest point may be an edge or a vertex, whose
  // direction is no facet normal, so this holds only inside.)
  const RandomZonotope z = random_zonotope();
  const InscribedBall ball = inscribed_ball(z.columns, z.lambda_max, z.offset);
  RC_PRE(ball.rank == 3 && ball.radius >= 0.0);
  for (int k = 0; k < 20; ++k) {
    const Vector3d h = unit_vector();
    RC_ASSERT(zonotope_support(z.columns, z.lambda_max, h) - h.dot(z.offset) >= ball.radius - 1e-9);
  }
  RC_ASSERT(std::abs(zonotope_support(z.columns, z.lambda_max, ball.normal) - ball.normal.dot(z.offset) -
                     ball.radius) <= 1e-9);
}

}  // namespace
}  // namespace trady
