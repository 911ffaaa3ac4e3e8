// Scenario files: the embedded default, the YAML round trip, error locations and messages, partial
// scenarios, the example files, and MissionConfig::validate().

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "shipped_scenarios.hpp"
#include "trady/automata/text_format.hpp"
#include "trady/scenarios/scenario.hpp"

namespace trady {
namespace {

using test::kScenarioDir;
using test::same_bits;
using test::shipped_scenarios;

// ---- field-by-field comparison ----

/// Collects the fields in which two configurations differ. Numbers are equal when their bits are
/// (so 0 and −0 differ, and equal infinities match).
class Comparison {
 public:
  void number(const std::string& name, double a, double b) {
    if (std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b)) return;
    std::ostringstream s;
    s.precision(17);
    s << name << ": " << a << " vs " << b;
    differences_.push_back(s.str());
  }
  void flag(const std::string& name, bool a, bool b) {
    if (a != b) differences_.push_back(name + ": " + (a ? "true" : "false") + " vs " + (b ? "true" : "false"));
  }
  void whole(const std::string& name, long long a, long long b) {
    if (a != b) differences_.push_back(name + ": " + std::to_string(a) + " vs " + std::to_string(b));
  }
  void text(const std::string& name, const std::string& a, const std::string& b) {
    if (a != b) differences_.push_back(name + ": '" + a + "' vs '" + b + "'");
  }
  void vector(const std::string& name, const Eigen::Ref<const Eigen::MatrixXd>& a,
              const Eigen::Ref<const Eigen::MatrixXd>& b) {
    if (a.rows() != b.rows() || a.cols() != b.cols()) {
      differences_.push_back(name + ": sizes differ");
      return;
    }
    for (Eigen::Index i = 0; i < a.rows(); ++i) {
      for (Eigen::Index j = 0; j < a.cols(); ++j) {
        number(name + "(" + std::to_string(i) + "," + std::to_string(j) + ")", a(i, j), b(i, j));
      }
    }
  }
  void optional_vector(const std::string& name, const std::optional<Eigen::VectorXd>& a,
                       const std::optional<Eigen::VectorXd>& b) {
    if (a.has_value() != b.has_value()) {
      differences_.push_back(name + ": set vs unset");
    } else if (a) {
      vector(name, *a, *b);
    }
  }
  void pid(const std::string& name, const PidGains& a, const PidGains& b) {
    vector(name + ".kp", a.kp, b.kp);
    vector(name + ".ki", a.ki, b.ki);
    vector(name + ".kd", a.kd, b.kd);
    optional_vector(name + ".integral_limit", a.integral_limit, b.integral_limit);
    optional_vector(name + ".output_limit", a.output_limit, b.output_limit);
  }
  void box(const std::string& name, const PoseBox& a, const PoseBox& b) {
    vector(name + ".target_position_m", a.target_position_m, b.target_position_m);
    number(name + ".target_yaw_rad", a.target_yaw_rad, b.target_yaw_rad);
    vector(name + ".half_width_m", a.half_width_m, b.half_width_m);
    number(name + ".yaw_half_width_rad", a.yaw_half_width_rad, b.yaw_half_width_rad);
  }
  void unit(const std::string& name, const UnitConfig& a, const UnitConfig& b) {
    number(name + ".mass_kg", a.model.body.mass_kg, b.model.body.mass_kg);
    vector(name + ".center_of_mass_m", a.model.body.center_of_mass_m, b.model.body.center_of_mass_m);
    vector(name + ".inertia_kgm2", a.model.body.inertia_kgm2, b.model.body.inertia_kgm2);
    const RotorConfiguration& ra = a.model.rotors;
    const RotorConfiguration& rb = b.model.rotors;
    whole(name + ".rotors.size", ra.size(), rb.size());
    for (int i = 0; i < std::min(ra.size(), rb.size()); ++i) {
      const std::string r = name + ".rotors[" + std::to_string(i) + "]";
      vector(r + ".position_m", ra.rotor(i).position_m, rb.rotor(i).position_m);
      vector(r + ".direction", ra.rotor(i).direction, rb.rotor(i).direction);
      whole(r + ".spin", ra.rotor(i).spin, rb.rotor(i).spin);
    }
    number(name + ".rotors.counter_torque_m", ra.counter_torque_coefficient_m(), rb.counter_torque_coefficient_m());
    number(name + ".rotors.max_thrust_n", ra.max_thrust_n(), rb.max_thrust_n());
    number(name + ".mass_scale", a.mass_scale, b.mass_scale);
    number(name + ".inertia_scale", a.inertia_scale, b.inertia_scale);
    vector(name + ".efficiency", a.efficiency, b.efficiency);
    vector(name + ".position_bias_m", a.position_bias_m, b.position_bias_m);
    vector(name + ".start_position_m", a.start_position_m, b.start_position_m);
    number(name + ".start_yaw_rad", a.start_yaw_rad, b.start_yaw_rad);
  }

