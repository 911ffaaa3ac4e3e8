#include "trady/robot/mission_config.hpp"

#include "trady/automata/text_format.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

#include "trady/controllers/pid.hpp"
#include "trady/dynamics/body_properties.hpp"

namespace trady {
namespace {

// Every message starts with the scenario key of the field (scenarios/default.yaml), so that the
// scenario parser can point at the line that set it.

/// The shortest text that reads back as the same double (e.g. "-1", "0.025", "inf").
std::string number(double v) { return format_number(v); }

/// v to 12 significant digits, for suggested values (3 × 0.005 reads "0.015").
std::string rounded(double v) {
  std::ostringstream out;
  out.precision(12);
  out << v;
  return out.str();
}

[[noreturn]] void fail(const std::string& key, const std::string& problem) {
  throw std::invalid_argument(key + ": " + problem);
}

/// How an interval ends.
enum class Edge {
  kNone,    ///< unbounded on this side
  kOpen,    ///< the end itself is excluded
  kClosed,  ///< the end itself is included
};

/// v must lie in the interval described by the edges (and be finite unless `allow_infinite`).
void require(const std::string& key, double v, Edge lower, double lo, Edge upper, double hi, std::string_view unit,
             bool allow_infinite = false) {
  bool ok = !std::isnan(v) && (allow_infinite || std::isfinite(v));
  if (lower == Edge::kOpen) ok = ok && v > lo;
  if (lower == Edge::kClosed) ok = ok && v >= lo;
  if (upper == Edge::kOpen) ok = ok && v < hi;
  if (upper == Edge::kClosed) ok = ok && v <= hi;
  if (ok) return;
  const std::string u = unit.empty() ? "" : " " + std::string(unit);
  std::string range;
  if (lower != Edge::kNone && upper != Edge::kNone) {
    range = std::string("in ") + (lower == Edge::kOpen ? "(" : "[") + number(lo) + ", " + number(hi) +
            (upper == Edge::kOpen ? ")" : "]") + u;
  } else if (lower != Edge::kNone) {
    range = (lower == Edge::kOpen ? "> " : "≥ ") + number(lo) + u;
  } else if (upper != Edge::kNone) {
    range = (upper == Edge::kOpen ? "< " : "≤ ") + number(hi) + u;
  } else {
    range = "a finite number" + u;
  }
  const bool say_finite = !allow_infinite && !std::isfinite(v) && (lower != Edge::kNone || upper != Edge::kNone);
  fail(key, "must be " + std::string(say_finite ? "finite and " : "") + range + ", got " + number(v));
}

void finite(const std::string& key, double v, std::string_view unit = "") {
  require(key, v, Edge::kNone, 0.0, Edge::kNone, 0.0, unit);
}
void positive(const std::string& key, double v, std::string_view unit = "") {
  require(key, v, Edge::kOpen, 0.0, Edge::kNone, 0.0, unit);
}
void non_negative(const std::string& key, double v, std::string_view unit = "") {
  require(key, v, Edge::kClosed, 0.0, Edge::kNone, 0.0, unit);
}

std::string element(const std::string& key, Eigen::Index i) { return key + "[" + std::to_string(i) + "]"; }

void finite_entries(const std::string& key, const Eigen::Ref<const Eigen::VectorXd>& v, std::string_view unit = "") {
  for (Eigen::Index i = 0; i < v.size(); ++i) finite(element(key, i), v[i], unit);
}
void non_negative_entries(const std::string& key, const Eigen::Ref<const Eigen::VectorXd>& v,
                          std::string_view unit = "") {
  for (Eigen::Index i = 0; i < v.size(); ++i) non_negative(element(key, i), v[i], unit);
}

void three_entries(const std::string& key, Eigen::Index size) {
  if (size != 3) fail(key, "expected 3 entries (one per axis), got " + std::to_string(size));
}

/// A PID of 3 axes: kp, ki, kd ≥ 0, optional limits > 0 (+∞ allowed), then VectorPid's own checks.
void check_pid(const std::string& key, const PidGains& gains) {
  three_entries(key + ".kp", gains.kp.size());
  three_entries(key + ".ki", gains.ki.size());
  three_entries(key + ".kd", gains.kd.size());
  non_negative_entries(key + ".kp", gains.kp);
  non_negative_entries(key + ".ki", gains.ki);
  non_negative_entries(key + ".kd", gains.kd);
  const auto check_limit = [&](const std::string& limit_key, const std::optional<Eigen::VectorXd>& limit) {
    if (!limit) return;
    three_entries(limit_key, limit->size());
    for (Eigen::Index i = 0; i < limit->size(); ++i) {
      require(element(limit_key, i), (*limit)[i], Edge::kOpen, 0.0, Edge::kNone, 0.0, "", true);
    }
  };
  check_limit(key + ".integral_limit", gains.integral_limit);
  check_limit(key + ".output_limit", gains.output_limit);
  try {
    const VectorPid pid(gains, 1.0);
  } catch (const std::invalid_argument& e) {
    fail(key, e.what());
  }
}

void check_lqi(const std::string& key, const LqiWeights& w) {
  non_negative_entries(key + ".angle", w.angle);
  non_negative_entries(key + ".rate", w.rate);
  non_negative_entries(key + ".integral", w.integral);
  positive(key + ".input", w.input);
  non_negative_entries(key + ".force", w.force);
}

void check_unit(const std::string& key, const UnitConfig& unit, double max_thrust_n) {
  const BodyProperties& body = unit.model.body;
  positive(key + ".mass_kg", body.mass_kg, "kg");
  finite_entries(key + ".center_of_mass_m", body.center_of_mass_m, "m");
  const std::string inertia_key = key + ".inertia_kgm2";
  if (!body.inertia_kgm2.allFinite()) fail(inertia_key, "every entry must be a finite number [kg m²]");
  try {
    validate(body);
  } catch (const std::invalid_argument& e) {
    fail(inertia_key, e.what());
  }
  const double smallest = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(body.inertia_kgm2).eigenvalues().minCoeff();
  if (!(smallest > 0.0)) {
    fail(inertia_key,
         "must be positive definite (the controllers invert it), smallest eigenvalue " + number(smallest) + " kg m²");
  }

  const RotorConfiguration& rotors = unit.model.rotors;
  if (rotors.size() != 4) {
    fail(key + ".rotors", "a unit has exactly 4 rotors, got " + std::to_string(rotors.size()) +
                              "; give 4 entries in positions_m, alpha_rad and beta_rad (or directions), and spins");
  }
  finite(key + ".rotors.counter_torque_m", rotors.counter_torque_coefficient_m(), "m");
  if (rotors.max_thrust_n() != max_thrust_n) {
    fail(key + ".rotors", "the rotors' λ_max is " + number(rotors.max_thrust_n()) + " N but motors.max_thrust_n is " +
                              number(max_thrust_n) + " N; build the rotor configuration with motors.max_thrust_n");
  }

  positive(key + ".mass_scale", unit.mass_scale);
  positive(key + ".inertia_scale", unit.inertia_scale);
  for (Eigen::Index i = 0; i < unit.efficiency.size(); ++i) {
    require(element(key + ".efficiency", i), unit.efficiency[i], Edge::kOpen, 0.0, Edge::kClosed, 2.0, "");
  }
  finite_entries(key + ".position_bias_m", unit.position_bias_m, "m");
  finite_entries(key + ".start_position_m", unit.start_position_m, "m");
  finite(key + ".start_yaw_rad", unit.start_yaw_rad, "rad");
}

/// A box half-width: (0, +∞] for positions, (0, π) or +∞ for the yaw.
void check_half_width(const std::string& key, double w, bool yaw) {
  if (yaw && w == std::numeric_limits<double>::infinity()) return;
  require(key, w, Edge::kOpen, 0.0, yaw ? Edge::kOpen : Edge::kNone, std::numbers::pi, yaw ? "rad" : "m", !yaw);
}

void check_tolerances(const DockingTolerances& t) {
  const double standby = t.alignment.target_position_m.x();
  const double docked = t.docking.target_position_m.x();
  positive("tolerances.standby_distance_m", standby, "m");
  positive("tolerances.docked_distance_m", docked, "m");
  if (!(docked < standby)) {
    fail("tolerances.docked_distance_m", "must be < tolerances.standby_distance_m (" + number(standby) + " m), got " +
                                             number(docked) + " m: the male approaches from standby to docked");
  }
  struct Axis {
    PoseAxis axis;
    int index;  // into half_width_m; 3 = the yaw
    const char* key;
  };
  constexpr Axis kAxes[] = {
      {PoseAxis::kX, 0, "x_m"}, {PoseAxis::kY, 1, "y_m"}, {PoseAxis::kZ, 2, "z_m"}, {PoseAxis::kYaw, 3, "yaw_rad"}};
  for (const Axis& a : kAxes) {
    const bool yaw = a.axis == PoseAxis::kYaw;
    // #1 leaves x free (it is checked around the standby pose while the male closes in).
    if (a.axis != PoseAxis::kX || t.alignment.bounds(PoseAxis::kX)) {
      check_half_width(std::string("tolerances.alignment.") + a.key, t.alignment.half_width(a.axis), yaw);
    }
    check_half_width(std::string("tolerances.docking.") + a.key, t.docking.half_width(a.axis), yaw);
  }
  // #2 ⇒ #1 axis by axis (the other axes freed in both boxes), so that the message names the key to change.
  constexpr double kFree = std::numeric_limits<double>::infinity();
  for (const Axis& a : kAxes) {
    PoseBox inner = t.docking;
    PoseBox outer = t.alignment;
    for (int i = 0; i < 3; ++i) {
      if (i != a.index) inner.half_width_m[i] = outer.half_width_m[i] = kFree;
    }
    if (a.index != 3) inner.yaw_half_width_rad = outer.yaw_half_width_rad = kFree;
    std::optional<std::string> why;
    try {
      why = box_inclusion_violation(inner, outer, "#2 (docking)", "#1 (alignment)");
    } catch (const std::invalid_argument& e) {
      fail("tolerances", e.what());
    }
    if (why) {
      fail(std::string("tolerances.docking.") + a.key,
           *why + "; #2 ⇒ #1 must hold (table:hash_cond): narrow tolerances.docking." + a.key +
               " or widen tolerances.alignment." + a.key);
    }
  }
  try {
    t.validate();
  } catch (const std::invalid_argument& e) {
    fail("tolerances", e.what());
  }
}

}  // namespace

MissionConfig MissionConfig::paper_default() {
  MissionConfig c;
  c.name = "default";

  c.female.mass_scale = 1.03;
  c.female.inertia_scale = 1.05;
  c.female.efficiency = Eigen::Vector4d(0.97, 1.00, 0.98, 1.02);
  c.female.start_position_m = Eigen::Vector3d(0.0, 0.0, 1.0);
  c.female.start_yaw_rad = 0.0;

  c.male.mass_scale = 0.98;
  c.male.inertia_scale = 1.05;
  c.male.efficiency = Eigen::Vector4d(1.01, 0.96, 1.02, 0.99);
  c.male.start_position_m = Eigen::Vector3d(1.0, 0.3, 1.0);
  c.male.start_yaw_rad = std::numbers::pi;  // faces the female (equation:standby: ψ = −π)

  // The unit LQI with the makers' yaw integral weight (0.5) takes tens of seconds to remove the yaw
  // bias our efficiency error causes (about 0.04 rad); #2 needs |ψ| ≤ 0.01 rad, so the mission
  // weighs ∫e_ψ at 20 (measured: the bias is gone within about 5 s).
  c.controllers.unit.attitude.integral.z() = 20.0;

  // Still indoor air (the paper flies in a motion-capture room): σ = (0.03, 0.03, 0.02) N, about
  // 1 cm of hover error per unit with the position gains; the circle experiments use 0.15 N.
  c.disturbances.gust.enabled = true;
  c.disturbances.gust.sigma_n = Eigen::Vector3d(0.03, 0.03, 0.02);
  c.disturbances.gust.correlation_time_s = 1.0;
  c.disturbances.noise.enabled = true;
  c.disturbances.interaction.enabled = true;
  c.disturbances.impulses.clear();
  return c;
}

void MissionConfig::validate() const {
  if (name.empty()) fail("name", "must not be empty; give the scenario a name");
  if (const std::string problem = printable_name_problem(name); !problem.empty()) fail("name", problem);
  if (semantics != GuardSemantics::kContinuous && semantics != GuardSemantics::kSampled) {
    fail("semantics", "must be continuous or sampled");
  }
  positive("end_time_s", end_time_s, "s");
  non_negative("terminal_dwell_s", terminal_dwell_s, "s");
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const TimedInput& in = inputs[i];
    const std::string key = "inputs[" + std::to_string(i) + "]";
    non_negative(key + ".time_s", in.time_s, "s");
    const bool counted = in.command == MissionCommand::kSensorDropout || in.command == MissionCommand::kPush;
    if (counted && in.ticks < 1) fail(key + ".ticks", "must be ≥ 1 control ticks for dropout and push");
    if (in.command == MissionCommand::kPush && !in.force_n.allFinite()) fail(key + ".force_n", "must be finite [N]");
  }
  positive("output_period_s", output_period_s, "s");
  require("solver.relative_tolerance", relative_tolerance, Edge::kOpen, 0.0, Edge::kOpen, 1.0, "");
  positive("solver.absolute_tolerance", absolute_tolerance);

