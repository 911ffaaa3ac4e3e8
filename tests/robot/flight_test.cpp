// Closed-loop flight of a TRADY unit and of the assembled pair on the event-accurate simulator.

#include <gtest/gtest.h>

#include <cmath>

#include "trady/automata/simulator.hpp"
#include "trady/controllers/dynamics_models.hpp"
#include "trady/robot/flight_experiments.hpp"

namespace trady {
namespace {

FlightReference hold(const Eigen::Vector3d& position) {
  return [position](double) {
    FlightTarget t;
    t.position_m = position;
    return t;
  };
}

FlightConditions calm() {
  FlightConditions c;
  c.disturbances = false;
  return c;
}

SimulationResult fly(const FlightLoopConfig& config, double end_time_s) {
  SimulationOptions o;
  o.end_time_s = end_time_s;
  o.relative_tolerance = 1e-6;
  o.absolute_tolerance = 1e-8;
  o.output_period_s = 0.05;
  return Simulator(make_flight_loop(config), o).run();
}

TEST(Flight, UnitHoversAtItsTiltedAttitudeWithItsCFrameLevel) {
  // GIVEN a unit with model error, no disturbances, holding (0, 0, 1) m
  const FlightLoopConfig config = flight_config(FlightBody::kFemaleUnit, calm(), hold({0, 0, 1}));
  // WHEN it flies 15 s
  const SimulationResult r = fly(config, 15.0);
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.message;
  // THEN it holds position, and the airframe leans by the {C} tilt (not level) while hovering
  const Eigen::Vector3d position = r.final_state.head<3>();
  EXPECT_LT((position - Eigen::Vector3d(0, 0, 1)).norm(), 0.01) << position.transpose();
  const UnderActuatedModel model = under_actuated_model(UnitModel::trady_unit());
  const Eigen::Matrix3d body_to_world = attitude(r.final_state).normalized().toRotationMatrix();
  const Eigen::Matrix3d c_to_world = body_to_world * model.rotation_c.transpose();
  EXPECT_LT(std::acos(std::min(1.0, c_to_world(2, 2))), 0.01);  // {C} level within 0.01 rad
  const double lean = std::acos(std::min(1.0, body_to_world(2, 2)));
  const double expected_lean = std::acos(std::min(1.0, model.rotation_c(2, 2)));
  EXPECT_NEAR(lean, expected_lean, 0.01);
  EXPECT_GT(lean, 0.02);  // the tilted unit really leans
  // The hover thrusts stay well inside [0, λ_max].
  EXPECT_LT(r.final_state.tail<4>().maxCoeff(), 0.8 * kTradyMaxThrust_n);
}

TEST(Flight, AssembledPairHoversLevel) {
  const FlightLoopConfig config = flight_config(FlightBody::kAssembled, calm(), hold({0, 0, 1}));
  const SimulationResult r = fly(config, 15.0);
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.message;
  EXPECT_LT((r.final_state.head<3>() - Eigen::Vector3d(0, 0, 1)).norm(), 0.005);
  const double tilt = std::acos(std::min(1.0, attitude(r.final_state).normalized().toRotationMatrix()(2, 2)));
  EXPECT_LT(tilt, 0.01);
  // Total delivered vertical thrust carries the true weight (model error compensated by integrals).
  const Wrench w = delivered_wrench(config, r.final_state.tail<8>());
  EXPECT_NEAR(w.force_n.z(), config.body.mass_kg * config.body.gravity_mps2, 0.05);
}

TEST(Flight, AssembledTracksTheCircleMoreClosely) {
  // The paper: RMSE male 3.5 cm, female 4.1 cm, assembled 0.83 cm (noise and gusts on).
  FlightConditions conditions;
  conditions.seed = 7;
  CircleOptions circle;
  circle.duration_s = 30.0;
  const FlightRunResult female = run_circle(FlightBody::kFemaleUnit, conditions, circle);
  const FlightRunResult male = run_circle(FlightBody::kMaleUnit, conditions, circle);
  const FlightRunResult assembled = run_circle(FlightBody::kAssembled, conditions, circle);
  for (const auto* r : {&female, &male, &assembled}) {
    ASSERT_EQ(r->status, RunStatus::kCompleted) << r->message;
    EXPECT_LT(r->position_rmse_m, 0.15) << to_string(r->body);
  }
  EXPECT_LT(assembled.position_rmse_m, 0.6 * std::min(female.position_rmse_m, male.position_rmse_m));
  RecordProperty("rmse_female_m", std::to_string(female.position_rmse_m));
  RecordProperty("rmse_male_m", std::to_string(male.position_rmse_m));
  RecordProperty("rmse_assembled_m", std::to_string(assembled.position_rmse_m));
}

TEST(Flight, AssembledDeliversSeveralTimesTheUnitsYawTorque) {
  // The paper: unit at most 0.28 N·m, assembled up to about 2.4 N·m (≈ 9×).
  const FlightRunResult unit = run_yaw_step(FlightBody::kFemaleUnit, calm(), 2.0);
  const FlightRunResult assembled = run_yaw_step(FlightBody::kAssembled, calm(), 2.0);
  ASSERT_EQ(unit.status, RunStatus::kCompleted) << unit.message;
  ASSERT_EQ(assembled.status, RunStatus::kCompleted) << assembled.message;
  EXPECT_GT(assembled.max_abs_yaw_torque_nm, 4.0 * unit.max_abs_yaw_torque_nm);
  EXPECT_LE(assembled.max_thrust_n, kTradyMaxThrust_n + 1e-9);
}

TEST(Flight, SameSeedSameFlight) {
  FlightConditions conditions;
  CircleOptions circle;
  circle.duration_s = 5.0;
  circle.settle_s = 1.0;
  const double a = run_circle(FlightBody::kMaleUnit, conditions, circle).position_rmse_m;
  const double b = run_circle(FlightBody::kMaleUnit, conditions, circle).position_rmse_m;
  conditions.seed = 99;
  const double c = run_circle(FlightBody::kMaleUnit, conditions, circle).position_rmse_m;
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(Flight, RejectsAControllerForAnotherRotorCount) {
  FlightLoopConfig config = flight_config(FlightBody::kAssembled, calm(), hold({0, 0, 1}));
  config.rotors = RotorConfiguration::trady_unit();
  try {
    (void)make_flight_loop(config);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("commands 8 rotors but the plant has 4"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace trady
