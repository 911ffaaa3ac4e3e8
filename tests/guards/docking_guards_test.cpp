// Relative poses between two frames and the tolerance boxes #1 / #2 built on them
// (equation:standby, equation:hash_1, equation:hash_2, table:hash_cond).

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

#include "trady/guards/docking_guards.hpp"
#include "trady/guards/relative_pose.hpp"

namespace trady {
namespace {

constexpr double kPi = std::numbers::pi;

Eigen::Quaterniond yaw_quaternion(double yaw) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
}

// A double uniformly in [lo, hi] (RapidCheck's arbitrary doubles span the whole range).
rc::Gen<double> in_range(double lo, double hi) {
  return rc::gen::map(rc::gen::inRange(0, 1'000'001), [lo, hi](int k) { return lo + (hi - lo) * (k / 1'000'000.0); });
}

rc::Gen<Eigen::Vector3d> vector_in(double half) {
  return rc::gen::map(rc::gen::tuple(in_range(-half, half), in_range(-half, half), in_range(-half, half)),
                      [](const auto& t) { return Eigen::Vector3d(std::get<0>(t), std::get<1>(t), std::get<2>(t)); });
}

rc::Gen<Eigen::Quaterniond> unit_quaternion() {
  return rc::gen::map(
      rc::gen::suchThat(rc::gen::tuple(in_range(-1, 1), in_range(-1, 1), in_range(-1, 1), in_range(-1, 1)),
                        [](const auto& t) {
                          const auto [w, x, y, z] = t;
                          return w * w + x * x + y * y + z * z > 0.05;
                        }),
      [](const auto& t) {
        const auto [w, x, y, z] = t;
        return Eigen::Quaterniond(w, x, y, z).normalized();
      });
}

rc::Gen<FramePose> frame_pose() {
  return rc::gen::map(rc::gen::pair(vector_in(5.0), unit_quaternion()), [](const auto& p) {
    return FramePose{p.first, p.second};
  });
}

// A relative pose around a box's target: each error uniformly within `spread` half-widths
// (unbounded axes get ±1 m).
rc::Gen<RelativePose> pose_near(const PoseBox& box, double spread) {
  return rc::gen::map(rc::gen::tuple(in_range(-spread, spread), in_range(-spread, spread), in_range(-spread, spread),
                                     in_range(-spread, spread)),
                      [box](const auto& t) {
                        const auto [u, v, w, s] = t;
                        const auto width = [&](PoseAxis a) { return box.bounds(a) ? box.half_width(a) : 1.0; };
                        RelativePose pose;
                        pose.position_m =
                            box.target_position_m +
                            Eigen::Vector3d(u * width(PoseAxis::kX), v * width(PoseAxis::kY), w * width(PoseAxis::kZ));
                        pose.yaw_rad = box.target_yaw_rad + s * width(PoseAxis::kYaw);
                        return pose;
                      });
}

// An 8-entry state: female (x, y, z, yaw), then male (x, y, z, yaw), all in {W}.
RelativePose pose_from_state(double, ConstStateRef x) {
  const FramePose female{x.segment<3>(0), yaw_quaternion(x[3])};
  const FramePose male{x.segment<3>(4), yaw_quaternion(x[7])};
  return relative_pose(female, male);
}

StateVector state_for(const RelativePose& rel, const Eigen::Vector3d& female_position, double female_yaw) {
  StateVector x(8);
  x.segment<3>(0) = female_position;
  x[3] = female_yaw;
  x.segment<3>(4) = female_position + yaw_quaternion(female_yaw) * rel.position_m;
  x[7] = female_yaw + rel.yaw_rad;
  return x;
}

// ---------------------------------------------------------------------------------------------
// relative_pose

TEST(RelativePose, MaleAtStandbyDistanceFacingBackHasZeroError) {
  const double female_yaw = 0.3;
  const FramePose female{{1.0, 2.0, 3.0}, yaw_quaternion(female_yaw)};
  const FramePose male{female.position_m + female.orientation * Eigen::Vector3d(0.6, 0.0, 0.0),
                       yaw_quaternion(female_yaw - kPi)};
  const RelativePose rel = relative_pose(female, male);
  EXPECT_NEAR(rel.position_m.x(), 0.6, 1e-12);
  EXPECT_NEAR(rel.position_m.y(), 0.0, 1e-12);
  EXPECT_NEAR(rel.position_m.z(), 0.0, 1e-12);
  EXPECT_NEAR(std::abs(rel.yaw_rad), kPi, 1e-12);
  EXPECT_GT(rel.yaw_rad, -kPi);  // (−π, π]
  EXPECT_NEAR(relative_yaw_error(rel.yaw_rad, -kPi), 0.0, 1e-12);
}

TEST(RelativePose, PositionIsExpressedInTheReferenceFrame) {
  // Reference yawed by +90°: its x axis is world +y.
  const FramePose f{{0.0, 0.0, 1.0}, yaw_quaternion(kPi / 2)};
  const FramePose m{{0.0, 0.5, 1.2}, yaw_quaternion(kPi / 2 + 0.1)};
  const RelativePose rel = relative_pose(f, m);
  EXPECT_NEAR(rel.position_m.x(), 0.5, 1e-12);
  EXPECT_NEAR(rel.position_m.y(), 0.0, 1e-12);
  EXPECT_NEAR(rel.position_m.z(), 0.2, 1e-12);
  EXPECT_NEAR(rel.yaw_rad, 0.1, 1e-12);
}

TEST(RelativePose, YawErrorWrapsIntoHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(relative_yaw_error(kPi, -kPi), 0.0);
  EXPECT_NEAR(relative_yaw_error(kPi - 0.05, -kPi), -0.05, 1e-12);
  EXPECT_NEAR(relative_yaw_error(-kPi + 0.05, -kPi), 0.05, 1e-12);
  EXPECT_DOUBLE_EQ(relative_yaw_error(0.0, -kPi), kPi);  // −π maps to +π
  EXPECT_THROW((void)relative_yaw_error(std::nan(""), 0.0), std::invalid_argument);
}

TEST(RelativePose, RejectsNonUnitQuaternionNamingTheField) {
  FramePose f;
  FramePose m;
  m.orientation = Eigen::Quaterniond(2.0, 0.0, 0.0, 0.0);
  try {
    (void)relative_pose(f, m);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("other.orientation"), std::string::npos) << e.what();
  }
  f.position_m.x() = std::numeric_limits<double>::infinity();
  EXPECT_THROW((void)relative_pose(f, FramePose{}), std::invalid_argument);
}

