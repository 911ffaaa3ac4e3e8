// Mass properties: parallel-axis composition, the TRADY unit and the assembled pair.

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <numbers>
#include <vector>

#include "test_support.hpp"
#include "trady/dynamics/assembly.hpp"
#include "trady/dynamics/body_properties.hpp"

namespace trady {
namespace {

using testing::in_range;

// GIVEN 1 kg at (1, 0, 0) m and 3 kg at (−1, 2, 0) m
// THEN by hand: m = 4 kg, c = (−0.5, 1.5, 0) m; offsets d1 = (1.5, −1.5, 0), d2 = (−0.5, 0.5, 0);
// I = Σ m (‖d‖² 1 − d dᵀ): Ixx = 1·2.25 + 3·0.25 = 3, Iyy = 3, Izz = 1·4.5 + 3·0.5 = 6,
// Ixy = −(1·(−2.25) + 3·(−0.25)) = 3.
TEST(BodyProperties, TwoPointMassesMatchTheHandComputation) {
  const BodyProperties body =
      combine(BodyProperties::point_mass(1.0, {1.0, 0.0, 0.0}), BodyProperties::point_mass(3.0, {-1.0, 2.0, 0.0}));
  EXPECT_DOUBLE_EQ(body.mass_kg, 4.0);
  EXPECT_TRUE(body.center_of_mass_m.isApprox(Eigen::Vector3d(-0.5, 1.5, 0.0)));
  Eigen::Matrix3d expected;
  expected << 3.0, 3.0, 0.0, 3.0, 3.0, 0.0, 0.0, 0.0, 6.0;
  EXPECT_LT((body.inertia_kgm2 - expected).norm(), 1e-12) << body.inertia_kgm2;
  // About the origin instead: Ixx = 1·0 + 3·4 = 12, Iyy = 1 + 3 = 4, Izz = 1 + 15 = 16, Ixy = −(3·(−2)) = 6
  Eigen::Matrix3d about_origin;
  about_origin << 12.0, 6.0, 0.0, 6.0, 4.0, 0.0, 0.0, 0.0, 16.0;
  EXPECT_LT((body.inertia_about(Eigen::Vector3d::Zero()) - about_origin).norm(), 1e-12);
}

TEST(BodyProperties, SolidBoxFormula) {
  const BodyProperties box = BodyProperties::solid_box(12.0, {1.0, 2.0, 3.0}, Eigen::Vector3d::Zero());
  EXPECT_TRUE(box.inertia_kgm2.isApprox(Eigen::Vector3d(13.0, 10.0, 5.0).asDiagonal().toDenseMatrix()));
}

RC_GTEST_PROP(BodyProperties, CompositionDoesNotDependOnGroupingAndTransformsRigidly, ()) {
  // GIVEN a few random point masses and boxes
  const int count = *rc::gen::inRange(2, 7);
  std::vector<BodyProperties> parts;
  for (int i = 0; i < count; ++i) {
    parts.push_back(*rc::gen::element(0, 1) == 0
                        ? BodyProperties::point_mass(in_range(0.01, 2.0), testing::vector_in_box(1.0))
                        : BodyProperties::solid_box(in_range(0.01, 2.0), testing::vector_in_box(0.5).cwiseAbs(),
                                                    testing::vector_in_box(1.0)));
  }
  const BodyProperties all = combine(parts);
  // THEN combining the first part with the union of the rest gives the same body
  const BodyProperties rest = combine(std::span<const BodyProperties>(parts).subspan(1));
  const BodyProperties regrouped = combine(parts.front(), rest);
  RC_ASSERT(std::abs(regrouped.mass_kg - all.mass_kg) < 1e-12);
  RC_ASSERT((regrouped.center_of_mass_m - all.center_of_mass_m).norm() < 1e-12);
  RC_ASSERT((regrouped.inertia_kgm2 - all.inertia_kgm2).norm() < 1e-12);
  // AND moving every part by a pose equals moving the union
  const Eigen::Isometry3d pose = Eigen::Translation3d(testing::vector_in_box(1.0)) * testing::rotation();
  std::vector<BodyProperties> moved;
  for (const BodyProperties& part : parts) moved.push_back(part.transformed(pose));
  const BodyProperties moved_union = combine(moved);
  const BodyProperties union_moved = all.transformed(pose);
  RC_ASSERT((moved_union.center_of_mass_m - union_moved.center_of_mass_m).norm() < 1e-12);
  RC_ASSERT((moved_union.inertia_kgm2 - union_moved.inertia_kgm2).norm() < 1e-12);
  validate(all);
}

TEST(BodyProperties, TradyUnitHasThePublishedMassAndACentredCog) {
  const BodyProperties unit = trady_unit_body();
  EXPECT_NEAR(unit.mass_kg, 1.1, 1e-12);
  EXPECT_LT(unit.center_of_mass_m.norm(), 1e-12);
  // The documented, chosen inertia ≈ diag(0.0048, 0.0105, 0.0149) kg m², products of inertia zero.
  EXPECT_NEAR(unit.inertia_kgm2(0, 0), 0.0048, 1e-4);
  EXPECT_NEAR(unit.inertia_kgm2(1, 1), 0.0105, 1e-4);
  EXPECT_NEAR(unit.inertia_kgm2(2, 2), 0.0149, 1e-4);
  EXPECT_LT((unit.inertia_kgm2 - Eigen::Matrix3d(unit.inertia_kgm2.diagonal().asDiagonal())).norm(), 1e-15);
  validate(unit);
  // Main body + mechanism = 0.94 + 0.16 kg
  const auto parts = trady_unit_parts();
  EXPECT_NEAR(parts.back().mass_kg, kTradyMechanismMass_kg, 1e-15);
  double main_body = 0.0;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) main_body += parts[i].mass_kg;
  EXPECT_NEAR(main_body, kTradyMainBodyMass_kg, 1e-12);
}

TEST(Assembly, PairHasTwiceTheMassAndItsCogBetweenTheUnits) {
  // GIVEN two TRADY units docked at the chosen distance
  const UnitModel unit = UnitModel::trady_unit();
  const AssembledModel pair = assemble(unit, unit);
  // THEN m = 2.2 kg and the CoG is halfway: the female at −d/2, the male at +d/2 along x
  EXPECT_NEAR(pair.body.mass_kg, 2.2, 1e-12);
  EXPECT_LT(pair.body.center_of_mass_m.norm(), 1e-15);
  const double half = kTradyDockedDistance_m / 2.0;
  EXPECT_TRUE(pair.female_pose.translation().isApprox(Eigen::Vector3d(-half, 0.0, 0.0)));
  EXPECT_TRUE(pair.male_pose.translation().isApprox(Eigen::Vector3d(half, 0.0, 0.0)));
  // The male is yawed by −π (equation:standby)
  EXPECT_TRUE(pair.male_pose.linear().isApprox(
      Eigen::AngleAxisd(-std::numbers::pi, Eigen::Vector3d::UnitZ()).toRotationMatrix(), 1e-12));
  // AND the inertia is the parallel-axis sum: the yaw by π keeps a diagonal unit inertia unchanged, and
  // each unit adds m (d/2)² to Iyy and Izz.
  const Eigen::Vector3d unit_diagonal = unit.body.inertia_kgm2.diagonal();
  const double shift = 2.0 * 1.1 * half * half;
  const Eigen::Vector3d expected(2.0 * unit_diagonal.x(), 2.0 * unit_diagonal.y() + shift,
                                 2.0 * unit_diagonal.z() + shift);
  EXPECT_LT((pair.body.inertia_kgm2.diagonal() - expected).norm(), 1e-12);
  // AND the rotors: 8 of them, positions about the pair's CoG, the mechanisms' reach meeting at x = 0
  ASSERT_EQ(pair.rotors.size(), 8);
  EXPECT_TRUE(pair.rotors.rotor(0).position_m.isApprox(Eigen::Vector3d(0.12 - half, 0.12, 0.0)));
  EXPECT_TRUE(pair.rotors.rotor(4).position_m.isApprox(Eigen::Vector3d(half - 0.12, -0.12, 0.0)));
  EXPECT_NEAR(2.0 * kTradyMechanismReach_m, kTradyDockedDistance_m, 1e-15);
}

TEST(Assembly, AssembledAllocationHasFullRank) {
  const AssembledModel pair = assemble(UnitModel::trady_unit(), UnitModel::trady_unit());
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(pair.rotors.allocation(CounterTorque::kInclude));
  EXPECT_GT(svd.singularValues()[5], 0.2);  // measured 0.304
}

TEST(Assembly, RejectsBadInput) {
  const UnitModel unit = UnitModel::trady_unit();
  EXPECT_THROW((void)assemble(unit, unit, 0.0), std::invalid_argument);
  UnitModel broken = unit;
  broken.body.mass_kg = -1.0;
  EXPECT_THROW((void)assemble(unit, broken), std::invalid_argument);
  BodyProperties impossible = BodyProperties::point_mass(1.0, Eigen::Vector3d::Zero());
  impossible.inertia_kgm2 = Eigen::Vector3d(1.0, 1.0, 3.0).asDiagonal();
  try {
    validate(impossible);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("triangle inequality"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)BodyProperties::point_mass(0.0, Eigen::Vector3d::Zero()), std::invalid_argument);
  EXPECT_THROW((void)BodyProperties::solid_box(1.0, {-1.0, 1.0, 1.0}, Eigen::Vector3d::Zero()), std::invalid_argument);
}

}  // namespace
}  // namespace trady