  void config(const MissionConfig& a, const MissionConfig& b) {
    text("name", a.name, b.name);
    flag("seed", a.seed == b.seed, true);
    flag("semantics", a.semantics == b.semantics, true);
    flag("solver.method", a.integrator == b.integrator, true);
    whole("inputs.size", static_cast<long long>(a.inputs.size()), static_cast<long long>(b.inputs.size()));
    for (std::size_t i = 0; i < std::min(a.inputs.size(), b.inputs.size()); ++i) {
      const std::string k = "inputs[" + std::to_string(i) + "]";
      number(k + ".time_s", a.inputs[i].time_s, b.inputs[i].time_s);
      flag(k + ".command", a.inputs[i].command == b.inputs[i].command, true);
      const bool counted =
          a.inputs[i].command == MissionCommand::kSensorDropout || a.inputs[i].command == MissionCommand::kPush;
      if (counted) whole(k + ".ticks", a.inputs[i].ticks, b.inputs[i].ticks);
      if (a.inputs[i].command == MissionCommand::kPush) {
        flag(k + ".unit", a.inputs[i].on_male, b.inputs[i].on_male);
        vector(k + ".force_n", a.inputs[i].force_n, b.inputs[i].force_n);
      }
    }
    number("end_time_s", a.end_time_s, b.end_time_s);
    number("terminal_dwell_s", a.terminal_dwell_s, b.terminal_dwell_s);
    number("output_period_s", a.output_period_s, b.output_period_s);
    number("solver.relative_tolerance", a.relative_tolerance, b.relative_tolerance);
    number("solver.absolute_tolerance", a.absolute_tolerance, b.absolute_tolerance);
    unit("units.female", a.female, b.female);
    unit("units.male", a.male, b.male);
    number("motors.time_constant_s", a.motor_time_constant_s, b.motor_time_constant_s);
    number("motors.max_thrust_n", a.max_thrust_n, b.max_thrust_n);

    const ControllerConfig& ka = a.controllers;
    const ControllerConfig& kb = b.controllers;
    number("controllers.control_period_s", ka.control_period_s, kb.control_period_s);
    number("controllers.position_period_s", ka.position_period_s, kb.position_period_s);
    pid("controllers.unit.position", ka.unit.position, kb.unit.position);
    vector("controllers.unit.attitude.angle", ka.unit.attitude.angle, kb.unit.attitude.angle);
    vector("controllers.unit.attitude.rate", ka.unit.attitude.rate, kb.unit.attitude.rate);
    vector("controllers.unit.attitude.integral", ka.unit.attitude.integral, kb.unit.attitude.integral);
    number("controllers.unit.attitude.input", ka.unit.attitude.input, kb.unit.attitude.input);
    vector("controllers.unit.attitude.force", ka.unit.attitude.force, kb.unit.attitude.force);
    number("controllers.unit.max_target_tilt_rad", ka.unit.max_target_tilt_rad, kb.unit.max_target_tilt_rad);
    vector("controllers.unit.attitude_integral_limit_rad_s", ka.unit.attitude_integral_limit_rad_s,
           kb.unit.attitude_integral_limit_rad_s);
    number("(unit.riccati.tolerance)", ka.unit.riccati.tolerance, kb.unit.riccati.tolerance);
    whole("(unit.riccati.max_newton_iterations)", ka.unit.riccati.max_newton_iterations,
          kb.unit.riccati.max_newton_iterations);
    number("(unit.riccati.imaginary_axis_tolerance)", ka.unit.riccati.imaginary_axis_tolerance,
           kb.unit.riccati.imaginary_axis_tolerance);
    number("(unit.attitude_period_s)", ka.unit.attitude_period_s, kb.unit.attitude_period_s);
    pid("controllers.assembled.position", ka.assembled.position, kb.assembled.position);
    pid("controllers.assembled.attitude", ka.assembled.attitude, kb.assembled.attitude);
    number("controllers.assembled.pseudo_inverse_tolerance", ka.assembled.pseudo_inverse_tolerance,
           kb.assembled.pseudo_inverse_tolerance);
    flag("(assembled.scaling)", ka.assembled.scaling == kb.assembled.scaling, true);
    flag("controllers.transition.enabled", ka.transition.enabled, kb.transition.enabled);
    number("controllers.transition.rate_per_cycle", ka.transition.rate_per_cycle, kb.transition.rate_per_cycle);
    number("controllers.transition.cycle_s", ka.transition_cycle_s, kb.transition_cycle_s);
    number("controllers.transition.settle_weight", ka.transition_settle_weight, kb.transition_settle_weight);
    flag("controllers.unit.z_allocation", ka.unit.z_allocation == kb.unit.z_allocation, true);
    flag("controllers.carry_over.rule", ka.carry_over.rule == kb.carry_over.rule, true);
    flag("controllers.carry_over.position", ka.carry_over.position, kb.carry_over.position);
    flag("controllers.carry_over.attitude", ka.carry_over.attitude, kb.carry_over.attitude);

    const DisturbanceConfig& da = a.disturbances;
    const DisturbanceConfig& db = b.disturbances;
    flag("disturbances.gust.enabled", da.gust.enabled, db.gust.enabled);
    number("disturbances.gust.scale", da.gust.scale, db.gust.scale);
    vector("disturbances.gust.mean_n", da.gust.mean_n, db.gust.mean_n);
    vector("disturbances.gust.sigma_n", da.gust.sigma_n, db.gust.sigma_n);
    number("disturbances.gust.correlation_time_s", da.gust.correlation_time_s, db.gust.correlation_time_s);
    flag("disturbances.noise.enabled", da.noise.enabled, db.noise.enabled);
    number("disturbances.noise.scale", da.noise.scale, db.noise.scale);
    number("disturbances.noise.position_sigma_m", da.noise.position_sigma_m, db.noise.position_sigma_m);
    number("disturbances.noise.velocity_sigma_mps", da.noise.velocity_sigma_mps, db.noise.velocity_sigma_mps);
    number("disturbances.noise.attitude_sigma_rad", da.noise.attitude_sigma_rad, db.noise.attitude_sigma_rad);
    number("disturbances.noise.angular_rate_sigma_radps", da.noise.angular_rate_sigma_radps,
           db.noise.angular_rate_sigma_radps);
    flag("disturbances.interaction.enabled", da.interaction.enabled, db.interaction.enabled);
    number("disturbances.interaction.scale", da.interaction.scale, db.interaction.scale);
    number("disturbances.interaction.gain_n", da.interaction.gain_n, db.interaction.gain_n);
    number("disturbances.interaction.range_m", da.interaction.range_m, db.interaction.range_m);
    number("disturbances.interaction.softening_m", da.interaction.softening_m, db.interaction.softening_m);
    whole("disturbances.impulses.size", static_cast<long long>(da.impulses.size()),
          static_cast<long long>(db.impulses.size()));
    for (std::size_t i = 0; i < std::min(da.impulses.size(), db.impulses.size()); ++i) {
      const std::string k = "disturbances.impulses[" + std::to_string(i) + "]";
      number(k + ".time_s", da.impulses[i].time_s, db.impulses[i].time_s);
      number(k + ".duration_s", da.impulses[i].duration_s, db.impulses[i].duration_s);
      flag(k + ".unit", da.impulses[i].on_male, db.impulses[i].on_male);
      vector(k + ".force_n", da.impulses[i].force_n, db.impulses[i].force_n);
    }

    box("tolerances.alignment", a.tolerances.alignment, b.tolerances.alignment);
    box("tolerances.docking", a.tolerances.docking, b.tolerances.docking);

    const MechanismConfig& ma = a.mechanism;
    const MechanismConfig& mb = b.mechanism;
    number("mechanism.drogue_radius_m", ma.drogue_radius_m, mb.drogue_radius_m);
    number("mechanism.capture_radius_m", ma.capture_radius_m, mb.capture_radius_m);
    number("mechanism.drogue_depth_m", ma.drogue_depth_m, mb.drogue_depth_m);
    number("mechanism.guidance_stiffness_n_per_m", ma.guidance_stiffness_n_per_m, mb.guidance_stiffness_n_per_m);
    number("mechanism.guidance_damping_n_s_per_m", ma.guidance_damping_n_s_per_m, mb.guidance_damping_n_s_per_m);
    number("mechanism.magnet_force_n", ma.magnet_force_n, mb.magnet_force_n);
    number("mechanism.magnet_range_m", ma.magnet_range_m, mb.magnet_range_m);
    number("mechanism.seat_stiffness_n_per_m", ma.seat_stiffness_n_per_m, mb.seat_stiffness_n_per_m);
    number("mechanism.seat_damping_n_s_per_m", ma.seat_damping_n_s_per_m, mb.seat_damping_n_s_per_m);
    number("mechanism.magnet_time_s", ma.magnet_time_s, mb.magnet_time_s);
    number("mechanism.pegs_time_s", ma.pegs_time_s, mb.pegs_time_s);

    const TimelineConfig& ta = a.timeline;
    const TimelineConfig& tb = b.timeline;
    number("timeline.assemble_at_s", ta.assemble_at_s, tb.assemble_at_s);
    number("timeline.approach_speed_mps", ta.approach_speed_mps, tb.approach_speed_mps);
    number("timeline.hold_s", ta.hold_s, tb.hold_s);
    number("timeline.separation_speed_mps", ta.separation_speed_mps, tb.separation_speed_mps);
    number("timeline.separation_distance_m", ta.separation_distance_m, tb.separation_distance_m);

    const SafetyConfig& sa = a.safety;
    const SafetyConfig& sb = b.safety;
    number("safety.floor_m", sa.floor_m, sb.floor_m);
    number("safety.ceiling_m", sa.ceiling_m, sb.ceiling_m);
    number("safety.max_tilt_rad", sa.max_tilt_rad, sb.max_tilt_rad);
    number("safety.min_separation_m", sa.min_separation_m, sb.min_separation_m);
    number("safety.standby_timeout_s", sa.standby_timeout_s, sb.standby_timeout_s);
    number("safety.approach_timeout_s", sa.approach_timeout_s, sb.approach_timeout_s);
    number("safety.docking_timeout_s", sa.docking_timeout_s, sb.docking_timeout_s);
    number("safety.assembly_timeout_s", sa.assembly_timeout_s, sb.assembly_timeout_s);
    number("safety.separation_timeout_s", sa.separation_timeout_s, sb.separation_timeout_s);
    number("safety.abort_descent_mps", sa.abort_descent_mps, sb.abort_descent_mps);
    number("safety.abort_altitude_m", sa.abort_altitude_m, sb.abort_altitude_m);
    number("safety.abort_retreat_m", sa.abort_retreat_m, sb.abort_retreat_m);
  }