  positive("motors.time_constant_s", motor_time_constant_s, "s");
  positive("motors.max_thrust_n", max_thrust_n, "N");

  check_unit("units.female", female, max_thrust_n);
  check_unit("units.male", male, max_thrust_n);

  const ControllerConfig& k = controllers;
  positive("controllers.control_period_s", k.control_period_s, "s");
  positive("controllers.position_period_s", k.position_period_s, "s");
  const double ratio = k.position_period_s / k.control_period_s;
  const double whole = std::round(ratio);
  if (whole < 1.0 || std::abs(k.position_period_s - whole * k.control_period_s) > 1e-9 * k.position_period_s) {
    const double below = std::max(1.0, std::floor(ratio)) * k.control_period_s;
    const double above = std::max(1.0, std::ceil(ratio)) * k.control_period_s;
    fail("controllers.position_period_s",
         "must be a whole multiple of controllers.control_period_s (" + number(k.control_period_s) + " s), got " +
             number(k.position_period_s) + " s = " + rounded(ratio) + " control periods; use e.g. " + rounded(below) +
             (above != below ? " or " + rounded(above) : std::string()) + " s");
  }
  check_pid("controllers.unit.position", k.unit.position);
  check_lqi("controllers.unit.attitude", k.unit.attitude);
  require("controllers.unit.max_target_tilt_rad", k.unit.max_target_tilt_rad, Edge::kOpen, 0.0, Edge::kOpen,
          0.5 * std::numbers::pi, "rad");
  for (Eigen::Index i = 0; i < 3; ++i) {
    positive(element("controllers.unit.attitude_integral_limit_rad_s", i), k.unit.attitude_integral_limit_rad_s[i],
             "rad s");
  }
  check_pid("controllers.assembled.position", k.assembled.position);
  check_pid("controllers.assembled.attitude", k.assembled.attitude);
  non_negative("controllers.assembled.pseudo_inverse_tolerance", k.assembled.pseudo_inverse_tolerance);
  positive("controllers.transition.rate_per_cycle", k.transition.rate_per_cycle, "per cycle");
  positive("controllers.transition.cycle_s", k.transition_cycle_s, "s");
  require("controllers.transition.settle_weight", k.transition_settle_weight, Edge::kOpen, 0.0, Edge::kOpen, 1.0, "");

