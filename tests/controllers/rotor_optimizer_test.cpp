// The rotor-configuration problem (equation:prob_state): evaluation of the published angles against
// hand computations, argument checks, and the ISRES run (constraints met, no worse than the paper's
// design, deterministic for a seed).

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>

#include "trady/controllers/rotor_optimizer.hpp"

namespace trady {
namespace {

constexpr double kG = 9.81;

std::string message_of_invalid(const RotorDesignProblem& problem) {
  try {
    (void)evaluate_rotor_design(problem, published_rotor_angles());
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no exception";
}

TEST(PublishedRotorAngles, AreTableOpResult) {
  const RotorAngles a = published_rotor_angles();
  EXPECT_EQ(a[0], Eigen::Vector2d(0.45, 0.73));
  EXPECT_EQ(a[1], Eigen::Vector2d(0.52, -2.1));
  EXPECT_EQ(a[2], Eigen::Vector2d(0.52, 2.1));
  EXPECT_EQ(a[3], Eigen::Vector2d(0.45, -0.73));
}

TEST(EvaluateRotorDesign, StaticThrustAndHoverDirectionOfThePublishedAnglesByHand) {
  // GIVEN the published angles: Σ u_i = 2 u(0.45, 0.73) + 2 u(0.52, 2.1) with the y-parts cancelling.
  const RotorDesignEvaluation e = evaluate_rotor_design(RotorDesignProblem{}, published_rotor_angles());
  const double sum_x = 2.0 * std::sin(0.45) * std::cos(0.73) + 2.0 * std::sin(0.52) * std::cos(2.1);
  const double sum_z = 2.0 * std::cos(0.45) + 2.0 * std::cos(0.52);
  // THEN λ_s = m g / ‖Σ u‖ (∗3 by construction) and F_z leans towards +x by atan(Σx / Σz).
  EXPECT_NEAR(e.static_thrust_n, 1.1 * kG / std::hypot(sum_x, sum_z), 1e-12);
  EXPECT_NEAR(e.hover_force_residual_n, 0.0, 1e-12);
  EXPECT_NEAR(e.hover_tilt_about_y_rad, std::atan2(sum_x, sum_z), 1e-12);
  EXPECT_NEAR(e.hover_tilt_about_y_rad, 0.0414, 5e-4);
  // ∗5 asks for atan(1/9.81) ≈ 0.1015 rad: the published design misses it by about 0.06 rad.
  EXPECT_NEAR(e.desired_tilt_about_y_rad, std::atan(1.0 / kG), 1e-15);
  EXPECT_NEAR(e.hover_direction_error_rad, e.desired_tilt_about_y_rad - e.hover_tilt_about_y_rad, 1e-12);
  // The design is mirror-symmetric about the x–z plane (β_4 = −β_1, β_3 = −β_2, spins flip): no
  // roll or yaw torque remains in ∗4, only pitch.
  EXPECT_NEAR(e.hover_torque_residual_nm.x(), 0.0, 1e-12);
  EXPECT_NEAR(e.hover_torque_residual_nm.z(), 0.0, 1e-12);
  EXPECT_GT(std::abs(e.hover_torque_residual_nm.y()), 0.01);
  EXPECT_FALSE(e.feasible());
}

TEST(EvaluateRotorDesign, GuaranteedValuesOfThePublishedAnglesAreCloseToThePaper) {
  // Our convention and assembled geometry (documented in the header) do not reproduce the paper's
  // rounded numbers exactly; these bounds record how close they come (docs/results.md).
  const RotorDesignEvaluation e = evaluate_rotor_design(RotorDesignProblem{}, published_rotor_angles());
  EXPECT_NEAR(e.unit_force_n, PublishedGuaranteedWrenches::kUnitForce_n, 0.3);
  EXPECT_NEAR(e.unit_force_about_hover_force_n, PublishedGuaranteedWrenches::kUnitForce_n, 0.1);
  EXPECT_NEAR(e.unit_torque_nm, PublishedGuaranteedWrenches::kUnitTorque_nm, 0.2);
  EXPECT_NEAR(e.assembled_force_n, PublishedGuaranteedWrenches::kAssembledForce_n, 0.7);
  EXPECT_NEAR(e.assembled_torque_nm, PublishedGuaranteedWrenches::kAssembledTorque_nm, 0.3);
  // The docked pair is stronger than one unit in every sense (the paper: "more than twice").
  EXPECT_GT(e.assembled_force_n, 2.0 * e.unit_force_n);
  EXPECT_GT(e.assembled_torque_nm, 2.0 * e.unit_torque_nm);
  EXPECT_DOUBLE_EQ(e.score, e.assembled_force_n + e.assembled_torque_with_counter_torque_nm);
}

TEST(EvaluateRotorDesign, WeightsAndCounterTorqueChoiceEnterTheScore) {
  RotorDesignProblem problem;
  problem.force_weight_per_n = 0.5;
  problem.torque_weight_per_nm = 2.0;
  problem.counter_torque = CounterTorque::kOmit;
  const RotorDesignEvaluation e = evaluate_rotor_design(problem, published_rotor_angles());
  EXPECT_DOUBLE_EQ(e.score, 0.5 * e.assembled_force_n + 2.0 * e.assembled_torque_nm);
}

TEST(EvaluateRotorDesign, NegativeAccelerationTargetsTheOtherSide) {
  RotorDesignProblem problem;
  problem.desired_acceleration_mps2 = -1.0;
  const RotorDesignEvaluation e = evaluate_rotor_design(problem, published_rotor_angles());
  EXPECT_NEAR(e.desired_hover_direction.x(), -std::sin(std::atan(1.0 / kG)), 1e-15);
  EXPECT_NEAR(e.hover_direction_error_rad, e.hover_tilt_about_y_rad - e.desired_tilt_about_y_rad, 1e-12);
}

TEST(EvaluateRotorDesign, AssembledBodyReusesTheUnitDirectionsWithTheMaleTurned) {
  // equation:constraint_1: in the assembled {CoG} frame the male's u_{i+4} is the female's u_i turned
  // by π about z.
  const RotorDesignProblem problem;
  const UnitModel unit = rotor_design_unit(problem, published_rotor_angles());
  const AssembledModel pair = assemble(unit, unit, problem.docked_distance_m);
  const Eigen::Matrix3d half_turn = Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR((pair.rotors.rotor(i).direction - unit.rotors.rotor(i).direction).norm(), 0.0, 1e-12);
    EXPECT_NEAR((pair.rotors.rotor(i + 4).direction - half_turn * unit.rotors.rotor(i).direction).norm(), 0.0, 1e-12);
  }
}

TEST(RotorDesignProblem, RejectsOutOfRangeFieldsNamingThem) {
  RotorDesignProblem p;
  p.spins[2] = 0;
  EXPECT_NE(message_of_invalid(p).find("spins[2]"), std::string::npos);
  p = {};
  p.max_thrust_n = 0.0;
  EXPECT_NE(message_of_invalid(p).find("max_thrust_n"), std::string::npos);
  p = {};
  p.docked_distance_m = -0.4;
  EXPECT_NE(message_of_invalid(p).find("docked_distance_m"), std::string::npos);
  p = {};
  p.force_weight_per_n = -1.0;
  EXPECT_NE(message_of_invalid(p).find("w1"), std::string::npos);
  p = {};
  p.force_weight_per_n = 0.0;
  p.torque_weight_per_nm = 0.0;
  EXPECT_NE(message_of_invalid(p).find("at least one"), std::string::npos);
  p = {};
  p.hover_torque_tolerance_nm = -1e-3;
  EXPECT_NE(message_of_invalid(p).find("hover_torque_tolerance_nm"), std::string::npos);
  p = {};
  p.unit_body.mass_kg = -1.0;
  EXPECT_THROW((void)evaluate_rotor_design(p, published_rotor_angles()), std::invalid_argument);
}

TEST(EvaluateRotorDesign, RejectsNonFiniteAnglesAndRotorsWithoutLift) {
  RotorAngles angles = published_rotor_angles();
  angles[1](0) = NAN;
  EXPECT_THROW((void)evaluate_rotor_design(RotorDesignProblem{}, angles), std::invalid_argument);
  const Eigen::Vector2d sideways(std::numbers::pi / 2.0, 0.0);
  EXPECT_THROW((void)evaluate_rotor_design(RotorDesignProblem{}, {sideways, sideways, sideways, sideways}),
               std::invalid_argument);
}

TEST(OptimizeRotorDesign, RejectsBadOptions) {
  RotorOptimizerOptions o;
  o.max_evaluations = 0;
  EXPECT_THROW((void)optimize_rotor_design(RotorDesignProblem{}, o), std::invalid_argument);
  o = {};
  o.population = -1;
  EXPECT_THROW((void)optimize_rotor_design(RotorDesignProblem{}, o), std::invalid_argument);
  o = {};
  o.initial_angles_rad[0](0) = 2.0;  // α beyond π/2
  EXPECT_THROW((void)optimize_rotor_design(RotorDesignProblem{}, o), std::invalid_argument);
}

// Measured (docs/results.md): with seed 1, 50 000 evaluations reach a feasible design with S ≈ 13.3
// (seeds 1–8: 12.5–13.3), against S ≈ 9.4 for the published angles, which violate ∗4 and ∗5 by our
// reading. The assertion keeps no margin below the published S, since every seed we tried beat it by
// more than 3.
TEST(OptimizeRotorDesign, SatisfiesTheConstraintsAndBeatsThePublishedDesign) {
  const RotorDesignProblem problem;
  RotorOptimizerOptions options;
  options.seed = 1;
  options.max_evaluations = 50000;
  const RotorOptimizationResult r = optimize_rotor_design(problem, options);
  const RotorDesignEvaluation published = evaluate_rotor_design(problem, published_rotor_angles());

  ASSERT_TRUE(r.found_feasible) << "violation " << r.best.constraint_violation;
  EXPECT_EQ(r.evaluations, 50000);
  EXPECT_EQ(r.nlopt_status, "MAXEVAL_REACHED");
  const RotorDesignEvaluation& b = r.best;
  EXPECT_GT(b.unit_force_n, 0.0);                                                                  // ∗1
  EXPECT_GT(b.assembled_force_n, 0.0);                                                             // ∗1
  EXPECT_GT(b.unit_torque_with_counter_torque_nm, 0.0);                                            // ∗2
  EXPECT_GT(b.assembled_torque_with_counter_torque_nm, 0.0);                                       // ∗2
  EXPECT_NEAR(b.hover_force_residual_n, 0.0, 1e-9);                                                // ∗3
  EXPECT_LE(b.hover_torque_residual_nm.cwiseAbs().maxCoeff(), problem.hover_torque_tolerance_nm);  // ∗4
  EXPECT_LE(b.hover_direction_error_rad, 2.0 * problem.hover_direction_tolerance);                 // ∗5
  for (const Eigen::Vector2d& a : b.angles_rad) {
    EXPECT_GE(a(0), 0.0);
    EXPECT_LE(a(0), std::numbers::pi / 2.0);
    EXPECT_LE(std::abs(a(1)), std::numbers::pi);
  }
  EXPECT_GE(b.score, published.score);
  // The reported evaluation is the one evaluate_rotor_design() gives for the reported angles.
  EXPECT_DOUBLE_EQ(evaluate_rotor_design(problem, b.angles_rad).score, b.score);
}

TEST(OptimizeRotorDesign, IsDeterministicForASeed) {
  RotorOptimizerOptions options;
  options.seed = 7;
  options.max_evaluations = 3000;
  options.population = 60;
  const RotorOptimizationResult first = optimize_rotor_design(RotorDesignProblem{}, options);
  const RotorOptimizationResult second = optimize_rotor_design(RotorDesignProblem{}, options);
  EXPECT_EQ(first.best.score, second.best.score);
  EXPECT_EQ(first.best.constraint_violation, second.best.constraint_violation);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(first.best.angles_rad[i], second.best.angles_rad[i]);
  options.seed = 8;
  const RotorOptimizationResult other = optimize_rotor_design(RotorDesignProblem{}, options);
  EXPECT_NE(other.best.angles_rad[0], first.best.angles_rad[0]);
}

}  // namespace
}  // namespace trady