  [[nodiscard]] std::string report() const {
    std::string text;
    for (const std::string& d : differences_) text += "  " + d + "\n";
    return text;
  }
  [[nodiscard]] bool same() const { return differences_.empty(); }

 private:
  std::vector<std::string> differences_;
};

/// Empty when a and b agree field by field, every number bit for bit; else the differences.
std::string differences(const MissionConfig& a, const MissionConfig& b) {
  Comparison c;
  c.config(a, b);
  return c.report();
}

/// The ScenarioError that parsing `text` (named "test.yaml") raises; fails the test if there is none.
ScenarioError error_of(const std::string& text, const MissionConfig& base = MissionConfig::paper_default()) {
  try {
    (void)parse_scenario(text, "test.yaml", base);
  } catch (const ScenarioError& e) {
    return e;
  }
  ADD_FAILURE() << "no ScenarioError for:\n" << text;
  return ScenarioError("", 0, 0, "", "");
}

/// A configuration in which every scenario key differs from paper_default().
MissionConfig everything_changed() {
  MissionConfig c = MissionConfig::paper_default();
  c.name = "all: \"changed\" \\ #not a comment — é";
  c.seed = std::numeric_limits<std::uint64_t>::max();
  c.semantics = GuardSemantics::kSampled;
  c.integrator = Integrator::kBdf;
  c.end_time_s = 42.5;
  c.terminal_dwell_s = 0.0;
  c.output_period_s = 0.02;
  c.relative_tolerance = 1e-7;
  c.absolute_tolerance = 3e-9;
  c.max_thrust_n = 8.0;
  c.motor_time_constant_s = 0.04;
  for (UnitConfig* u : {&c.female, &c.male}) {
    u->model.body.mass_kg = 1.25;
    u->model.body.center_of_mass_m = Eigen::Vector3d(0.001, -0.002, 0.003);
    u->model.body.inertia_kgm2 << 0.006, 0.0001, 0.0, 0.0001, 0.011, -0.0002, 0.0, -0.0002, 0.015;
    const double a = 0.13;
    u->model.rotors = RotorConfiguration::from_angles({{a, a, 0.01}, {-a, a, 0.01}, {-a, -a, 0.01}, {a, -a, 0.01}},
                                                      {{0.4, 0.7}, {0.5, -2.0}, {0.55, 2.2}, {0.42, -0.75}},
                                                      {1, -1, 1, -1}, -0.012, 8.0);
    u->mass_scale = 0.95;
    u->inertia_scale = 1.1;
    u->efficiency = Eigen::Vector4d(0.9, 1.1, 1.0, 0.95);
    u->position_bias_m = Eigen::Vector3d(0.001, 0.02, -0.003);
  }
  c.female.start_position_m = Eigen::Vector3d(0.1, -0.2, 1.2);
  c.female.start_yaw_rad = 0.25;
  c.male.start_position_m = Eigen::Vector3d(1.1, 0.4, 1.3);
  c.male.start_yaw_rad = -2.5;

  ControllerConfig& k = c.controllers;
  k.control_period_s = 0.004;
  k.position_period_s = 0.02;
  k.unit.position.kp = Eigen::Vector3d(3.5, 3.5, 4.5);
  k.unit.position.ki = Eigen::Vector3d(1.1, 1.2, 2.1);
  k.unit.position.kd = Eigen::Vector3d(2.4, 2.6, 3.1);
  k.unit.position.integral_limit.reset();
  k.unit.position.output_limit = Eigen::Vector3d(5.0, 5.0, 30.0);
  k.unit.attitude.angle = Eigen::Vector3d(310, 290, 240);
  k.unit.attitude.rate = Eigen::Vector3d(1.5, 1.5, 40);
  k.unit.attitude.integral = Eigen::Vector3d(3, 3, 0.25);
  k.unit.attitude.input = 2.0;
  k.unit.attitude.force = Eigen::Vector3d(90, 90, 0);
  k.unit.max_target_tilt_rad = 0.4;
  k.unit.attitude_integral_limit_rad_s = Eigen::Vector3d(0.6, 0.7, 0.8);
  k.assembled.position.kp = Eigen::Vector3d(5, 5, 6);
  k.assembled.position.output_limit = Eigen::Vector3d(4, 4, 25);
  k.assembled.attitude.ki = Eigen::Vector3d(30, 30, 10);
  k.assembled.attitude.integral_limit = Eigen::Vector3d(8, 8, std::numeric_limits<double>::infinity());
  k.assembled.pseudo_inverse_tolerance = 2e-4;
  k.transition.enabled = false;
  k.transition.rate_per_cycle = 0.7;
  k.transition_cycle_s = 0.02;
  k.transition_settle_weight = 0.95;
  k.carry_over.position = false;
  k.carry_over.attitude = true;
  k.carry_over.rule = CarryOverRule::kMakers;
  k.unit.z_allocation = UnitZAllocation::kAsFlown;

  DisturbanceConfig& d = c.disturbances;
  d.gust.enabled = false;
  d.gust.scale = 2.0;
  d.gust.mean_n = Eigen::Vector3d(0.1, 0, -0.05);
  d.gust.sigma_n = Eigen::Vector3d(0.2, 0.25, 0.1);
  d.gust.correlation_time_s = 0.5;
  d.noise.enabled = false;
  d.noise.scale = 0.5;
  d.noise.position_sigma_m = 0.001;
  d.noise.velocity_sigma_mps = 0.01;
  d.noise.attitude_sigma_rad = 0.002;
  d.noise.angular_rate_sigma_radps = 0.02;
  d.interaction.enabled = false;
  d.interaction.scale = 1.5;
  d.interaction.gain_n = 3.0;
  d.interaction.range_m = 0.9;
  d.interaction.softening_m = 0.04;
  d.impulses = {{20.0, 0.3, true, Eigen::Vector3d(0, 2, 0)}, {25.5, 0.1, false, Eigen::Vector3d(-1, 0, 0.5)}};
  c.inputs = {{4.0, MissionCommand::kPush, 60, false, Eigen::Vector3d(0.5, -1, 0)},
              {6.5, MissionCommand::kSensorDropout, 20, true, Eigen::Vector3d::Zero()},
              {9.0, MissionCommand::kServoFault, 0, true, Eigen::Vector3d::Zero()},
              {30.0, MissionCommand::kAbort, 0, true, Eigen::Vector3d::Zero()}};

  c.tolerances = DockingTolerances::paper(0.65, 0.42);
  c.tolerances.alignment.half_width_m.y() = 0.03;
  c.tolerances.alignment.half_width_m.z() = 0.025;
  c.tolerances.alignment.yaw_half_width_rad = 0.15;
  c.tolerances.docking.half_width_m = Eigen::Vector3d(0.006, 0.012, 0.011);
  c.tolerances.docking.yaw_half_width_rad = 0.02;

  MechanismConfig& m = c.mechanism;
  m.drogue_radius_m = 0.06;
  m.capture_radius_m = 0.03;
  m.drogue_depth_m = 0.04;
  m.guidance_stiffness_n_per_m = 50;
  m.guidance_damping_n_s_per_m = 5;
  m.magnet_force_n = 3.5;
  m.magnet_range_m = 0.012;
  m.seat_stiffness_n_per_m = 500;
  m.seat_damping_n_s_per_m = 20;
  m.magnet_time_s = 0.35;
  m.pegs_time_s = 0.6;

  c.timeline = {4.0, 0.06, 9.0, 0.12, 0.6};

  SafetyConfig& s = c.safety;
  s.floor_m = 0.25;
  s.ceiling_m = 3.0;
  s.max_tilt_rad = 0.9;
  s.min_separation_m = 0.35;
  s.standby_timeout_s = 25;
  s.approach_timeout_s = 35;
  s.docking_timeout_s = 4;
  s.assembly_timeout_s = 70;
  s.separation_timeout_s = 16;
  s.abort_descent_mps = 0.25;
  s.abort_altitude_m = 0.6;
  s.abort_retreat_m = 0.9;
  return c;
}

// ---- the embedded default ----

TEST(DefaultScenario, PaperDefaultIsValid) { EXPECT_NO_THROW(MissionConfig::paper_default().validate()); }

TEST(DefaultScenario, EmbeddedTextEqualsPaperDefaultFieldByField) {
  // GIVEN the embedded text WHEN parsed THEN it is paper_default() bit for bit (the unit mass in
  // default.yaml is the sum of the parts, 1.0999999999999999, not 1.1), so `trady simulate` and a
  // mission built in C++ from paper_default() are the same scenario.
  EXPECT_NE(default_scenario_text().find("name: default"), std::string_view::npos);
  const MissionConfig parsed = default_scenario();
  EXPECT_EQ(differences(parsed, MissionConfig::paper_default()), "");
  EXPECT_EQ(to_yaml(parsed), to_yaml(MissionConfig::paper_default()));
  EXPECT_NO_THROW(parsed.validate());
}

TEST(DefaultScenario, EmbeddedTextIsTheCurrentFile) {
  std::ifstream in(kScenarioDir / "default.yaml", std::ios::binary);
  ASSERT_TRUE(in) << "cannot open " << (kScenarioDir / "default.yaml");
  const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(file, std::string(default_scenario_text()));
}

TEST(DefaultScenario, StatesEveryKey) {
  // default.yaml lists every key: parsed over a base that differs in every key, it still gives
  // paper_default().
  const MissionConfig parsed = parse_scenario(default_scenario_text(), "<default>", everything_changed());
  EXPECT_EQ(differences(parsed, MissionConfig::paper_default()), "");
}

// ---- round trip ----

TEST(RoundTrip, DefaultComesBackExactly) {
  const MissionConfig c = MissionConfig::paper_default();
  const std::string yaml = to_yaml(c);
  const MissionConfig back = parse_scenario(yaml, "<to_yaml>");
  EXPECT_EQ(differences(back, c), "") << yaml;
}

TEST(RoundTrip, ModifiedConfigComesBackExactly) {
  const MissionConfig c = everything_changed();
  ASSERT_NO_THROW(c.validate());
  ASSERT_FALSE(differences(c, MissionConfig::paper_default()).empty());
  const std::string yaml = to_yaml(c);
  // With paper_default() as the base, every key must come from the text.
  const MissionConfig back = parse_scenario(yaml, "<to_yaml>");
  EXPECT_EQ(differences(back, c), "") << yaml;
}

TEST(RoundTrip, ImpulsesAndLimitsAreWrittenAsYaml) {
  const std::string yaml = to_yaml(everything_changed());
  EXPECT_NE(yaml.find("- {time_s: 20, duration_s: 0.3, unit: male, force_n: [0, 2, 0]}"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("integral_limit: null"), std::string::npos);
  EXPECT_NE(yaml.find("integral_limit: [8, 8, .inf]"), std::string::npos);
  EXPECT_NE(yaml.find("seed: 18446744073709551615"), std::string::npos);
}

TEST(RoundTrip, ExtremeNumbersComeBackExactly) {
  // The reader (yaml-cpp, through a stream) parses every shortest form to_yaml writes, subnormals and
  // −0 included.
  MissionConfig c = MissionConfig::paper_default();
  c.disturbances.gust.mean_n =
      Eigen::Vector3d(std::numeric_limits<double>::denorm_min(), -0.0, std::numeric_limits<double>::max());
  c.disturbances.impulses.push_back(
      {1.0 / 3.0, 0.1 + 0.2, true, Eigen::Vector3d(std::numeric_limits<double>::min(), -1e-300, 2.0 / 3.0)});
  const std::string yaml = to_yaml(c);
  const MissionConfig back = parse_scenario(yaml, "<to_yaml>");
  EXPECT_EQ(differences(back, c), "") << yaml;
  EXPECT_EQ(to_yaml(back), yaml);
}

RC_GTEST_PROP(RoundTrip, RandomValidConfigsComeBack, ()) {
  MissionConfig c = MissionConfig::paper_default();
  const auto in = [](double lo, double hi) {
    return rc::gen::map(rc::gen::inRange(0, 1'000'000),
                        [lo, hi](int k) { return lo + (hi - lo) * (static_cast<double>(k) + 0.5) / 1'000'000.0; });
  };
  // Any printable ASCII (quotes, backslashes, '#', ':' included) and a multi-byte character; control
  // characters are refused by validate() (scenario_check_name_* in tests/apps).
  c.name = *rc::gen::nonEmpty(rc::gen::container<std::string>(rc::gen::inRange<char>(32, 127))) +
           *rc::gen::element<std::string>("", "é", "—");
  c.seed = *rc::gen::arbitrary<std::uint64_t>();
  c.female.mass_scale = *in(0.5, 1.5);
  c.male.inertia_scale = *in(0.5, 1.5);
  for (int i = 0; i < 4; ++i) c.male.efficiency[i] = *in(0.1, 2.0);
  c.male.start_position_m = Eigen::Vector3d(*in(-5, 5), *in(-5, 5), *in(0.4, 2.4));
  c.male.start_yaw_rad = *in(-4, 4);
  c.controllers.unit.position.kd[1] = *in(0, 10);
  c.disturbances.gust.sigma_n[2] = *in(0, 1);
  c.tolerances.alignment.yaw_half_width_rad = *in(0.02, 3.0);
  c.mechanism.seat_stiffness_n_per_m = *in(1, 1e4);
  c.safety.abort_altitude_m = *in(0.31, 2.4);
  const int impulses = *rc::gen::inRange(0, 3);
  for (int i = 0; i < impulses; ++i) {
    c.disturbances.impulses.push_back(
        {*in(0, 60), *in(0.01, 1), *rc::gen::arbitrary<bool>(), Eigen::Vector3d(*in(-5, 5), *in(-5, 5), *in(-5, 5))});
  }
  // Rotor directions from random angles, and (rebuilt from random non-unit vectors) as C++ may give them.
  std::vector<Eigen::Vector3d> positions;
  std::vector<Eigen::Vector2d> angles;
  std::vector<Rotor> rotors;
  for (const Rotor& r : c.male.model.rotors.rotors()) {
    positions.push_back(r.position_m + Eigen::Vector3d(*in(-0.01, 0.01), *in(-0.01, 0.01), *in(-0.01, 0.01)));
    angles.emplace_back(*in(0.0, 0.8), *in(-3.14, 3.14));
    rotors.push_back({r.position_m, Eigen::Vector3d(*in(-0.5, 0.5), *in(-0.5, 0.5), *in(0.5, 3.0)), r.spin});
  }
  c.male.model.rotors = RotorConfiguration::from_angles(positions, angles, {1, -1, 1, -1}, *in(-0.02, 0.02), 7.0);
  c.female.model.rotors = RotorConfiguration(rotors, c.female.model.rotors.counter_torque_coefficient_m(), 7.0);
  c.male.model.body.mass_kg = *in(0.5, 2.0);
  const std::string yaml = to_yaml(c);
  const MissionConfig back = parse_scenario(yaml, "<to_yaml>");
  RC_ASSERT(differences(back, c).empty());
  RC_ASSERT(to_yaml(back) == yaml);
}

// ---- every shipped scenario reads back bit for bit ----

bool same_bits(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::memcmp(a.data(), b.data(), 3 * sizeof(double)) == 0;
}

TEST(ShippedScenarios, WrittenScenarioReadsBackBitForBit) {
  const auto scenarios = shipped_scenarios();
  ASSERT_GE(scenarios.size(), 5u);  // the default, default.yaml, forced_retry, forced_snag, no_transition
  for (const auto& [name, c] : scenarios) {
    SCOPED_TRACE(name);
    // GIVEN the scenario as `trady simulate --out DIR` writes it to DIR/scenario.yaml
    const std::string text = to_yaml(c);
    // WHEN that file is read back (as `trady simulate DIR/scenario.yaml` reads it)
    const MissionConfig back = parse_scenario(text, "scenario.yaml");
    // THEN every field is the same double, and it writes the same text again
    EXPECT_EQ(differences(back, c), "");
    EXPECT_EQ(to_yaml(back), text);
    for (const auto& [a, b] : {std::pair{&c.female, &back.female}, std::pair{&c.male, &back.male}}) {
      ASSERT_EQ(a->model.rotors.size(), b->model.rotors.size());
      for (int i = 0; i < a->model.rotors.size(); ++i) {
        EXPECT_TRUE(same_bits(a->model.rotors.rotor(i).direction, b->model.rotors.rotor(i).direction)) << "rotor " << i;
        EXPECT_TRUE(same_bits(a->model.rotors.rotor(i).position_m, b->model.rotors.rotor(i).position_m));
      }
      EXPECT_TRUE(same_bits(a->model.body.mass_kg, b->model.body.mass_kg));
      EXPECT_EQ(std::memcmp(a->model.body.inertia_kgm2.data(), b->model.body.inertia_kgm2.data(), 9 * sizeof(double)),
                0);
      EXPECT_TRUE(same_bits(a->position_bias_m, b->position_bias_m));
      EXPECT_TRUE(same_bits(a->start_position_m, b->start_position_m));
      EXPECT_TRUE(same_bits(a->start_yaw_rad, b->start_yaw_rad));
    }
    EXPECT_TRUE(same_bits(c.tolerances.alignment.target_position_m, back.tolerances.alignment.target_position_m));
    EXPECT_TRUE(same_bits(c.tolerances.docking.target_position_m, back.tolerances.docking.target_position_m));
    EXPECT_TRUE(same_bits(c.controllers.unit.max_target_tilt_rad, back.controllers.unit.max_target_tilt_rad));
    EXPECT_TRUE(same_bits(c.safety.max_tilt_rad, back.safety.max_tilt_rad));
  }
}

TEST(ShippedScenarios, PartialFilesDifferFromTheDefaultOnlyInTheirKeys) {
  // The partial files say "everything else: default.yaml"; they are read over paper_default(),
  // which is default.yaml to the bit, so a key a file leaves out has the value default.yaml states.
  const MissionConfig from_file = load_scenario(kScenarioDir / "default.yaml");
  EXPECT_EQ(differences(from_file, MissionConfig::paper_default()), "");
  EXPECT_EQ(differences(parse_scenario("name: default", "name_only.yaml", from_file),
                        parse_scenario("name: default", "name_only.yaml")),
            "");
}

// ---- rotor directions ----

TEST(ScenarioRotors, KeysWithoutAnglesKeepTheBaseDirectionsBitForBit) {
  // GIVEN a base whose directions do not survive a pass through their spherical angles
  const MissionConfig base = everything_changed();
  bool angles_change_a_direction = false;
  for (const Rotor& r : base.male.model.rotors.rotors()) {
    const Eigen::Vector2d a = rotor_angles(r.direction);
    angles_change_a_direction = angles_change_a_direction || rotor_direction(a[0], a[1]) != r.direction;
  }
  ASSERT_TRUE(angles_change_a_direction);
  // WHEN a scenario changes other rotor keys or λ_max
  for (const std::string text : {
           "units: {male: {rotors: {spins: [-1, 1, -1, 1]}}}",
           "units: {male: {rotors: {counter_torque_m: -0.01}}}",
           "units: {male: {rotors: {positions_m: [[0.13, 0.12, 0], [-0.12, 0.12, 0], [-0.12, -0.12, 0], "
           "[0.12, -0.12, 0]]}}}",
           "motors: {max_thrust_n: 9}",
       }) {
    SCOPED_TRACE(text);
    const MissionConfig c = parse_scenario(text, "rotors.yaml", base);
    // THEN the directions are the base's, bit for bit
    for (int i = 0; i < 4; ++i) {
      EXPECT_TRUE(same_bits(c.male.model.rotors.rotor(i).direction, base.male.model.rotors.rotor(i).direction));
      EXPECT_TRUE(same_bits(c.female.model.rotors.rotor(i).direction, base.female.model.rotors.rotor(i).direction));
    }
  }
}

TEST(ScenarioRotors, DirectionsAreReadAsWrittenOrNormalised) {
  const RotorConfiguration unit = RotorConfiguration::trady_unit();
  std::string directions = "[";
  for (int i = 0; i < 4; ++i) {
    // Rotor 3 twice as long: normalised on reading.
    const Eigen::Vector3d u = (i == 2 ? 2.0 : 1.0) * unit.rotor(i).direction;
    directions += std::string(i > 0 ? ", " : "") + "[" + format_number(u.x()) + ", " + format_number(u.y()) + ", " +
                  format_number(u.z()) + "]";
  }
  const MissionConfig c = parse_scenario("units: {female: {rotors: {directions: " + directions + "]}}}", "d.yaml");
  for (int i = 0; i < 4; ++i) {
    EXPECT_TRUE(same_bits(c.female.model.rotors.rotor(i).direction, unit.rotor(i).direction)) << "rotor " << i;
  }
  // Directions and angles together are refused, at the directions key.
  const ScenarioError both = error_of(
      "units:\n  female:\n    rotors:\n      alpha_rad: [0.4, 0.5, 0.5, 0.4]\n      directions: " + directions + "]\n");
  EXPECT_EQ(both.key(), "units.female.rotors.directions");
  EXPECT_EQ(both.line(), 5);
  EXPECT_NE(both.problem().find("not both"), std::string::npos) << both.problem();
  const ScenarioError length = error_of("units: {female: {rotors: {directions: [[0, 0, 1]]}}}");
  EXPECT_EQ(length.key(), "units.female.rotors.directions");
  EXPECT_NE(length.problem().find("expected a list of 4 directions"), std::string::npos) << length.problem();
  const ScenarioError zero =
      error_of("units: {female: {rotors: {directions: [[0, 0, 1], [0, 0, 0], [0, 0, 1], [0, 0, 1]]}}}");
  EXPECT_EQ(zero.key(), "units.female.rotors");
  EXPECT_NE(zero.problem().find("rotor 2"), std::string::npos) << zero.problem();
}

// ---- errors: where and what ----

TEST(ScenarioErrors, UnknownKeyListsTheKnownKeys) {
  const ScenarioError e = error_of("units:\n  female:\n    mas_scale: 1.0\n");
  EXPECT_EQ(e.file(), "test.yaml");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.column(), 5);
  EXPECT_EQ(e.key(), "units.female.mas_scale");
  const std::string what = e.what();
  EXPECT_NE(what.find("test.yaml:3:5: units.female.mas_scale: unknown key; known keys here: mass_kg, inertia_kgm2"),
            std::string::npos)
      << what;
  EXPECT_NE(what.find("mass_scale, inertia_scale, efficiency, position_bias_m, start_position_m, start_yaw_rad"),
            std::string::npos)
      << what;
  EXPECT_NE(what.find("did you mean 'mass_scale'?"), std::string::npos) << what;
}

TEST(ScenarioErrors, UnknownTopLevelKey) {
  const ScenarioError e = error_of("name: x\ncontroler: {}\n");
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.key(), "controler");
  EXPECT_NE(std::string(e.what()).find("did you mean 'controllers'?"), std::string::npos) << e.what();
}