  const DisturbanceConfig& d = disturbances;
  finite("disturbances.gust.scale", d.gust.scale);
  finite_entries("disturbances.gust.mean_n", d.gust.mean_n, "N");
  non_negative_entries("disturbances.gust.sigma_n", d.gust.sigma_n, "N");
  positive("disturbances.gust.correlation_time_s", d.gust.correlation_time_s, "s");
  try {
    trady::validate(d.gust);
  } catch (const std::invalid_argument& e) {
    fail("disturbances.gust", e.what());
  }
  non_negative("disturbances.noise.scale", d.noise.scale);
  non_negative("disturbances.noise.position_sigma_m", d.noise.position_sigma_m, "m");
  non_negative("disturbances.noise.velocity_sigma_mps", d.noise.velocity_sigma_mps, "m/s");
  non_negative("disturbances.noise.attitude_sigma_rad", d.noise.attitude_sigma_rad, "rad");
  non_negative("disturbances.noise.angular_rate_sigma_radps", d.noise.angular_rate_sigma_radps, "rad/s");
  try {
    trady::validate(d.noise);
  } catch (const std::invalid_argument& e) {
    fail("disturbances.noise", e.what());
  }
  finite("disturbances.interaction.scale", d.interaction.scale);
  finite("disturbances.interaction.gain_n", d.interaction.gain_n, "N");
  positive("disturbances.interaction.range_m", d.interaction.range_m, "m");
  positive("disturbances.interaction.softening_m", d.interaction.softening_m, "m");
  try {
    trady::validate(d.interaction);
  } catch (const std::invalid_argument& e) {
    fail("disturbances.interaction", e.what());
  }
  for (std::size_t i = 0; i < d.impulses.size(); ++i) {
    const std::string key = "disturbances.impulses[" + std::to_string(i) + "]";
    non_negative(key + ".time_s", d.impulses[i].time_s, "s");
    positive(key + ".duration_s", d.impulses[i].duration_s, "s");
    finite_entries(key + ".force_n", d.impulses[i].force_n, "N");
  }