// Moving both frames by the same rigid motion leaves the relative pose unchanged.
RC_GTEST_PROP(RelativePoseProperty, InvariantUnderCommonRigidMotion, ()) {
  const FramePose f = *frame_pose();
  const FramePose m = *frame_pose();
  const Eigen::Quaterniond q = *unit_quaternion();
  const Eigen::Vector3d p = *vector_in(10.0);
  const FramePose f2{q * f.position_m + p, q * f.orientation};
  const FramePose m2{q * m.position_m + p, q * m.orientation};
  const RelativePose a = relative_pose(f, m);
  const RelativePose b = relative_pose(f2, m2);
  RC_ASSERT((a.position_m - b.position_m).norm() < 1e-9);
  RC_ASSERT(std::abs(relative_yaw_error(a.yaw_rad, b.yaw_rad)) < 1e-7);
  RC_ASSERT(a.yaw_rad > -kPi && a.yaw_rad <= kPi);
}

// ---------------------------------------------------------------------------------------------
// Boxes

TEST(PoseBox, PaperTolerancesMatchTheTable) {
  const DockingTolerances t = DockingTolerances::paper();
  EXPECT_FALSE(t.alignment.bounds(PoseAxis::kX));
  EXPECT_DOUBLE_EQ(t.alignment.half_width(PoseAxis::kY), 0.02);
  EXPECT_DOUBLE_EQ(t.alignment.half_width(PoseAxis::kZ), 0.02);
  EXPECT_DOUBLE_EQ(t.alignment.half_width(PoseAxis::kYaw), 0.13);
  EXPECT_DOUBLE_EQ(t.docking.half_width(PoseAxis::kX), 0.005);
  EXPECT_DOUBLE_EQ(t.docking.half_width(PoseAxis::kY), 0.01);
  EXPECT_DOUBLE_EQ(t.docking.half_width(PoseAxis::kZ), 0.01);
  EXPECT_DOUBLE_EQ(t.docking.half_width(PoseAxis::kYaw), 0.01);
  EXPECT_DOUBLE_EQ(t.docking.target(PoseAxis::kX), 0.40);
  EXPECT_DOUBLE_EQ(t.alignment.target(PoseAxis::kX), 0.6);
  EXPECT_EQ(t.alignment.faces().size(), 6u);
  EXPECT_EQ(t.docking.faces().size(), 8u);
  EXPECT_NO_THROW(t.validate());
  EXPECT_THROW((void)DockingTolerances::paper(0.6, -0.1), std::invalid_argument);
}