TEST(ScenarioErrors, StringWhereANumberIsExpected) {
  const ScenarioError e = error_of("name: heavy\nunits:\n  female:\n    mass_kg: heavy\n");
  EXPECT_STREQ(e.what(), "test.yaml:4:5: units.female.mass_kg: expected a number, got 'heavy'");
  EXPECT_EQ(e.line(), 4);
  EXPECT_EQ(e.key(), "units.female.mass_kg");
  EXPECT_EQ(e.problem(), "expected a number, got 'heavy'");
}

TEST(ScenarioErrors, MapWhereAListIsExpected) {
  const ScenarioError e = error_of("units:\n  male:\n    efficiency: {a: 1}\n");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.key(), "units.male.efficiency");
  EXPECT_EQ(e.problem(), "expected a list of 4 numbers, got a map");
}

TEST(ScenarioErrors, ListOfTheWrongLength) {
  const ScenarioError e = error_of("disturbances:\n  gust:\n    sigma_n: [0.1, 0.2]\n");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.key(), "disturbances.gust.sigma_n");
  EXPECT_EQ(e.problem(), "expected a list of 3 numbers, got a list of 2 items");
}

TEST(ScenarioErrors, BadListItemIsLocatedAtTheItem) {
  const ScenarioError e = error_of("controllers:\n  unit:\n    position: {kp: [1, fast, 3]}\n");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.column(), 24);
  EXPECT_EQ(e.key(), "controllers.unit.position.kp[1]");
  EXPECT_EQ(e.problem(), "expected a number, got 'fast'");
}

