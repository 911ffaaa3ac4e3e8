// Under-actuated unit controller: the steps of one cycle against hand computations, hover with the
// gravity held by the integral term alone, saturation, errors, and closed-loop flight of the
// nonlinear unit model.

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "flight_simulation.hpp"
#include "trady/controllers/attitude.hpp"
#include "trady/controllers/dynamics_models.hpp"
#include "trady/controllers/under_actuated_controller.hpp"

namespace trady {
namespace {

constexpr double kPeriod_s = 0.025;
constexpr double kG = 9.81;

UnderActuatedModel unit_model() { return under_actuated_model(UnitModel::trady_unit()); }

// The state in which {C} is level at the origin with yaw ψ.
EstimatedState level_hover(const UnderActuatedModel& m, double yaw_rad = 0.0) {
  EstimatedState s;
  const Eigen::Matrix3d rotation_wc = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  s.attitude = Eigen::Quaterniond(rotation_wc * m.rotation_c);  // R_WB = R_WC R_C
  return s;
}

TEST(UnderActuatedController, HoverThrustIsTheStaticThrustWhenTheIntegralHoldsGravity) {
  // GIVEN {C} level at the target and the z integral term equal to g (no gravity feed-forward)
  const UnderActuatedModel m = unit_model();
  UnderActuatedController controller(m, {}, kPeriod_s);
  controller.set_position_integral_term(Eigen::Vector3d(0.0, 0.0, kG));
  // WHEN one cycle runs with zero errors
  const UnderActuatedOutput out = controller.update(level_hover(m), {});
  // THEN f_des = m g ẑ, the targets are level, λ_z = λ_s and λ_rot = 0 (equation:lambda_z)
  EXPECT_TRUE(out.desired_force_world_n.isApprox(Eigen::Vector3d(0, 0, m.mass_kg * kG), 1e-12));
  EXPECT_NEAR(out.collective_force_n, m.mass_kg * kG, 1e-12);
  EXPECT_TRUE(out.collective_thrusts_n.isApprox(m.static_thrust_n, 1e-12));
  EXPECT_LT(out.rotational_thrusts_n.norm(), 1e-12);
  EXPECT_TRUE(out.thrusts_n.isApprox(m.static_thrust_n, 1e-12));
  EXPECT_LT(out.target_roll_pitch_yaw_rad.norm(), 1e-15);
  EXPECT_EQ(out.clipped_rotors, 0);
  // and those thrusts hold the unit: Q'_tran λ = (0, 0, mg), Q'_rot λ = 0
  EXPECT_TRUE((m.q_tran_c * out.thrusts_n).isApprox(Eigen::Vector3d(0, 0, m.mass_kg * kG), 1e-12));
}

TEST(UnderActuatedController, WithoutTheIntegralThereIsNoHoverThrust) {
  // Gravity comes from the integral alone: at zero error and zero integral the unit commands ~0.
  const UnderActuatedModel m = unit_model();
  UnderActuatedController controller(m, {}, kPeriod_s);
  const UnderActuatedOutput out = controller.update(level_hover(m), {});
  EXPECT_LT(out.thrusts_n.norm(), 1e-9);
}

TEST(UnderActuatedController, TargetAnglesFollowEquationsThetaAndPhi) {
  // GIVEN a desired acceleration (2, −1, g) in the heading frame of yaw ψ = 0.4
  const UnderActuatedModel m = unit_model();
  UnderActuatedGains gains;
  gains.max_target_tilt_rad = 1.4;
  gains.position.integral_limit.reset();
  UnderActuatedController controller(m, gains, kPeriod_s);
  const double yaw = 0.4;
  const Eigen::Vector3d accel_heading(2.0, -1.0, kG);
  controller.set_position_integral_term(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * accel_heading);
  UnderActuatedTarget target;
  target.yaw_rad = yaw;
  const UnderActuatedOutput out = controller.update(level_hover(m, yaw), target);
  // THEN roll = atan2(−f_y, √(f_x² + f_z²)) and pitch = atan2(f_x, f_z)
  EXPECT_NEAR(out.target_roll_pitch_yaw_rad.x(), std::atan2(1.0, std::hypot(2.0, kG)), 1e-12);
  EXPECT_NEAR(out.target_roll_pitch_yaw_rad.y(), std::atan2(2.0, kG), 1e-12);
  EXPECT_NEAR(out.target_roll_pitch_yaw_rad.z(), yaw, 1e-15);
  // f_z is the projection on the current {C} z axis (level here): m g
  EXPECT_NEAR(out.collective_force_n, m.mass_kg * kG, 1e-12);
  // Together the target roll and pitch point {C}'s z axis along the desired force.
  const Eigen::Matrix3d target_rotation = rotation_from_roll_pitch_yaw(out.target_roll_pitch_yaw_rad);
  EXPECT_TRUE(target_rotation.col(2).isApprox(out.desired_force_world_n.normalized(), 1e-12));
}

TEST(UnderActuatedController, TargetTiltIsClamped) {
  const UnderActuatedModel m = unit_model();
  UnderActuatedController controller(m, {}, kPeriod_s);  // 0.5 rad
  controller.set_position_integral_term(Eigen::Vector3d(2.0, 0.0, 1.0));
  const UnderActuatedOutput out = controller.update(level_hover(m), {});
  EXPECT_DOUBLE_EQ(out.target_roll_pitch_yaw_rad.y(), 0.5);
}

TEST(UnderActuatedController, SaturationIsReported) {
  const UnderActuatedModel m = unit_model();
  UnderActuatedController controller(m, {}, kPeriod_s);
  controller.set_position_integral_term(Eigen::Vector3d(0.0, 0.0, 2.0 * kG));
  UnderActuatedTarget target;
  target.position_m.z() = 5.0;  // far above: λ_z ≈ (2g + kp·5) / g · λ_s ≫ 7 N
  const UnderActuatedOutput out = controller.update(level_hover(m), target);
  EXPECT_EQ(out.clipped_rotors, 4);
  EXPECT_TRUE((out.thrusts_n.array() == m.max_thrust_n).all());
  EXPECT_NEAR(out.max_clip_n, (out.unclipped_thrusts_n.array() - m.max_thrust_n).maxCoeff(), 1e-12);
  EXPECT_NEAR(out.total_clip_n, (out.unclipped_thrusts_n.array() - m.max_thrust_n).sum(), 1e-12);
}

TEST(UnderActuatedController, RejectsBadModelsAndInputs) {
  UnderActuatedModel m = unit_model();
  m.mass_kg = 0.0;
  EXPECT_THROW(UnderActuatedController(m, {}, kPeriod_s), std::invalid_argument);
  m = unit_model();
  m.rotation_c *= 2.0;
  EXPECT_THROW(UnderActuatedController(m, {}, kPeriod_s), std::invalid_argument);
  m = unit_model();
  UnderActuatedGains gains;
  gains.max_target_tilt_rad = 2.0;
  EXPECT_THROW(UnderActuatedController(m, gains, kPeriod_s), std::invalid_argument);
  gains = UnderActuatedGains{};
  gains.position = PidGains::uniform(2, 1, 1, 1);
  EXPECT_THROW(UnderActuatedController(m, gains, kPeriod_s), std::invalid_argument);
  EXPECT_THROW(UnderActuatedController(m, {}, 0.0), std::invalid_argument);
  UnderActuatedController controller(m, {}, kPeriod_s);
  EstimatedState s = level_hover(m);
  s.position_m.x() = std::nan("");
  EXPECT_THROW(controller.update(s, {}), std::invalid_argument);
}

struct FlightResult {
  Eigen::Vector3d final_position_error_m;
  double final_yaw_error_rad;
  double max_tilt_rad;
  int max_clipped;
};

// The nonlinear unit (its true rotors include the counter torque), started at rest with the
// airframe level and the gravity integral already wound up (as after take-off), flown to a target.
FlightResult fly_unit(const Eigen::Vector3d& start_m, const UnderActuatedTarget& target, double seconds,
                      double attitude_period_s) {
  const UnitModel unit = UnitModel::trady_unit();
  const UnderActuatedModel model = under_actuated_model(unit);
  UnderActuatedGains gains;
  gains.attitude_period_s = attitude_period_s;
  UnderActuatedController controller(model, gains, kPeriod_s);
  controller.set_position_integral_term(Eigen::Vector3d(0.0, 0.0, kG));
  test::FlightSimulation sim(make_rigid_body_parameters(unit.body.mass_kg, unit.body.inertia_kgm2),
                             unit.rotors_about_center_of_mass(), make_rigid_body_state(start_m));
  FlightResult result{};
  const int attitude_steps = static_cast<int>(std::lround(kPeriod_s / controller.attitude_period_s()));
  for (int k = 0; k < static_cast<int>(seconds / kPeriod_s); ++k) {
    controller.update_position(sim.estimate(), target);
    for (int j = 0; j < attitude_steps; ++j) {
      const UnderActuatedOutput out = controller.update_attitude(sim.estimate());
      result.max_clipped = std::max(result.max_clipped, out.clipped_rotors);
      sim.advance(out.thrusts_n, controller.attitude_period_s());
    }
    const Eigen::Matrix3d r = sim.estimate().attitude.toRotationMatrix();
    result.max_tilt_rad = std::max(result.max_tilt_rad, std::acos(std::clamp(r(2, 2), -1.0, 1.0)));
  }
  const EstimatedState end = sim.estimate();
  result.final_position_error_m = target.position_m - end.position_m;
  const Eigen::Matrix3d rotation_wc = end.attitude.toRotationMatrix() * model.rotation_c.transpose();
  result.final_yaw_error_rad = wrap_angle(target.yaw_rad - roll_pitch_yaw(rotation_wc).z());
  return result;
}

TEST(UnderActuatedController, FliesTheNonlinearUnitToATargetAt40Hz) {
  // GIVEN the unit 0.3 m off in x and y and 0.2 m low, target yaw 0.3 rad, one 40 Hz loop
  UnderActuatedTarget target;
  target.position_m = Eigen::Vector3d(0.0, 0.0, 1.0);
  target.yaw_rad = 0.3;
  const FlightResult r = fly_unit(Eigen::Vector3d(0.3, -0.3, 0.8), target, 15.0, 0.0);
  // THEN after 15 s it holds the target within 1 cm and 0.01 rad, never tilting past 0.5 rad
  EXPECT_LT(r.final_position_error_m.norm(), 0.01) << r.final_position_error_m.transpose();
  EXPECT_LT(std::abs(r.final_yaw_error_rad), 0.01);
  EXPECT_LT(r.max_tilt_rad, 0.5);
}

TEST(UnderActuatedController, FliesTheNonlinearUnitWithA1kHzAttitudeLoop) {
  UnderActuatedTarget target;
  target.position_m = Eigen::Vector3d(0.5, 0.2, 1.2);
  target.yaw_rad = -0.5;
  const FlightResult r = fly_unit(Eigen::Vector3d(0.0, 0.0, 1.0), target, 15.0, 0.001);
  EXPECT_LT(r.final_position_error_m.norm(), 0.01) << r.final_position_error_m.transpose();
  EXPECT_LT(std::abs(r.final_yaw_error_rad), 0.01);
}

TEST(UnderActuatedController, LevelAttitudeOffsetsTheTargetsAndHoldsThatAttitudeWithoutTorque) {
  // GIVEN a unit hovering on its integral with its {C} held at a tilt (as when docked and the pair is level)
  const UnderActuatedModel m = unit_model();
  const Eigen::Vector2d level(0.01, 0.0475);
  UnderActuatedController controller(m, {}, kPeriod_s);
  controller.set_position_integral_term(Eigen::Vector3d(0.0, 0.0, kG));
  EstimatedState tilted;
  tilted.attitude =
      Eigen::Quaterniond(rotation_from_roll_pitch_yaw(Eigen::Vector3d(level.x(), level.y(), 0.0)) * m.rotation_c);
  UnderActuatedTarget target;
  target.level_roll_pitch_rad = level;
  // WHEN one cycle runs at zero position error
  const UnderActuatedOutput out = controller.update(tilted, target);
  // THEN the targets are that tilt, and the attitude loop asks for no torque there
  EXPECT_NEAR(out.target_roll_pitch_yaw_rad.x(), level.x(), 1e-6);
  EXPECT_NEAR(out.target_roll_pitch_yaw_rad.y(), level.y(), 1e-6);
  EXPECT_LT(out.rotational_thrusts_n.cwiseAbs().maxCoeff(), 1e-4);
  // whereas without the offset the same state is an attitude error the loop pushes against
  UnderActuatedController plain(m, {}, kPeriod_s);
  plain.set_position_integral_term(Eigen::Vector3d(0.0, 0.0, kG));
  EXPECT_GT(plain.update(tilted, {}).rotational_thrusts_n.cwiseAbs().maxCoeff(), 0.1);
  target.level_roll_pitch_rad.x() = std::nan("");
  EXPECT_THROW(controller.update(tilted, target), std::invalid_argument);
}

}  // namespace
}  // namespace trady