TEST(PoseBox, StandbyPoseSatisfiesAlignmentButNotDocking) {
  const DockingTolerances t = DockingTolerances::paper();
  const RelativePose standby{{0.6, 0.0, 0.0}, kPi};
  EXPECT_TRUE(holds(t.alignment, standby));
  EXPECT_DOUBLE_EQ(robustness(t.alignment, standby), 1.0);
  EXPECT_FALSE(holds(t.docking, standby));  // 0.2 m short of the docked offset
  const auto v = violated_faces(t.docking, standby);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0], (BoxFace{PoseAxis::kX, BoxSide::kUpper}));
  EXPECT_NEAR(robustness(t.docking, standby), (0.005 - 0.2) / 0.005, 1e-9);

  const RelativePose drifted{{0.6, -0.03, 0.0}, kPi - 0.2};
  const auto w = violated_faces(t.alignment, drifted);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[0], (BoxFace{PoseAxis::kY, BoxSide::kLower}));
  EXPECT_EQ(w[1], (BoxFace{PoseAxis::kYaw, BoxSide::kLower}));  // error −0.2 rad
}

TEST(PoseBox, ValidationNamesFieldAndRange) {
  PoseBox b;
  b.half_width_m.y() = -0.1;
  try {
    b.validate("#1");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("half_width_m.y"), std::string::npos) << what;
    EXPECT_NE(what.find("(0, +inf]"), std::string::npos) << what;
    EXPECT_NE(what.find("#1"), std::string::npos) << what;
  }
  PoseBox c;
  c.yaw_half_width_rad = 4.0;
  EXPECT_THROW(c.validate(), std::invalid_argument);
  PoseBox d;
  d.target_yaw_rad = std::nan("");
  EXPECT_THROW(d.validate(), std::invalid_argument);
  EXPECT_THROW((void)inside_predicate(PoseBox{}, nullptr, "p"), std::invalid_argument);
  EXPECT_THROW((void)exit_predicates(c, pose_from_state, "p"), std::invalid_argument);
}

TEST(Validator, AcceptsThePaperTolerances) {
  const DockingTolerances t = DockingTolerances::paper();
  EXPECT_FALSE(t.nesting_violation().has_value()) << *t.nesting_violation();
}

TEST(Validator, RejectsWiderInnerBoundNamingAxisAndNumbers) {
  DockingTolerances t = DockingTolerances::paper();
  t.docking.half_width_m.y() = 0.03;
  const auto why = t.nesting_violation();
  ASSERT_TRUE(why.has_value());
  EXPECT_NE(why->find("y:"), std::string::npos) << *why;
  EXPECT_NE(why->find("0.03"), std::string::npos) << *why;
  EXPECT_NE(why->find("0.02"), std::string::npos) << *why;
  EXPECT_EQ(why->find("z:"), std::string::npos) << *why;
  EXPECT_THROW(t.validate(), std::invalid_argument);
}

TEST(Validator, ShiftedTargetsAndUnboundedInnerAxesAreCaught) {
  DockingTolerances t = DockingTolerances::paper();
  t.docking.target_yaw_rad = -kPi + 0.125;  // 0.125 + 0.01 > 0.13
  t.docking.target_position_m.z() = 0.005;  // 0.005 + 0.01 ≤ 0.02: still fine
  auto why = t.nesting_violation();
  ASSERT_TRUE(why.has_value());
  EXPECT_NE(why->find("yaw:"), std::string::npos) << *why;
  EXPECT_EQ(why->find("z:"), std::string::npos) << *why;

  t = DockingTolerances::paper();
  t.docking.half_width_m.z() = std::numeric_limits<double>::infinity();
  why = t.nesting_violation();
  ASSERT_TRUE(why.has_value());
  EXPECT_NE(why->find("z: #2 (docking) leaves it unbounded"), std::string::npos) << *why;

  // An x bound on the inner box only is fine: the outer box leaves x free.
  EXPECT_FALSE(box_inclusion_violation(t.alignment, t.alignment).has_value());
}