TEST(ScenarioErrors, ScalarWhereAMapIsExpected) {
  const ScenarioError e = error_of("units: 3\n");
  EXPECT_EQ(e.line(), 1);
  EXPECT_EQ(e.key(), "units");
  EXPECT_EQ(e.problem(), "expected a map with the keys female, male, got '3'");
}

TEST(ScenarioErrors, WholeDocumentMustBeAMap) {
  const ScenarioError e = error_of("- 1\n- 2\n");
  EXPECT_EQ(e.key(), "");
  EXPECT_NE(e.problem().find("expected a map of scenario keys"), std::string::npos);
}

TEST(ScenarioErrors, DuplicateKey) {
  const ScenarioError e = error_of("seed: 1\nseed: 2\n");
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.key(), "seed");
  EXPECT_NE(e.problem().find("duplicate key"), std::string::npos);
}

TEST(ScenarioErrors, SeedMustBeAWholeNumber) {
  for (const char* text : {"seed: -1\n", "seed: 1.5\n", "seed: 99999999999999999999\n", "seed: [1]\n"}) {
    const ScenarioError e = error_of(text);
    EXPECT_EQ(e.key(), "seed") << text;
    EXPECT_NE(e.problem().find("expected a whole number in [0, 18446744073709551615]"), std::string::npos) << text;
  }
}

