// The docking mechanism's forces: where each term acts, which way it points, how it scales, that the
// whole force is continuous (it enters an ODE right-hand side), and parameter validation.
// Case counts and seeds: RC_PARAMS="max_success=N seed=S".

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "test_support.hpp"
#include "trady/dynamics/docking_mechanism.hpp"

namespace trady {
namespace {

// The properties draw the same cases on every run unless RC_PARAMS says otherwise (RapidCheck reads
// it on the first property, after static initialisation).
struct FixedRapidCheckSeed {
  FixedRapidCheckSeed() { ::setenv("RC_PARAMS", "seed=2718", /*overwrite=*/0); }
};
const FixedRapidCheckSeed fixed_rapidcheck_seed;

using Eigen::Vector3d;
using testing::in_range;

const DockingMechanismParameters kDefaults{};
// The lateral fade band beyond the capture radius with the defaults: min(0.1 r_c, r_d − r_c).
const double kBand = 0.1 * kDefaults.capture_radius_m;

// The male at gap g with lateral offset (y, z).
Vector3d at(double gap, double y = 0.0, double z = 0.0) { return {kDefaults.docked_distance_m + gap, y, z}; }

Vector3d force(const Vector3d& position, const Vector3d& velocity, bool magnet_on = true) {
  return docking_mechanism_force(kDefaults, position, velocity, magnet_on);
}

TEST(DockingMechanism, DefaultsAreValid) { EXPECT_NO_THROW(validate(kDefaults)); }

// GIVEN the probe short of the drogue (g ≥ depth) THEN no force, whatever the lateral offset, the
// velocity or the magnet.
TEST(DockingMechanism, NoForceShortOfTheDrogue) {
  for (const double gap : {kDefaults.drogue_depth_m + 1e-12, 0.031, 0.05, 0.2, 1.0}) {
    for (const double y : {0.0, 0.01, -0.02, 0.1}) {
      for (const bool magnet : {false, true}) {
        EXPECT_EQ(force(at(gap, y, -0.5 * y), Vector3d(-0.3, 0.2, -0.1), magnet), Vector3d::Zero())
            << "gap " << gap << " y " << y << " magnet " << magnet;
      }
    }
  }
}

// GIVEN the probe outside the capture radius plus the fade band THEN no force, even inside the drogue's
// depth or pressed into the seat with the magnet on.
TEST(DockingMechanism, NoForceBeyondTheCaptureRegion) {
  for (const double radius : {kDefaults.capture_radius_m + kBand + 1e-12, 0.03, 0.05, 0.2}) {
    for (const double gap : {0.02, 0.005, 0.0, -0.005}) {
      EXPECT_EQ(force(at(gap, 0.6 * radius, 0.8 * radius), Vector3d(-0.2, 0.1, 0.1)), Vector3d::Zero())
          << "radius " << radius << " gap " << gap;
    }
  }
}

// GIVEN a probe at rest off the axis inside the drogue
// THEN the guidance points straight at the axis, has no axial part, grows strictly as the probe goes
// deeper, and reaches k_g ‖ρ‖ at the seat.
TEST(DockingMechanism, GuidancePointsToTheAxisAndGrowsWithDepth) {
  const Vector3d offset(0.0, 0.012, -0.016);  // ‖ρ‖ = 0.02 m
  double previous = 0.0;
  for (int step = 29; step >= 0; --step) {
    const double gap = 0.001 * step;
    const DockingMechanismForces f =
        docking_mechanism_forces(kDefaults, at(gap, offset.y(), offset.z()), Vector3d::Zero(), /*magnet_on=*/false);
    EXPECT_EQ(f.guidance_n.x(), 0.0);
    EXPECT_NEAR(f.guidance_n.normalized().dot(-offset.normalized()), 1.0, 1e-14) << "gap " << gap;
    EXPECT_GT(f.guidance_n.norm(), previous) << "gap " << gap;
    previous = f.guidance_n.norm();
  }
  EXPECT_NEAR(previous, kDefaults.guidance_stiffness_n_per_m * 0.02, 1e-15);
  // deeper than the seat it stays at full strength
  EXPECT_NEAR(force(at(-0.004, offset.y(), offset.z()), Vector3d::Zero(), false).tail<2>().norm(), previous, 1e-15);
}

// GIVEN a probe on the axis moving sideways at the seat THEN the guidance damps it: −c_g ρ̇.
TEST(DockingMechanism, GuidanceDampsLateralMotion) {
  const Vector3d v(0.0, 0.1, -0.05);
  const DockingMechanismForces f = docking_mechanism_forces(kDefaults, at(0.0), v, false);
  EXPECT_LT((f.guidance_n + kDefaults.guidance_damping_n_s_per_m * v).norm(), 1e-15);
}

// GIVEN a seated probe moving outwards across the capture radius THEN the guidance's share of k_g ρ fades
// monotonically from 1 at r_c to 0 at r_c + band.
TEST(DockingMechanism, GuidanceFadesOverTheBand) {
  double previous = std::numeric_limits<double>::infinity();
  for (int step = 0; step <= 20; ++step) {
    const double radius = kDefaults.capture_radius_m + kBand * step / 20.0;
    const Vector3d f = force(at(0.0, radius), Vector3d::Zero(), false);
    const double share = -f.y() / (kDefaults.guidance_stiffness_n_per_m * radius);  // pull towards the axis
    if (step == 0) {
      EXPECT_NEAR(share, 1.0, 1e-14);
    } else {
      EXPECT_LT(share, previous) << "radius " << radius;
    }
    EXPECT_GE(share, 0.0);
    previous = share;
  }
  EXPECT_NEAR(previous, 0.0, 1e-12);
}

// GIVEN a probe on the axis THEN the magnet pulls along −x only when switched on: F_m at and beyond the
// seat, F_m (1 − g/range)² in range, nothing beyond its range.
TEST(DockingMechanism, MagnetPullsOnlyWhenOnAndInRange) {
  const auto magnet = [](double gap, bool on) {
    return docking_mechanism_forces(kDefaults, at(gap), Vector3d::Zero(), on).magnet_n;
  };
  const double f_m = kDefaults.magnet_force_n;
  const double range = kDefaults.magnet_range_m;
  for (const double gap : {-0.01, -0.001, 0.0, 0.003, 0.0099, 0.01, 0.02}) {
    EXPECT_EQ(magnet(gap, false), Vector3d::Zero()) << "gap " << gap;
    const Vector3d on = magnet(gap, true);
    EXPECT_EQ(on.tail<2>(), Eigen::Vector2d::Zero());
    const double g = docking_gap(kDefaults, at(gap));  // gap as represented after the round trip through x
    const double weight = g <= 0.0 ? 1.0 : g >= range ? 0.0 : (1.0 - g / range) * (1.0 - g / range);
    EXPECT_NEAR(on.x(), -f_m * weight, 1e-15) << "gap " << gap;
  }
  EXPECT_NEAR(magnet(range / 2.0, true).x(), -f_m / 4.0, 1e-12);
  // out of the capture region the magnet does not hold the probe
  EXPECT_EQ(docking_mechanism_forces(kDefaults, at(0.0, 0.04), Vector3d::Zero(), true).magnet_n, Vector3d::Zero());
}

// GIVEN a probe on the axis THEN the seat pushes back along +x only when pressed in (g < 0), with the
// stiffness k_s, extra damping when moving inwards, and never pulls (clamped at 0 when moving out fast).
TEST(DockingMechanism, SeatPushesBackOnlyWhenPressedIn) {
  const auto seat = [](double gap, double rate) {
    return docking_mechanism_forces(kDefaults, at(gap), Vector3d(rate, 0.0, 0.0), false).seat_n;
  };
  for (const double gap : {0.0, 0.001, 0.02, 0.5}) {
    EXPECT_EQ(seat(gap, -0.2), Vector3d::Zero()) << "gap " << gap;
  }
  EXPECT_NEAR(seat(-0.005, 0.0).x(), kDefaults.seat_stiffness_n_per_m * 0.005, 1e-12);
  EXPECT_EQ(seat(-0.005, 0.0).tail<2>(), Eigen::Vector2d::Zero());
  EXPECT_NEAR(seat(-0.005, -0.1).x(), 400.0 * 0.005 + 15.0 * 0.1, 1e-12);          // past the damping ramp (1 mm)
  EXPECT_NEAR(seat(-0.0005, -0.1).x(), 400.0 * 0.0005 + 0.5 * 15.0 * 0.1, 1e-12);  // half-way up the ramp
  EXPECT_EQ(seat(-0.005, 1.0).x(), 0.0);                                           // 2 N − 15 N: clamped, no pull
  for (double rate = -1.0; rate <= 1.0; rate += 0.05) {
    EXPECT_GE(seat(-0.003, rate).x(), 0.0) << "rate " << rate;
  }
}

// GIVEN the magnet on and the probe at rest on the axis THEN it settles where the seat balances the
// magnet: δ = F_m / k_s = 7.5 mm (the header's figure).
TEST(DockingMechanism, MagnetAndSeatBalanceAtTheDocumentedDepth) {
  const double depth = kDefaults.magnet_force_n / kDefaults.seat_stiffness_n_per_m;
  EXPECT_NEAR(depth, 0.0075, 1e-15);
  EXPECT_LT(force(at(-depth), Vector3d::Zero()).norm(), 1e-12);
  EXPECT_LT(force(at(-depth + 1e-4), Vector3d::Zero()).x(), 0.0);  // not deep enough: pulled in
  EXPECT_GT(force(at(-depth - 1e-4), Vector3d::Zero()).x(), 0.0);  // too deep: pushed out
}

// GIVEN each place where a term switches on or off (cone mouth, seat, magnet range, damping ramp,
// capture radius and band edge) THEN crossing it changes the force by no more than a Lipschitz bound
// allows: no jumps. The state elsewhere is chosen so that every term is active near the edge.
TEST(DockingMechanism, ForceIsContinuousAtEveryEdge) {
  const double h = 1e-9;
  const double lipschitz = 1e4;  // [N/m], see ForceIsLipschitzNearTheSeat
  const Vector3d v(-0.1, 0.05, -0.08);
  struct Edge {
    const char* name;
    Vector3d point;
    Vector3d direction;
  };
  const double r_c = kDefaults.capture_radius_m;
  const std::vector<Edge> edges = {
      {"cone mouth g = depth", at(kDefaults.drogue_depth_m, 0.01, 0.01), Vector3d::UnitX()},
      {"magnet range", at(kDefaults.magnet_range_m, 0.01, 0.01), Vector3d::UnitX()},
      {"seat g = 0", at(0.0, 0.01, 0.01), Vector3d::UnitX()},
      {"seat damping ramp", at(-kDefaults.seat_damping_depth_m, 0.01, 0.01), Vector3d::UnitX()},
      {"capture radius", at(-0.002, r_c), Vector3d::UnitY()},
      {"capture band edge", at(-0.002, 0.0, r_c + kBand), Vector3d::UnitZ()},
  };
  for (const Edge& edge : edges) {
    const Vector3d below = force(edge.point - h * edge.direction, v);
    const Vector3d above = force(edge.point + h * edge.direction, v);
    EXPECT_LE((above - below).norm(), lipschitz * 2.0 * h)
        << edge.name << ": " << below.transpose() << " vs " << above.transpose();
  }
  // The seat at first contact while moving in (ġ = −0.1 m/s): a plain penalty with damping would jump
  // by c_s · 0.1 = 1.5 N here; the ramp keeps it continuous.
  EXPECT_LT(force(at(-h), v, false).x() - force(at(h), v, false).x(), lipschitz * 2.0 * h);
}

// GIVEN random nearby states around the seat (g in [−1.5, 5] cm, ‖ρ‖ ≤ 5 cm, velocity components ≤ 0.11 m/s)
// THEN ‖F(x + Δx, v + Δv) − F(x, v)‖ ≤ L_x ‖Δx‖ + L_v ‖Δv‖ with L_x = 1e4 N/m and L_v = c_s + c_g. The
// steepest slopes, all bounded: the seat's lateral fade (k_s δ + c_s |ġ|) · 1.5 / band ≈ 4.6e3, the magnet's
// F_m · 1.5 / band = 1.8e3, the seat damping ramp k_s + c_s |ġ| / 1 mm ≈ 2.1e3, the guidance fade ≈ 1e3.
RC_GTEST_PROP(DockingMechanism, ForceIsLipschitzNearTheSeat, ()) {
  const Vector3d x = at(in_range(-0.015, 0.05), in_range(-0.035, 0.035), in_range(-0.035, 0.035));
  const Vector3d v = testing::vector_in_box(0.11);
  const Vector3d dx = testing::vector_in_box(1e-4);
  const Vector3d dv = testing::vector_in_box(1e-3);
  const bool magnet = *rc::gen::arbitrary<bool>();
  const Vector3d change =
      docking_mechanism_force(kDefaults, x + dx, v + dv, magnet) - docking_mechanism_force(kDefaults, x, v, magnet);
  const double bound =
      1e4 * dx.norm() + (kDefaults.seat_damping_n_s_per_m + kDefaults.guidance_damping_n_s_per_m) * dv.norm() + 1e-15;
  RC_ASSERT(change.norm() <= bound);
}

TEST(DockingMechanism, PredicatesDescribeTheCaptureRegion) {
  EXPECT_FALSE(probe_in_drogue(kDefaults, at(0.0301)));
  EXPECT_TRUE(probe_in_drogue(kDefaults, at(0.029, 0.02)));
  EXPECT_FALSE(probe_in_drogue(kDefaults, at(0.01, 0.026)));
  EXPECT_TRUE(probe_in_drogue(kDefaults, at(-0.005)));
  EXPECT_FALSE(probe_seated(kDefaults, at(0.001)));
  EXPECT_TRUE(probe_seated(kDefaults, at(0.0, 0.0, 0.025)));
  EXPECT_TRUE(probe_seated(kDefaults, at(-0.007)));
  EXPECT_FALSE(probe_seated(kDefaults, at(-0.007, 0.03)));
  EXPECT_NEAR(docking_gap(kDefaults, at(0.012)), 0.012, 1e-15);
}

// The message must name the field so that a scenario author knows what to fix.
void expect_rejected(const DockingMechanismParameters& p, const std::string& field) {
  try {
    validate(p);
    ADD_FAILURE() << "validate() accepted a bad " << field;
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find(field), std::string::npos) << error.what();
  }
}

TEST(DockingMechanism, ValidateRejectsNonPositiveValuesNamingTheField) {
  const std::vector<std::pair<double DockingMechanismParameters::*, std::string>> fields = {
      {&DockingMechanismParameters::docked_distance_m, "docked_distance_m"},
      {&DockingMechanismParameters::drogue_radius_m, "drogue_radius_m"},
      {&DockingMechanismParameters::capture_radius_m, "capture_radius_m"},
      {&DockingMechanismParameters::drogue_depth_m, "drogue_depth_m"},
      {&DockingMechanismParameters::guidance_stiffness_n_per_m, "guidance_stiffness_n_per_m"},
      {&DockingMechanismParameters::guidance_damping_n_s_per_m, "guidance_damping_n_s_per_m"},
      {&DockingMechanismParameters::magnet_force_n, "magnet_force_n"},
      {&DockingMechanismParameters::magnet_range_m, "magnet_range_m"},
      {&DockingMechanismParameters::seat_stiffness_n_per_m, "seat_stiffness_n_per_m"},
      {&DockingMechanismParameters::seat_damping_n_s_per_m, "seat_damping_n_s_per_m"},
      {&DockingMechanismParameters::seat_damping_depth_m, "seat_damping_depth_m"},
  };
  for (const auto& [member, name] : fields) {
    for (const double bad :
         {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
      DockingMechanismParameters p;
      p.*member = bad;
      expect_rejected(p, name);
    }
  }
}

TEST(DockingMechanism, ValidateRejectsACaptureRadiusNotInsideTheDrogue) {
  DockingMechanismParameters p;
  p.capture_radius_m = p.drogue_radius_m;
  expect_rejected(p, "capture_radius_m");
  p.capture_radius_m = 0.06;
  expect_rejected(p, "drogue_radius_m");
  p.capture_radius_m = 0.049;  // still inside: the fade band shrinks to the remaining 1 mm
  EXPECT_NO_THROW(validate(p));
  EXPECT_EQ(docking_mechanism_force(p, {p.docked_distance_m, 0.0501, 0.0}, Vector3d(0.0, 0.3, 0.0), true),
            Vector3d::Zero());
}

}  // namespace
}  // namespace trady