  check_tolerances(tolerances);
  const double standby = tolerances.alignment.target_position_m.x();
  const double docked = tolerances.docking.target_position_m.x();

  const MechanismConfig& m = mechanism;
  positive("mechanism.drogue_radius_m", m.drogue_radius_m, "m");
  positive("mechanism.capture_radius_m", m.capture_radius_m, "m");
  if (!(m.capture_radius_m < m.drogue_radius_m)) {
    fail("mechanism.capture_radius_m", "must be < mechanism.drogue_radius_m (" + number(m.drogue_radius_m) +
                                           " m), got " + number(m.capture_radius_m) + " m");
  }
  positive("mechanism.drogue_depth_m", m.drogue_depth_m, "m");
  positive("mechanism.guidance_stiffness_n_per_m", m.guidance_stiffness_n_per_m, "N/m");
  non_negative("mechanism.guidance_damping_n_s_per_m", m.guidance_damping_n_s_per_m, "N s/m");
  positive("mechanism.magnet_force_n", m.magnet_force_n, "N");
  positive("mechanism.magnet_range_m", m.magnet_range_m, "m");
  positive("mechanism.seat_stiffness_n_per_m", m.seat_stiffness_n_per_m, "N/m");
  non_negative("mechanism.seat_damping_n_s_per_m", m.seat_damping_n_s_per_m, "N s/m");
  positive("mechanism.magnet_time_s", m.magnet_time_s, "s");
  positive("mechanism.pegs_time_s", m.pegs_time_s, "s");