TEST(ScenarioErrors, NegativeMassIsOutOfRange) {
  const ScenarioError e = error_of("units:\n  female:\n    mass_kg: -1\n");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.key(), "units.female.mass_kg");
  EXPECT_STREQ(e.what(), "test.yaml:3:5: units.female.mass_kg: must be > 0 kg, got -1");
}

TEST(ScenarioErrors, NegativeMassScaleIsOutOfRange) {
  const ScenarioError e = error_of("name: x\nunits:\n  male: {mass_scale: -1}\n");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.column(), 10);
  EXPECT_EQ(e.key(), "units.male.mass_scale");
  EXPECT_EQ(e.problem(), "must be > 0, got -1");
}

TEST(ScenarioErrors, DockingBoxWiderThanAlignmentBoxNamesTheAxis) {
  // #2's y half-width 0.03 m exceeds #1's 0.02 m: #2 ⇒ #1 fails on y.
  const ScenarioError e = error_of("tolerances:\n  docking:\n    y_m: 0.03\n");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.key(), "tolerances.docking.y_m");
  const std::string problem = e.problem();
  EXPECT_NE(problem.find("#2 (docking) does not imply #1 (alignment)"), std::string::npos) << problem;
  EXPECT_NE(problem.find("y: "), std::string::npos) << problem;
  EXPECT_NE(problem.find("0.03"), std::string::npos) << problem;
  EXPECT_NE(problem.find("0.02"), std::string::npos) << problem;
  EXPECT_NE(problem.find("tolerances.alignment.y_m"), std::string::npos) << problem;
}

TEST(ScenarioErrors, NarrowedAlignmentBoxIsLocatedAtTheKeyThatWasSet) {
  // Only #1's yaw was set: the complaint is about tolerances.docking.yaw_rad, but it points at the
  // line that caused it.
  const ScenarioError e = error_of("name: narrow\ntolerances:\n  alignment:\n    yaw_rad: 0.005\n");
  EXPECT_EQ(e.key(), "tolerances.docking.yaw_rad");
  EXPECT_EQ(e.line(), 4);
  EXPECT_NE(e.problem().find("yaw: "), std::string::npos) << e.problem();
}

TEST(ScenarioErrors, CrossFieldCheckPointsAtTheMentionedKey) {
  const ScenarioError e = error_of("mechanism:\n  pegs_time_s: 4\n");
  EXPECT_EQ(e.key(), "safety.docking_timeout_s");
  EXPECT_EQ(e.line(), 2);
  EXPECT_NE(e.problem().find("max(mechanism.magnet_time_s, mechanism.pegs_time_s) = 4 s"), std::string::npos)
      << e.problem();
}

TEST(ScenarioErrors, UnknownSemantics) {
  const ScenarioError e = error_of("name: x\nsemantics: fast\n");
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.key(), "semantics");
  EXPECT_NE(e.problem().find("expected continuous"), std::string::npos) << e.problem();
  EXPECT_NE(e.problem().find("or sampled"), std::string::npos) << e.problem();
  EXPECT_NE(e.problem().find("got 'fast'"), std::string::npos) << e.problem();
}

TEST(ScenarioErrors, PositionPeriodMustBeAWholeMultiple) {
  const ScenarioError e = error_of("controllers:\n  control_period_s: 0.005\n  position_period_s: 0.012\n");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.key(), "controllers.position_period_s");
  EXPECT_NE(e.problem().find("whole multiple of controllers.control_period_s (0.005 s)"), std::string::npos)
      << e.problem();
  EXPECT_NE(e.problem().find("use e.g. 0.01 or 0.015 s"), std::string::npos) << e.problem();
}

TEST(ScenarioErrors, BadImpulseUnitAndDuration) {
  const ScenarioError unit = error_of("disturbances:\n  impulses:\n    - {time_s: 1, unit: left}\n");
  EXPECT_EQ(unit.line(), 3);
  EXPECT_EQ(unit.key(), "disturbances.impulses[0].unit");
  EXPECT_EQ(unit.problem(), "expected female or male, got 'left'");
  const ScenarioError duration =
      error_of("disturbances:\n  impulses:\n    - {time_s: 1}\n    - time_s: 2\n      duration_s: 0\n");
  EXPECT_EQ(duration.line(), 5);
  EXPECT_EQ(duration.key(), "disturbances.impulses[1].duration_s");
  EXPECT_EQ(duration.problem(), "must be > 0 s, got 0");
}