// With the paper's tolerances, every pose inside #2 is inside #1 (#1 has no x bound, so #2's
// different x target does not matter).
RC_GTEST_PROP(DockingProperty, DockingImpliesAlignment, ()) {
  const DockingTolerances t = DockingTolerances::paper();
  const RelativePose pose = *pose_near(t.docking, 1.5);
  const bool inner = holds(t.docking, pose);
  RC_CLASSIFY(inner, "inside #2");
  if (inner) RC_ASSERT(holds(t.alignment, pose));
}

// The same claim over a fixed-seed sample, so a failure reproduces without RC_PARAMS.
TEST(DockingImplication, FixedSeedSample) {
  const DockingTolerances t = DockingTolerances::paper();
  std::mt19937_64 rng(20261214);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  int inside = 0;
  for (int k = 0; k < 200'000; ++k) {
    RelativePose pose;
    pose.position_m = t.docking.target_position_m + Eigen::Vector3d(u(rng) * 0.005, u(rng) * 0.01, u(rng) * 0.01);
    pose.yaw_rad = t.docking.target_yaw_rad + u(rng) * 0.01;
    if (holds(t.docking, pose)) {
      ++inside;
      ASSERT_TRUE(holds(t.alignment, pose)) << "k = " << k;
    }
  }
  EXPECT_GT(inside, 50'000);
}

RC_GTEST_PROP(DockingProperty, RobustnessSignAgreesWithHolds, (bool docking)) {
  const DockingTolerances t = DockingTolerances::paper();
  const PoseBox& box = docking ? t.docking : t.alignment;
  const RelativePose pose = *pose_near(box, 2.0);
  const double r = robustness(box, pose);
  RC_ASSERT(holds(box, pose) == (r >= 0.0));
  // r = min_k (w_k − |e_k|) / w_k over the bounded axes.
  double expected = std::numeric_limits<double>::infinity();
  for (PoseAxis a : {PoseAxis::kX, PoseAxis::kY, PoseAxis::kZ, PoseAxis::kYaw}) {
    if (box.bounds(a))
      expected = std::min(expected, (box.half_width(a) - std::abs(box.error(a, pose))) / box.half_width(a));
  }
  RC_ASSERT(std::abs(r - expected) < 1e-9);
}

// Predicates built through an accessor agree with the pose-level functions on an 8-entry state.
RC_GTEST_PROP(DockingProperty, PredicateAgreesWithHoldsThroughAccessor, (bool docking)) {
  const DockingTolerances t = DockingTolerances::paper();
  const PoseBox& box = docking ? t.docking : t.alignment;
  const Predicate p = inside_predicate(box, pose_from_state, docking ? "#2" : "#1");
  const RelativePose rel = *pose_near(box, 1.5);
  const StateVector x = state_for(rel, *vector_in(3.0), *in_range(-kPi, kPi));
  const RelativePose seen = pose_from_state(0.0, x);
  RC_ASSERT(p.size() == box.faces().size());
  RC_ASSERT(p.holds(0.0, x) == holds(box, seen));
  RC_ASSERT(p.robustness(0.0, x) == robustness(box, seen));
  for (const Conjunct& c : p.conjuncts()) RC_ASSERT(c.direction == CrossingDirection::kRising);
  // Away from the faces, round-tripping the pose through the state does not change the answer.
  if (std::abs(robustness(box, rel)) > 1e-6) RC_ASSERT(p.holds(0.0, x) == holds(box, rel));
}

// Outside the box, exactly the violated faces' exit predicates hold; inside, none does.
RC_GTEST_PROP(DockingProperty, ExitPredicatesAreExactlyTheViolatedFaces, (bool docking)) {
  const DockingTolerances t = DockingTolerances::paper();
  const PoseBox& box = docking ? t.docking : t.alignment;
  const std::vector<Predicate> exits = exit_predicates(box, pose_from_state, docking ? "#2" : "#1");
  RC_ASSERT(exits.size() == box.faces().size());
  const bool wide = *rc::gen::arbitrary<bool>();
  RelativePose rel = *pose_near(box, wide ? 3.0 : 1.2);
  if (wide) rel.yaw_rad = *in_range(-4.0, 4.0);  // any relative yaw, across the wrap at ±π
  const StateVector x = state_for(rel, *vector_in(3.0), *in_range(-kPi, kPi));
  const RelativePose seen = pose_from_state(0.0, x);
  const auto faces = box.faces();
  for (const BoxFace& f : faces) RC_PRE(box.margin(f, seen) != 0.0);  // off every face
  const auto violated = violated_faces(box, seen);
  RC_CLASSIFY(violated.empty(), "inside");
  RC_ASSERT(violated.empty() == holds(box, seen));
  for (std::size_t k = 0; k < faces.size(); ++k) {
    const bool is_violated = std::find(violated.begin(), violated.end(), faces[k]) != violated.end();
    RC_ASSERT(exits[k].holds(0.0, x) == is_violated);
    RC_ASSERT(exits[k].conjuncts().front().direction == CrossingDirection::kRising);
  }
}

TEST(DockingPredicates, NamesSayWhichFace) {
  const DockingTolerances t = DockingTolerances::paper();
  const Predicate p = inside_predicate(t.alignment, pose_from_state, "#1");
  EXPECT_EQ(p.conjuncts()[0].name, "#1: e_y <= 0.02 m");
  EXPECT_EQ(p.conjuncts()[1].name, "#1: -e_y <= 0.02 m");
  const auto exits = exit_predicates(t.docking, pose_from_state, "#2");
  EXPECT_EQ(exits.back().describe(), "not #2: -e_yaw >= 0.01 rad");
}

TEST(MemoisedPose, ComputesOncePerTimeAndStateAndKeepsAccessorsApart) {
  int calls_a = 0, calls_b = 0;
  auto pose_of = [](double t, ConstStateRef x) {
    RelativePose p;
    p.position_m = Eigen::Vector3d(x[0] + t, x[1], 0.0);
    return p;
  };
  const RelativePoseAccessor a = memoised([&](double t, ConstStateRef x) {
    ++calls_a;
    return pose_of(t, x);
  });
  const RelativePoseAccessor b = memoised([&](double t, ConstStateRef x) {
    ++calls_b;
    RelativePose p = pose_of(t, x);
    p.position_m.z() = 1.0;  // a different function of the same (t, x)
    return p;
  });
  Eigen::VectorXd x(2);
  x << 0.5, -0.25;
  // the same (t, x) again: one call, the same pose
  EXPECT_EQ(a(1.0, x).position_m, Eigen::Vector3d(1.5, -0.25, 0.0));
  EXPECT_EQ(a(1.0, x).position_m, Eigen::Vector3d(1.5, -0.25, 0.0));
  EXPECT_EQ(calls_a, 1);
  // another accessor at the same (t, x) computes its own
  EXPECT_EQ(b(1.0, x).position_m.z(), 1.0);
  EXPECT_EQ(calls_b, 1);
  // a change of one ulp in x or t is a new evaluation
  x[1] = std::nextafter(x[1], 0.0);
  EXPECT_EQ(a(1.0, x).position_m.y(), x[1]);
  EXPECT_EQ(a(std::nextafter(1.0, 2.0), x).position_m.y(), x[1]);
  EXPECT_EQ(calls_a, 3);
  // -0.0 and 0.0 differ in bits: no hit across them, so a non-bitwise-pure accessor stays exact
  x[1] = 0.0;
  (void)a(0.0, x);
  x[1] = -0.0;
  (void)a(0.0, x);
  EXPECT_EQ(calls_a, 5);
  // an accessor that throws leaves no entry behind
  bool fail = true;
  const RelativePoseAccessor flaky = memoised([&](double t, ConstStateRef y) {
    if (fail) throw std::runtime_error("no pose");
    return pose_of(t, y);
  });
  EXPECT_THROW((void)flaky(0.0, x), std::runtime_error);
  fail = false;
  EXPECT_EQ(flaky(0.0, x).position_m.x(), x[0]);
}

}  // namespace
}  // namespace trady