  const TimelineConfig& tl = timeline;
  non_negative("timeline.assemble_at_s", tl.assemble_at_s, "s");
  positive("timeline.approach_speed_mps", tl.approach_speed_mps, "m/s");
  non_negative("timeline.hold_s", tl.hold_s, "s");
  positive("timeline.separation_speed_mps", tl.separation_speed_mps, "m/s");
  if (!(tl.separation_distance_m > docked && tl.separation_distance_m <= standby)) {
    fail("timeline.separation_distance_m",
         "must be in (tolerances.docked_distance_m, tolerances.standby_distance_m] = (" + number(docked) + ", " +
             number(standby) + "] m, got " + number(tl.separation_distance_m) + " m");
  }

  const SafetyConfig& s = safety;
  finite("safety.floor_m", s.floor_m, "m");
  finite("safety.ceiling_m", s.ceiling_m, "m");
  if (!(s.ceiling_m > s.floor_m)) {
    fail("safety.ceiling_m",
         "must be > safety.floor_m (" + number(s.floor_m) + " m), got " + number(s.ceiling_m) + " m");
  }
  require("safety.max_tilt_rad", s.max_tilt_rad, Edge::kOpen, 0.0, Edge::kOpen, 0.5 * std::numbers::pi, "rad");
  positive("safety.min_separation_m", s.min_separation_m, "m");
  if (!(s.min_separation_m < docked)) {
    fail("safety.min_separation_m", "must be < tolerances.docked_distance_m (" + number(docked) + " m), got " +
                                        number(s.min_separation_m) +
                                        " m: otherwise the units would collide before they dock");
  }
  positive("safety.standby_timeout_s", s.standby_timeout_s, "s");
  positive("safety.approach_timeout_s", s.approach_timeout_s, "s");
  positive("safety.docking_timeout_s", s.docking_timeout_s, "s");
  const double actuation_s = std::max(m.magnet_time_s, m.pegs_time_s);
  if (!(s.docking_timeout_s > actuation_s)) {
    fail("safety.docking_timeout_s",
         "must be > max(mechanism.magnet_time_s, mechanism.pegs_time_s) = " + number(actuation_s) + " s, got " +
             number(s.docking_timeout_s) + " s: the mechanism could never finish in time");
  }
  positive("safety.assembly_timeout_s", s.assembly_timeout_s, "s");
  positive("safety.separation_timeout_s", s.separation_timeout_s, "s");
  positive("safety.abort_descent_mps", s.abort_descent_mps, "m/s");
  finite("safety.abort_altitude_m", s.abort_altitude_m, "m");
  if (!(s.abort_altitude_m > s.floor_m && s.abort_altitude_m < s.ceiling_m)) {
    fail("safety.abort_altitude_m", "must be in (safety.floor_m, safety.ceiling_m) = (" + number(s.floor_m) + ", " +
                                        number(s.ceiling_m) + ") m, got " + number(s.abort_altitude_m) + " m");
  }
  positive("safety.abort_retreat_m", s.abort_retreat_m, "m");
  for (const auto& [key, unit] : {std::pair{"units.female", &female}, std::pair{"units.male", &male}}) {
    const double z = unit->start_position_m.z();
    if (!(z > s.floor_m && z < s.ceiling_m)) {
      fail(std::string(key) + ".start_position_m",
           "the unit would start at z = " + number(z) + " m, outside (safety.floor_m, safety.ceiling_m) = (" +
               number(s.floor_m) + ", " + number(s.ceiling_m) + ") m; start between the floor and the ceiling");
    }
  }
}

}  // namespace trady