TEST(ScenarioErrors, RotorListsMustMatch) {
  const ScenarioError spin = error_of("units:\n  female:\n    rotors: {spins: [1, -1, 2, 1]}\n");
  EXPECT_EQ(spin.key(), "units.female.rotors.spins[2]");
  EXPECT_NE(spin.problem().find("expected 1 or -1"), std::string::npos);
  const ScenarioError length = error_of("units:\n  female:\n    rotors:\n      alpha_rad: [0.4, 0.5]\n");
  EXPECT_EQ(length.line(), 4);
  EXPECT_EQ(length.key(), "units.female.rotors.alpha_rad");
  EXPECT_NE(length.problem().find("expected a list of 4 numbers"), std::string::npos) << length.problem();
  const ScenarioError count =
      error_of("units:\n  female:\n    rotors:\n      positions_m: [[0.1, 0, 0], [-0.1, 0, 0]]\n");
  EXPECT_EQ(count.key(), "units.female.rotors");
  EXPECT_NE(count.problem().find("give alpha_rad for every rotor"), std::string::npos) << count.problem();
}

TEST(ScenarioErrors, MissingFileNamesThePathAndTheReason) {
  const std::filesystem::path missing = "/nonexistent/trady/scenario.yaml";
  try {
    (void)load_scenario(missing);
    FAIL() << "no error for a missing file";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.file(), missing.string());
    EXPECT_EQ(e.line(), 0);
    const std::string what = e.what();
    EXPECT_NE(what.find("/nonexistent/trady/scenario.yaml"), std::string::npos) << what;
    EXPECT_NE(what.find("No such file or directory"), std::string::npos) << what;
  }
  EXPECT_THROW((void)load_scenario(kScenarioDir), ScenarioError);  // a directory
}

TEST(ScenarioErrors, YamlSyntaxErrorHasTheLine) {
  const ScenarioError e = error_of("name: x\n  seed: 1\n");
  EXPECT_EQ(e.line(), 2);
  EXPECT_GT(e.column(), 0);
  EXPECT_NE(e.problem().find("YAML syntax error"), std::string::npos) << e.problem();
  EXPECT_EQ(std::string(e.what()).rfind("test.yaml:2:", 0), 0u) << e.what();
}

TEST(ScenarioErrors, InvalidBaseValueHasNoLine) {
  MissionConfig base = MissionConfig::paper_default();
  base.mechanism.drogue_depth_m = -1.0;
  const ScenarioError e = error_of("name: x\n", base);
  EXPECT_EQ(e.line(), 0);
  EXPECT_EQ(e.key(), "mechanism.drogue_depth_m");
  EXPECT_STREQ(e.what(), "test.yaml: mechanism.drogue_depth_m: must be > 0 m, got -1");
}

// ---- partial scenarios ----

TEST(PartialScenario, OverridesOnlyItsKeys) {
  const MissionConfig c = parse_scenario(
      "name: lighter\nunits:\n  male:\n    mass_scale: 0.9\n    start_position_m: [1.2, 0.3, 1.0]\n"
      "controllers:\n  assembled:\n    attitude: {kd: [11, 11, 9]}\n",
      "partial.yaml");
  MissionConfig expected = MissionConfig::paper_default();
  expected.name = "lighter";
  expected.male.mass_scale = 0.9;
  expected.male.start_position_m = Eigen::Vector3d(1.2, 0.3, 1.0);
  expected.controllers.assembled.attitude.kd = Eigen::Vector3d(11, 11, 9);
  EXPECT_EQ(differences(c, expected), "");
}

TEST(PartialScenario, MissingKeysKeepTheBase) {
  MissionConfig base = MissionConfig::paper_default();
  base.end_time_s = 30.0;
  base.disturbances.impulses.push_back({5.0, 0.2, false, Eigen::Vector3d(1, 0, 0)});
  EXPECT_EQ(differences(parse_scenario("", "empty.yaml", base), base), "");
  EXPECT_EQ(differences(parse_scenario("# only a comment\n", "comment.yaml", base), base), "");
  EXPECT_EQ(differences(parse_scenario("disturbances:\n  gust:\n", "null.yaml", base), base), "");
  const MissionConfig renamed = parse_scenario("name: short", "name.yaml", base);
  EXPECT_EQ(renamed.end_time_s, 30.0);
  EXPECT_EQ(renamed.disturbances.impulses.size(), 1u);
  // A list replaces the base's list.
  const MissionConfig cleared = parse_scenario("disturbances: {impulses: []}", "clear.yaml", base);
  EXPECT_TRUE(cleared.disturbances.impulses.empty());
}

TEST(PartialScenario, ToleranceKeysKeepTheOtherHalfWidths) {
  const MissionConfig c = parse_scenario("tolerances: {standby_distance_m: 0.7, docking: {x_m: 0.004}}", "t.yaml");
  DockingTolerances expected = DockingTolerances::paper(0.7, 0.40);
  expected.docking.half_width_m.x() = 0.004;
  Comparison compare;
  compare.box("alignment", c.tolerances.alignment, expected.alignment);
  compare.box("docking", c.tolerances.docking, expected.docking);
  EXPECT_TRUE(compare.same()) << compare.report();
}

TEST(PartialScenario, MaxThrustReachesTheRotorModels) {
  const MissionConfig c = parse_scenario("motors: {max_thrust_n: 8}", "m.yaml");
  EXPECT_EQ(c.max_thrust_n, 8.0);
  EXPECT_EQ(c.female.model.rotors.max_thrust_n(), 8.0);
  EXPECT_EQ(c.male.model.rotors.max_thrust_n(), 8.0);
  const MissionConfig r =
      parse_scenario("motors: {max_thrust_n: 8}\nunits: {male: {rotors: {spins: [1, -1, 1, -1]}}}", "r.yaml");
  EXPECT_EQ(r.male.model.rotors.max_thrust_n(), 8.0);
  EXPECT_EQ(r.male.model.rotors.rotor(0).spin, 1);
  EXPECT_EQ(r.female.model.rotors.rotor(0).spin, -1);
}

TEST(PartialScenario, InertiaMayBeGivenAsItsDiagonal) {
  const MissionConfig c = parse_scenario("units: {female: {inertia_kgm2: [0.005, 0.011, 0.015]}}", "i.yaml");
  const Eigen::Matrix3d expected = Eigen::Vector3d(0.005, 0.011, 0.015).asDiagonal();
  EXPECT_TRUE(c.female.model.body.inertia_kgm2 == expected) << c.female.model.body.inertia_kgm2;
}

// ---- the example scenarios ----

TEST(ExampleScenarios, DefaultFileEqualsTheEmbeddedDefault) {
  EXPECT_EQ(differences(load_scenario(kScenarioDir / "default.yaml"), default_scenario()), "");
}

TEST(ExampleScenarios, NoTransition) {
  const MissionConfig c = load_scenario(kScenarioDir / "no_transition.yaml");
  MissionConfig expected = MissionConfig::paper_default();
  expected.name = "no_transition";
  expected.controllers.transition.enabled = false;
  EXPECT_EQ(differences(c, expected), "");
}

TEST(ExampleScenarios, ForcedSnag) {
  const MissionConfig c = load_scenario(kScenarioDir / "forced_snag.yaml");
  MissionConfig expected = MissionConfig::paper_default();
  expected.name = "forced_snag";
  expected.male.position_bias_m = Eigen::Vector3d(0, 0.03, 0);
  EXPECT_EQ(differences(c, expected), "");
  // The bias exceeds what the drogue's cone absorbs.
  EXPECT_GT(c.male.position_bias_m.norm(), c.mechanism.capture_radius_m);
}

TEST(ExampleScenarios, ForcedRetry) {
  const MissionConfig c = load_scenario(kScenarioDir / "forced_retry.yaml");
  MissionConfig expected = MissionConfig::paper_default();
  expected.name = "forced_retry";
  expected.disturbances.impulses = {{10.0, 0.3, true, Eigen::Vector3d(0, 3, 0)}};
  EXPECT_EQ(differences(c, expected), "");
}

// ---- MissionConfig::validate() on its own ----

std::string validation_message(const MissionConfig& c) {
  try {
    c.validate();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(MissionConfigValidate, MessagesStartWithTheScenarioKey) {
  MissionConfig c = MissionConfig::paper_default();
  c.male.mass_scale = -1;
  EXPECT_EQ(validation_message(c), "units.male.mass_scale: must be > 0, got -1");

  c = MissionConfig::paper_default();
  c.female.efficiency[2] = 2.5;
  EXPECT_EQ(validation_message(c), "units.female.efficiency[2]: must be in (0, 2], got 2.5");

  c = MissionConfig::paper_default();
  c.name.clear();
  EXPECT_EQ(validation_message(c).rfind("name: must not be empty", 0), 0u);

  c = MissionConfig::paper_default();
  c.end_time_s = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(validation_message(c), "end_time_s: must be finite and > 0 s, got nan");

  c = MissionConfig::paper_default();
  c.controllers.unit.position.ki = Eigen::Vector2d(1, 1);
  EXPECT_EQ(validation_message(c), "controllers.unit.position.ki: expected 3 entries (one per axis), got 2");

  c = MissionConfig::paper_default();
  c.controllers.assembled.attitude.integral_limit = Eigen::Vector3d(1, 0, 1);
  EXPECT_EQ(validation_message(c), "controllers.assembled.attitude.integral_limit[1]: must be > 0, got 0");

  c = MissionConfig::paper_default();
  c.controllers.transition_settle_weight = 1.0;
  EXPECT_EQ(validation_message(c), "controllers.transition.settle_weight: must be in (0, 1), got 1");

  c = MissionConfig::paper_default();
  c.disturbances.noise.velocity_sigma_mps = -0.1;
  EXPECT_EQ(validation_message(c).rfind("disturbances.noise.velocity_sigma_mps: ", 0), 0u);
}

TEST(MissionConfigValidate, CrossFieldRanges) {
  const auto message = [](auto change) {
    MissionConfig c = MissionConfig::paper_default();
    change(c);
    return validation_message(c);
  };
  EXPECT_EQ(message([](MissionConfig& c) { c.safety.ceiling_m = 0.2; }).rfind("safety.ceiling_m: must be > ", 0), 0u);
  EXPECT_EQ(message([](MissionConfig& c) { c.safety.abort_altitude_m = 0.3; }).rfind("safety.abort_altitude_m: ", 0),
            0u);
  EXPECT_EQ(message([](MissionConfig& c) { c.safety.min_separation_m = 0.4; }).rfind("safety.min_separation_m: ", 0),
            0u);
  EXPECT_EQ(message([](MissionConfig& c) { c.safety.docking_timeout_s = 0.5; }).rfind("safety.docking_timeout_s: ", 0),
            0u);
  EXPECT_EQ(message([](MissionConfig& c) {
              c.timeline.separation_distance_m = 0.4;
            }).rfind("timeline.separation_distance_m: must be in (tolerances.docked_distance_m", 0),
            0u);
  EXPECT_EQ(message([](MissionConfig& c) {
              c.timeline.separation_distance_m = 0.61;
            }).rfind("timeline.separation_distance_m: ", 0),
            0u);
  EXPECT_EQ(message([](MissionConfig& c) {
              c.mechanism.capture_radius_m = 0.05;
            }).rfind("mechanism.capture_radius_m: must be < mechanism.drogue_radius_m", 0),
            0u);
  EXPECT_EQ(message([](MissionConfig& c) {
              c.tolerances.docking.target_position_m.x() = 0.7;
            }).rfind("tolerances.docked_distance_m: must be < tolerances.standby_distance_m", 0),
            0u);
  EXPECT_EQ(message([](MissionConfig& c) {
              c.tolerances.docking.half_width_m.z() = 0.03;
            }).rfind("tolerances.docking.z_m: #2 (docking) does not imply #1 (alignment)", 0),
            0u);
  EXPECT_EQ(message([](MissionConfig& c) {
              c.male.start_position_m.z() = 0.1;
            }).rfind("units.male.start_position_m: the unit would start at z = 0.1 m", 0),
            0u);
  // λ_max is stated twice (motors and the rotor models): they must agree.
  EXPECT_EQ(message([](MissionConfig& c) {
              c.max_thrust_n = 8.0;
            }).rfind("units.female.rotors: the rotors' λ_max is 7 N but motors.max_thrust_n is 8 N", 0),
            0u);
  EXPECT_EQ(message([](MissionConfig& c) {
              c.controllers.position_period_s = 0.0125;
            }).rfind("controllers.position_period_s: must be a whole multiple", 0),
            0u);
  EXPECT_EQ(message([](MissionConfig& c) {
              c.controllers.unit.max_target_tilt_rad = 2.0;
            }).rfind("controllers.unit.max_target_tilt_rad: must be in (0, 1.5707963267948966) rad, got 2", 0),
            0u);
}

TEST(MissionConfigValidate, ComponentValidationsArePrefixedWithTheKey) {
  MissionConfig c = MissionConfig::paper_default();
  c.female.model.body.inertia_kgm2(0, 1) = 0.001;  // not symmetric
  EXPECT_EQ(validation_message(c).rfind("units.female.inertia_kgm2: ", 0), 0u) << validation_message(c);
  c = MissionConfig::paper_default();
  c.female.model.body.inertia_kgm2 = Eigen::Vector3d(0.0, 0.01, 0.01).asDiagonal();  // singular
  EXPECT_EQ(validation_message(c).rfind("units.female.inertia_kgm2: must be positive definite", 0), 0u)
      << validation_message(c);
  c = MissionConfig::paper_default();
  c.male.model.rotors = RotorConfiguration::from_angles({{0.1, 0, 0}}, {{0.1, 0.0}}, {1}, -0.011, 7.0);
  EXPECT_EQ(validation_message(c).rfind("units.male.rotors: a unit has exactly 4 rotors, got 1", 0), 0u);
}

TEST(ScenarioInputs, ParseAndReject) {
  const MissionConfig c = parse_scenario(
      "inputs:\n  - {time_s: 5, command: abort}\n  - {time_s: 2, command: push, ticks: 40, unit: female, "
      "force_n: [0, 1, 0]}\n",
      "inputs.yaml");
  ASSERT_EQ(c.inputs.size(), 2u);
  EXPECT_EQ(c.inputs[0].command, MissionCommand::kAbort);
  EXPECT_EQ(c.inputs[1].command, MissionCommand::kPush);
  EXPECT_EQ(c.inputs[1].ticks, 40);
  EXPECT_FALSE(c.inputs[1].on_male);
  try {
    (void)parse_scenario("inputs:\n  - {time_s: 5, command: explode}\n", "bad.yaml");
    FAIL() << "an unknown command must be rejected";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.yaml:2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("unknown command 'explode'"), std::string::npos) << e.what();
  }
  try {
    (void)parse_scenario("inputs:\n  - {time_s: 5, command: dropout}\n", "bad.yaml");
    FAIL() << "a dropout without ticks must be rejected";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("inputs[0].ticks"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace trady
