#include "trady/scenarios/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include "trady/automata/text_format.hpp"
#include "trady/scenarios/yaml_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <initializer_list>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <system_error>
#include <utility>
#include <vector>

namespace trady {
namespace {

using Entry = YamlEntry;
using Entries = YamlEntries;

/// Reads one scenario text into a MissionConfig, remembering where every key was written.
class Parser : public YamlReader {
 public:
  explicit Parser(std::string source) : YamlReader(std::move(source)) {}

  MissionConfig parse(std::string_view yaml_text, const MissionConfig& base);

 private:
  MissionCommand mission_command(const Entry& entry) const;
  template <int N>
  Eigen::Matrix<double, N, 1> vector(const Entry& entry);
  Eigen::VectorXd vector3(const Entry& entry) { return vector<3>(entry); }
  std::optional<Eigen::VectorXd> optional_vector3(const Entry& entry);
  Eigen::Matrix3d matrix3(const Entry& entry);

  using YamlReader::read;
  template <int N>
  void read(const Entries& entries, std::string_view key, Eigen::Matrix<double, N, 1>& out) {
    if (const Entry* e = find(entries, key)) out = vector<N>(*e);
  }
  /// A key naming one of `choices` (by to_string(choice)); `expected` explains them for the error.
  template <class Choice>
  void read(const Entries& entries, std::string_view key, Choice& out, std::initializer_list<Choice> choices,
            const std::string& expected) {
    const Entry* e = find(entries, key);
    if (!e) return;
    const std::string v = text(*e);
    for (const Choice choice : choices) {
      if (v == to_string(choice)) {
        out = choice;
        return;
      }
    }
    fail(*e, "expected " + expected + ", got '" + v + "'");
  }

  void unit(const Entry& entry, UnitConfig& unit, double max_thrust_n);
  void rotors(const Entry& entry, RotorConfiguration& rotors, double max_thrust_n);
  void pid(const Entry& entry, PidGains& gains);
  void controllers(const Entry& entry, ControllerConfig& config);
  void disturbances(const Entry& entry, DisturbanceConfig& config);
  void tolerances(const Entry& entry, DockingTolerances& tolerances);
  void mechanism(const Entry& entry, MechanismConfig& config);
  void timeline(const Entry& entry, TimelineConfig& config);
  void safety(const Entry& entry, SafetyConfig& config);

  /// Reports a validate() complaint at the line of the key it names.
  [[noreturn]] void fail_validation(const std::string& message) const;
};

MissionCommand Parser::mission_command(const Entry& entry) const {
  const std::string v = text(entry);
  for (const auto& [name, command] : kMissionCommandNames) {
    if (v == name) return command;
  }
  fail(entry, "unknown command '" + v + "'; expected one of " + std::string(kMissionCommands));
}

template <int N>
Eigen::Matrix<double, N, 1> Parser::vector(const Entry& entry) {
  const std::vector<Entry> items = list(entry, N, "numbers");
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i) v[i] = number(items[static_cast<std::size_t>(i)]);
  return v;
}

std::optional<Eigen::VectorXd> Parser::optional_vector3(const Entry& entry) {
  if (entry.value.IsDefined() && entry.value.IsNull()) return std::nullopt;
  if (!entry.value.IsSequence() || entry.value.size() != 3) {
    fail(entry, "expected a list of 3 numbers, or null for no limit, got " + describe(entry.value));
  }
  return Eigen::VectorXd(vector<3>(entry));
}

Eigen::Matrix3d Parser::matrix3(const Entry& entry) {
  const std::string expected = "expected a 3x3 list of lists of numbers, or a list of 3 numbers (the diagonal), got ";
  if (!entry.value.IsSequence() || entry.value.size() != 3) fail(entry, expected + describe(entry.value));
  bool all_scalars = true;
  bool all_lists = true;
  for (std::size_t i = 0; i < 3; ++i) {
    all_scalars = all_scalars && entry.value[i].IsScalar();
    all_lists = all_lists && entry.value[i].IsSequence();
  }
  if (all_scalars) return vector<3>(entry).asDiagonal();
  if (!all_lists) fail(entry, expected + "a mix of numbers and lists");
  const std::vector<Entry> rows = list(entry, 3, "rows");
  Eigen::Matrix3d m;
  for (int r = 0; r < 3; ++r) m.row(r) = vector<3>(rows[static_cast<std::size_t>(r)]).transpose();
  return m;
}

void Parser::unit(const Entry& entry, UnitConfig& unit, double max_thrust_n) {
  const Entries m = map(entry, {"mass_kg", "inertia_kgm2", "center_of_mass_m", "rotors", "mass_scale", "inertia_scale",
                                "efficiency", "position_bias_m", "start_position_m", "start_yaw_rad"});
  read(m, "mass_kg", unit.model.body.mass_kg);
  if (const Entry* e = find(m, "inertia_kgm2")) unit.model.body.inertia_kgm2 = matrix3(*e);
  read(m, "center_of_mass_m", unit.model.body.center_of_mass_m);
  if (const Entry* e = find(m, "rotors")) rotors(*e, unit.model.rotors, max_thrust_n);
  read(m, "mass_scale", unit.mass_scale);
  read(m, "inertia_scale", unit.inertia_scale);
  read(m, "efficiency", unit.efficiency);
  read(m, "position_bias_m", unit.position_bias_m);
  read(m, "start_position_m", unit.start_position_m);
  read(m, "start_yaw_rad", unit.start_yaw_rad);
}

void Parser::rotors(const Entry& entry, RotorConfiguration& rotors, double max_thrust_n) {
  const Entries m = map(entry, {"positions_m", "alpha_rad", "beta_rad", "directions", "spins", "counter_torque_m"});
  if (m.empty()) return;
  // Start from the base's rotors; the keys given replace their lists. The base's directions are kept
  // bit for bit unless alpha_rad, beta_rad or directions is given (a direction passed through its
  // angles and back can differ in its last bit).
  std::vector<Eigen::Vector3d> positions;
  std::vector<Eigen::Vector3d> directions;
  std::vector<int> spins;
  for (const Rotor& rotor : rotors.rotors()) {
    positions.push_back(rotor.position_m);
    directions.push_back(rotor.direction);
    spins.push_back(rotor.spin);
  }
  double sigma = rotors.counter_torque_coefficient_m();
  std::size_t n = positions.size();
  if (const Entry* e = find(m, "positions_m")) {
    const std::vector<Entry> items = list(*e, std::nullopt, "positions [x, y, z] (one per rotor)");
    if (items.empty()) fail(*e, "expected a list of positions [x, y, z] (one per rotor), got an empty list");
    positions.clear();
    for (const Entry& item : items) positions.push_back(vector<3>(item));
    n = positions.size();
  }
  const auto per_rotor = [&](std::string_view key, auto& values, const std::string& items, auto read_one) {
    if (const Entry* e = find(m, key)) {
      const std::vector<Entry> list_items = list(*e, n, items + " (one per rotor of positions_m)");
      values.clear();
      for (const Entry& item : list_items) values.push_back(read_one(item));
    } else if (values.size() != n) {
      fail(entry, "positions_m lists " + std::to_string(n) + " rotors but " + std::string(key) + " keeps the " +
                      std::to_string(values.size()) + " of the base configuration; give " + std::string(key) +
                      " for every rotor");
    }
  };
  const auto read_number = [&](const Entry& item) { return number(item); };
  const Entry* given_directions = find(m, "directions");
  const bool angles_given = find(m, "alpha_rad") != nullptr || find(m, "beta_rad") != nullptr;
  if (given_directions != nullptr && angles_given) {
    fail(*given_directions,
         "give the thrust directions either as directions or as alpha_rad and beta_rad, not both; remove one");
  }
  if (given_directions != nullptr) {
    // Unit vectors as written by to_yaml() come back bit for bit (RotorConfiguration keeps a
    // direction that is unit within 4 ulp); any other non-zero vector is normalised.
    per_rotor("directions", directions, "directions [x, y, z]", [&](const Entry& item) { return vector<3>(item); });
  } else if (angles_given || directions.size() != n) {
    // An angle list that is not given is the base's, from its directions.
    std::vector<double> alpha;
    std::vector<double> beta;
    for (const Eigen::Vector3d& u : directions) {
      const Eigen::Vector2d angles = rotor_angles(u);
      alpha.push_back(angles[0]);
      beta.push_back(angles[1]);
    }
    per_rotor("alpha_rad", alpha, "numbers", read_number);
    per_rotor("beta_rad", beta, "numbers", read_number);
    directions.clear();
    for (std::size_t i = 0; i < n; ++i) directions.push_back(rotor_direction(alpha[i], beta[i]));
  }
  per_rotor("spins", spins, "numbers", [&](const Entry& item) {
    int spin = 0;
    if (!item.value.IsScalar() || !YAML::convert<int>::decode(item.value, spin) || (spin != 1 && spin != -1)) {
      fail(item, "expected 1 or -1 (the sense of rotation about the thrust direction), got " + describe(item.value));
    }
    return spin;
  });
  read(m, "counter_torque_m", sigma);
  std::vector<Rotor> built(n);
  for (std::size_t i = 0; i < n; ++i) built[i] = Rotor{positions[i], directions[i], spins[i]};
  // An invalid motors.max_thrust_n is reported by validate(); keep the base's λ_max here meanwhile.
  const double lambda_max = std::isfinite(max_thrust_n) && max_thrust_n > 0.0 ? max_thrust_n : rotors.max_thrust_n();
  try {
    rotors = RotorConfiguration(std::move(built), sigma, lambda_max);
  } catch (const std::invalid_argument& e) {
    fail(entry, e.what());
  }
}

void Parser::pid(const Entry& entry, PidGains& gains) {
  const Entries m = map(entry, {"kp", "ki", "kd", "integral_limit", "output_limit"});
  if (const Entry* e = find(m, "kp")) gains.kp = vector3(*e);
  if (const Entry* e = find(m, "ki")) gains.ki = vector3(*e);
  if (const Entry* e = find(m, "kd")) gains.kd = vector3(*e);
  if (const Entry* e = find(m, "integral_limit")) gains.integral_limit = optional_vector3(*e);
  if (const Entry* e = find(m, "output_limit")) gains.output_limit = optional_vector3(*e);
}

void Parser::controllers(const Entry& entry, ControllerConfig& c) {
  const Entries m =
      map(entry, {"control_period_s", "position_period_s", "unit", "assembled", "transition", "carry_over"});
  read(m, "control_period_s", c.control_period_s);
  read(m, "position_period_s", c.position_period_s);
  if (const Entry* e = find(m, "unit")) {
    const Entries u =
        map(*e, {"position", "attitude", "max_target_tilt_rad", "attitude_integral_limit_rad_s", "z_allocation"});
    if (const Entry* p = find(u, "position")) pid(*p, c.unit.position);
    if (const Entry* a = find(u, "attitude")) {
      const Entries w = map(*a, {"angle", "rate", "integral", "input", "force"});
      read(w, "angle", c.unit.attitude.angle);
      read(w, "rate", c.unit.attitude.rate);
      read(w, "integral", c.unit.attitude.integral);
      read(w, "input", c.unit.attitude.input);
      read(w, "force", c.unit.attitude.force);
    }
    read(u, "max_target_tilt_rad", c.unit.max_target_tilt_rad);
    read(u, "attitude_integral_limit_rad_s", c.unit.attitude_integral_limit_rad_s);
    read(u, "z_allocation", c.unit.z_allocation, {UnitZAllocation::kEquation, UnitZAllocation::kAsFlown},
         "equation (λ_z = f_z/(m g) λ_s, equation:lambda_z) or as_flown (Σλ_z = f_z, the rotors' tilt ignored)");
  }
  if (const Entry* e = find(m, "assembled")) {
    const Entries a = map(*e, {"position", "attitude", "pseudo_inverse_tolerance"});
    if (const Entry* p = find(a, "position")) pid(*p, c.assembled.position);
    if (const Entry* p = find(a, "attitude")) pid(*p, c.assembled.attitude);
    read(a, "pseudo_inverse_tolerance", c.assembled.pseudo_inverse_tolerance);
  }
  if (const Entry* e = find(m, "transition")) {
    const Entries t = map(*e, {"enabled", "rate_per_cycle", "cycle_s", "settle_weight"});
    read(t, "enabled", c.transition.enabled);
    read(t, "rate_per_cycle", c.transition.rate_per_cycle);
    read(t, "cycle_s", c.transition_cycle_s);
    read(t, "settle_weight", c.transition_settle_weight);
  }
  if (const Entry* e = find(m, "carry_over")) {
    const Entries k = map(*e, {"rule", "position", "attitude"});
    read(k, "rule", c.carry_over.rule, {CarryOverRule::kOurs, CarryOverRule::kMakers},
         "ours (the position integral term as an acceleration, the attitude one if enabled) or makers (only the "
         "z error integral, times the new z gain)");
    read(k, "position", c.carry_over.position);
    read(k, "attitude", c.carry_over.attitude);
  }
}

void Parser::disturbances(const Entry& entry, DisturbanceConfig& d) {
  const Entries m = map(entry, {"gust", "noise", "interaction", "impulses"});
  if (const Entry* e = find(m, "gust")) {
    const Entries g = map(*e, {"enabled", "scale", "mean_n", "sigma_n", "correlation_time_s"});
    read(g, "enabled", d.gust.enabled);
    read(g, "scale", d.gust.scale);
    read(g, "mean_n", d.gust.mean_n);
    read(g, "sigma_n", d.gust.sigma_n);
    read(g, "correlation_time_s", d.gust.correlation_time_s);
  }
  if (const Entry* e = find(m, "noise")) {
    const Entries n = map(*e, {"enabled", "scale", "position_sigma_m", "velocity_sigma_mps", "attitude_sigma_rad",
                               "angular_rate_sigma_radps"});
    read(n, "enabled", d.noise.enabled);
    read(n, "scale", d.noise.scale);
    read(n, "position_sigma_m", d.noise.position_sigma_m);
    read(n, "velocity_sigma_mps", d.noise.velocity_sigma_mps);
    read(n, "attitude_sigma_rad", d.noise.attitude_sigma_rad);
    read(n, "angular_rate_sigma_radps", d.noise.angular_rate_sigma_radps);
  }
  if (const Entry* e = find(m, "interaction")) {
    const Entries i = map(*e, {"enabled", "scale", "gain_n", "range_m", "softening_m"});
    read(i, "enabled", d.interaction.enabled);
    read(i, "scale", d.interaction.scale);
    read(i, "gain_n", d.interaction.gain_n);
    read(i, "range_m", d.interaction.range_m);
    read(i, "softening_m", d.interaction.softening_m);
  }
  if (const Entry* e = find(m, "impulses")) {
    // The list replaces the base's impulses; keys missing in an item keep GustImpulse's defaults.
    d.impulses.clear();
    if (e->value.IsNull()) return;
    for (const Entry& item : list(*e, std::nullopt, "impulses {time_s, duration_s, unit, force_n}")) {
      const Entries k = map(item, {"time_s", "duration_s", "unit", "force_n"});
      GustImpulse impulse;
      read(k, "time_s", impulse.time_s);
      read(k, "duration_s", impulse.duration_s);
      if (const Entry* u = find(k, "unit")) {
        const std::string which = text(*u);
        if (which != "female" && which != "male") fail(*u, "expected female or male, got '" + which + "'");
        impulse.on_male = which == "male";
      }
      read(k, "force_n", impulse.force_n);
      d.impulses.push_back(impulse);
    }
  }
}

void Parser::tolerances(const Entry& entry, DockingTolerances& t) {
  const Entries m = map(entry, {"standby_distance_m", "docked_distance_m", "alignment", "docking"});
  // The standby and docked distances are the x targets of #1 and #2 (DockingTolerances::paper).
  read(m, "standby_distance_m", t.alignment.target_position_m.x());
  read(m, "docked_distance_m", t.docking.target_position_m.x());
  if (const Entry* e = find(m, "alignment")) {
    const Entries a = map(*e, {"y_m", "z_m", "yaw_rad"});
    read(a, "y_m", t.alignment.half_width_m.y());
    read(a, "z_m", t.alignment.half_width_m.z());
    read(a, "yaw_rad", t.alignment.yaw_half_width_rad);
  }
  if (const Entry* e = find(m, "docking")) {
    const Entries d = map(*e, {"x_m", "y_m", "z_m", "yaw_rad"});
    read(d, "x_m", t.docking.half_width_m.x());
    read(d, "y_m", t.docking.half_width_m.y());
    read(d, "z_m", t.docking.half_width_m.z());
    read(d, "yaw_rad", t.docking.yaw_half_width_rad);
  }
}

void Parser::mechanism(const Entry& entry, MechanismConfig& c) {
  const Entries m = map(entry, {"drogue_radius_m", "capture_radius_m", "drogue_depth_m", "guidance_stiffness_n_per_m",
                                "guidance_damping_n_s_per_m", "magnet_force_n", "magnet_range_m",
                                "seat_stiffness_n_per_m", "seat_damping_n_s_per_m", "magnet_time_s", "pegs_time_s"});
  read(m, "drogue_radius_m", c.drogue_radius_m);
  read(m, "capture_radius_m", c.capture_radius_m);
  read(m, "drogue_depth_m", c.drogue_depth_m);
  read(m, "guidance_stiffness_n_per_m", c.guidance_stiffness_n_per_m);
  read(m, "guidance_damping_n_s_per_m", c.guidance_damping_n_s_per_m);
  read(m, "magnet_force_n", c.magnet_force_n);
  read(m, "magnet_range_m", c.magnet_range_m);
  read(m, "seat_stiffness_n_per_m", c.seat_stiffness_n_per_m);
  read(m, "seat_damping_n_s_per_m", c.seat_damping_n_s_per_m);
  read(m, "magnet_time_s", c.magnet_time_s);
  read(m, "pegs_time_s", c.pegs_time_s);
}

void Parser::timeline(const Entry& entry, TimelineConfig& c) {
  const Entries m =
      map(entry, {"assemble_at_s", "approach_speed_mps", "hold_s", "separation_speed_mps", "separation_distance_m"});
  read(m, "assemble_at_s", c.assemble_at_s);
  read(m, "approach_speed_mps", c.approach_speed_mps);
  read(m, "hold_s", c.hold_s);
  read(m, "separation_speed_mps", c.separation_speed_mps);
  read(m, "separation_distance_m", c.separation_distance_m);
}

void Parser::safety(const Entry& entry, SafetyConfig& c) {
  const Entries m = map(entry, {"floor_m", "ceiling_m", "max_tilt_rad", "min_separation_m", "standby_timeout_s",
                                "approach_timeout_s", "docking_timeout_s", "assembly_timeout_s", "separation_timeout_s",
                                "abort_descent_mps", "abort_altitude_m", "abort_retreat_m"});
  read(m, "floor_m", c.floor_m);
  read(m, "ceiling_m", c.ceiling_m);
  read(m, "max_tilt_rad", c.max_tilt_rad);
  read(m, "min_separation_m", c.min_separation_m);
  read(m, "standby_timeout_s", c.standby_timeout_s);
  read(m, "approach_timeout_s", c.approach_timeout_s);
  read(m, "docking_timeout_s", c.docking_timeout_s);
  read(m, "assembly_timeout_s", c.assembly_timeout_s);
  read(m, "separation_timeout_s", c.separation_timeout_s);
  read(m, "abort_descent_mps", c.abort_descent_mps);
  read(m, "abort_altitude_m", c.abort_altitude_m);
  read(m, "abort_retreat_m", c.abort_retreat_m);
}

void Parser::fail_validation(const std::string& message) const {
  // validate() writes "<key>: <problem>".
  std::string key;
  std::string problem = message;
  const auto colon = message.find(": ");
  if (colon != std::string::npos && colon > 0 &&
      std::all_of(message.begin(), message.begin() + static_cast<std::ptrdiff_t>(colon),
                  [](char c) { return is_key_char(c) || c == '[' || c == ']'; })) {
    key = message.substr(0, colon);
    problem = message.substr(colon + 2);
  }
  // Where to point: the key itself; else the longest key of this file that the problem mentions
  // (a cross-field check such as "must be > max(mechanism.magnet_time_s, …)"); else the nearest parent.
  const YAML::Mark* where = nullptr;
  if (const auto it = marks_.find(key); !key.empty() && it != marks_.end()) where = &it->second;
  if (!where) {
    std::size_t longest = 0;
    for (const auto& [path, mark] : marks_) {
      if (path.size() <= longest) continue;
      for (auto at = problem.find(path); at != std::string::npos; at = problem.find(path, at + 1)) {
        const std::size_t end = at + path.size();
        const bool starts = at == 0 || !is_key_char(problem[at - 1]);
        const bool ends = end == problem.size() || !(is_key_char(problem[end]) || problem[end] == '[');
        if (starts && ends) {
          where = &mark;
          longest = path.size();
          break;
        }
      }
    }
  }
  for (std::string path = parent_path(key); !where && !path.empty(); path = parent_path(path)) {
    if (const auto it = marks_.find(path); it != marks_.end()) where = &it->second;
  }
  fail(where ? *where : YAML::Mark::null_mark(), key, problem);
}

MissionConfig Parser::parse(std::string_view yaml_text, const MissionConfig& base) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml_text));
  } catch (const YAML::Exception& e) {
    fail(e.mark, "",
         "YAML syntax error: " + e.msg + "; expected well-formed YAML (check indentation, brackets and quotes)");
  }
  MissionConfig c = base;
  const Entry top{root, root.Mark(), ""};
  if (root.IsDefined() && !root.IsNull() && !root.IsMap()) {
    fail(top, "expected a map of scenario keys (name, seed, units, controllers, …), got " + describe(root));
  }
  const Entries m =
      map(top, {"name", "seed", "semantics", "end_time_s", "terminal_dwell_s", "output_period_s", "solver", "units",
                "motors", "controllers", "disturbances", "tolerances", "mechanism", "timeline", "safety", "inputs"});
  if (const Entry* e = find(m, "name")) c.name = text(*e);
  if (const Entry* e = find(m, "seed")) c.seed = whole_number(*e);
  if (const Entry* e = find(m, "semantics")) {
    const std::string s = text(*e);
    if (s == "continuous") {
      c.semantics = GuardSemantics::kContinuous;
    } else if (s == "sampled") {
      c.semantics = GuardSemantics::kSampled;
    } else {
      fail(*e,
           "expected continuous (guards located by rootfinding) or sampled (guards checked at the 40 Hz ticks), "
           "got '" +
               s + "'");
    }
  }
  read(m, "end_time_s", c.end_time_s);
  read(m, "terminal_dwell_s", c.terminal_dwell_s);
  read(m, "output_period_s", c.output_period_s);
  if (const Entry* e = find(m, "solver")) {
    const Entries s = map(*e, {"method", "relative_tolerance", "absolute_tolerance"});
    if (const Entry* method = find(s, "method")) {
      const std::string v = text(*method);
      if (const auto integrator = parse_integrator(v)) {
        c.integrator = *integrator;
      } else {
        fail(*method, "expected one of " + integrator_names() +
                          " (CVODE's multistep methods, or an explicit Runge–Kutta table of ARKODE), got '" + v + "'");
      }
    }
    read(s, "relative_tolerance", c.relative_tolerance);
    read(s, "absolute_tolerance", c.absolute_tolerance);
  }
  if (const Entry* e = find(m, "motors")) {
    const Entries s = map(*e, {"time_constant_s", "max_thrust_n"});
    read(s, "time_constant_s", c.motor_time_constant_s);
    read(s, "max_thrust_n", c.max_thrust_n);
    // λ_max lives in the rotor models too: keep them in step (units.*.rotors below use it as well).
    if (find(s, "max_thrust_n") && std::isfinite(c.max_thrust_n) && c.max_thrust_n > 0.0) {
      for (UnitConfig* u : {&c.female, &c.male}) {
        const RotorConfiguration& r = u->model.rotors;
        u->model.rotors = RotorConfiguration(r.rotors(), r.counter_torque_coefficient_m(), c.max_thrust_n);
      }
    }
  }
  if (const Entry* e = find(m, "units")) {
    const Entries u = map(*e, {"female", "male"});
    if (const Entry* f = find(u, "female")) unit(*f, c.female, c.max_thrust_n);
    if (const Entry* f = find(u, "male")) unit(*f, c.male, c.max_thrust_n);
  }
  if (const Entry* e = find(m, "controllers")) controllers(*e, c.controllers);
  if (const Entry* e = find(m, "disturbances")) disturbances(*e, c.disturbances);
  if (const Entry* e = find(m, "tolerances")) tolerances(*e, c.tolerances);
  if (const Entry* e = find(m, "mechanism")) mechanism(*e, c.mechanism);
  if (const Entry* e = find(m, "timeline")) timeline(*e, c.timeline);
  if (const Entry* e = find(m, "safety")) safety(*e, c.safety);
  if (const Entry* e = find(m, "inputs")) {
    // The list replaces the base's inputs.
    c.inputs.clear();
    if (!e->value.IsNull()) {
      for (const Entry& item : list(*e, std::nullopt, "inputs {time_s, command, ticks, unit, force_n}")) {
        const Entries k = map(item, {"time_s", "command", "ticks", "unit", "force_n"});
        TimedInput in;
        read(k, "time_s", in.time_s);
        if (const Entry* cmd = find(k, "command")) {
          in.command = mission_command(*cmd);
        } else {
          fail(item, "missing key 'command'; expected one of " + std::string(kMissionCommands));
        }
        if (const Entry* t = find(k, "ticks")) in.ticks = static_cast<long>(whole_number(*t));
        if (const Entry* u = find(k, "unit")) {
          const std::string which = text(*u);
          if (which != "female" && which != "male") fail(*u, "expected female or male, got '" + which + "'");
          in.on_male = which == "male";
        }
        read(k, "force_n", in.force_n);
        c.inputs.push_back(in);
      }
    }
  }

  try {
    c.validate();
  } catch (const std::invalid_argument& e) {
    fail_validation(e.what());
  }
  return c;
}

// ---- writing ----

/// format_number() (the shortest text that reads back as the same double), with YAML's spellings of
/// NaN and the infinities.
std::string yaml_number(double v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0.0 ? ".inf" : "-.inf";
  return format_number(v);
}

std::string yaml_list(const Eigen::Ref<const Eigen::VectorXd>& v) {
  std::string text = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) text += (i > 0 ? ", " : "") + yaml_number(v[i]);
  return text + "]";
}

std::string yaml_optional_list(const std::optional<Eigen::VectorXd>& v) { return v ? yaml_list(*v) : "null"; }

std::string yaml_bool(bool b) { return b ? "true" : "false"; }

std::string yaml_quoted(const std::string& s) {
  std::string text = "\"";
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') {
      text += '\\';
      text += ch;
    } else if (c < 0x20 || c == 0x7f) {
      constexpr char kHex[] = "0123456789abcdef";
      text += "\\x";
      text += kHex[c >> 4];
      text += kHex[c & 0xf];
    } else {
      text += ch;
    }
  }
  return text + "\"";
}

/// Block maps, one key per line, lists in flow style.
class YamlWriter {
 public:
  void open(std::string_view key) {
    line(key, "");
    indent_ += 2;
  }
  void close() { indent_ -= 2; }
  void value(std::string_view key, const std::string& text) { line(key, " " + text); }
  void value(std::string_view key, double v) { value(key, yaml_number(v)); }
  /// "- text", an item of the list opened last.
  void item(const std::string& text) { out_ += pad() + "- " + text + "\n"; }
  void comment(std::string_view text) { out_ += pad() + "# " + std::string(text) + "\n"; }
  [[nodiscard]] const std::string& str() const { return out_; }

 private:
  [[nodiscard]] std::string pad() const { return std::string(static_cast<std::size_t>(indent_), ' '); }
  void line(std::string_view key, const std::string& rest) { out_ += pad() + std::string(key) + ":" + rest + "\n"; }
  std::string out_;
  int indent_ = 0;
};

void write_pid(YamlWriter& w, std::string_view key, const PidGains& g) {
  w.open(key);
  w.value("kp", yaml_list(g.kp));
  w.value("ki", yaml_list(g.ki));
  w.value("kd", yaml_list(g.kd));
  w.value("integral_limit", yaml_optional_list(g.integral_limit));
  w.value("output_limit", yaml_optional_list(g.output_limit));
  w.close();
}

void write_unit(YamlWriter& w, std::string_view key, const UnitConfig& u) {
  w.open(key);
  w.value("mass_kg", u.model.body.mass_kg);
  const Eigen::Matrix3d& inertia = u.model.body.inertia_kgm2;
  w.value("inertia_kgm2", "[" + yaml_list(inertia.row(0).transpose()) + ", " + yaml_list(inertia.row(1).transpose()) +
                              ", " + yaml_list(inertia.row(2).transpose()) + "]");
  w.value("center_of_mass_m", yaml_list(u.model.body.center_of_mass_m));
  w.open("rotors");
  const RotorConfiguration& r = u.model.rotors;
  std::string positions = "[";
  std::string directions = "[";
  Eigen::VectorXd alpha(r.size());
  Eigen::VectorXd beta(r.size());
  std::string spins = "[";
  for (int i = 0; i < r.size(); ++i) {
    const Eigen::Vector2d angles = rotor_angles(r.rotor(i).direction);
    alpha[i] = angles[0];
    beta[i] = angles[1];
    positions += (i > 0 ? ", " : "") + yaml_list(r.rotor(i).position_m);
    directions += (i > 0 ? ", " : "") + yaml_list(r.rotor(i).direction);
    spins += (i > 0 ? ", " : "") + std::to_string(r.rotor(i).spin);
  }
  w.value("positions_m", positions + "]");
  // The directions themselves, not their angles: sin and cos of acos and atan2 of a unit vector give
  // it back only to within an ulp or two, and the file must replay the run bit for bit. The angles
  // are there for the reader.
  w.comment("alpha_rad: " + yaml_list(alpha) + ", beta_rad: " + yaml_list(beta));
  w.value("directions", directions + "]");
  w.value("spins", spins + "]");
  w.value("counter_torque_m", r.counter_torque_coefficient_m());
  w.close();
  w.value("mass_scale", u.mass_scale);
  w.value("inertia_scale", u.inertia_scale);
  w.value("efficiency", yaml_list(u.efficiency));
  w.value("position_bias_m", yaml_list(u.position_bias_m));
  w.value("start_position_m", yaml_list(u.start_position_m));
  w.value("start_yaw_rad", u.start_yaw_rad);
  w.close();
}

}  // namespace

ScenarioError::ScenarioError(std::string file, int line, int column, std::string key, std::string problem)
    : std::invalid_argument(format_error(file, line, column, key, problem)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      key_(std::move(key)),
      problem_(std::move(problem)) {}

MissionConfig parse_scenario(std::string_view yaml_text, std::string_view source_name, const MissionConfig& base) {
  return Parser(std::string(source_name)).parse(yaml_text, base);
}

MissionConfig load_scenario(const std::filesystem::path& file, const MissionConfig& base) {
  const std::string name = file.string();
  const auto unreadable = [&](const std::string& reason) {
    return ScenarioError(
        name, 0, 0, "",
        "cannot read the scenario file: " + reason + "; expected a readable YAML file (check the path)");
  };
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec))
    throw unreadable(std::make_error_code(std::errc::is_a_directory).message());
  struct Closer {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  const std::unique_ptr<std::FILE, Closer> handle(std::fopen(name.c_str(), "rb"));
  if (!handle) throw unreadable(std::generic_category().message(errno));
  std::string text;
  char buffer[8192];
  std::size_t got = 0;
  while ((got = std::fread(buffer, 1, sizeof buffer, handle.get())) > 0) text.append(buffer, got);
  if (std::ferror(handle.get())) throw unreadable(std::generic_category().message(errno));
  return parse_scenario(text, name, base);
}

MissionConfig default_scenario() { return parse_scenario(default_scenario_text(), "<default>"); }

std::string to_yaml(const MissionConfig& c) {
  YamlWriter w;
  w.comment("trady mission scenario; every key is described in scenarios/default.yaml");
  w.value("name", yaml_quoted(c.name));
  w.value("seed", std::to_string(c.seed));
  w.value("semantics", std::string(to_string(c.semantics)));
  w.value("end_time_s", c.end_time_s);
  w.value("terminal_dwell_s", c.terminal_dwell_s);
  w.value("output_period_s", c.output_period_s);
  w.open("solver");
  w.value("method", std::string(to_string(c.integrator)));
  w.value("relative_tolerance", c.relative_tolerance);
  w.value("absolute_tolerance", c.absolute_tolerance);
  w.close();

  w.open("units");
  write_unit(w, "female", c.female);
  write_unit(w, "male", c.male);
  w.close();
  w.open("motors");
  w.value("time_constant_s", c.motor_time_constant_s);
  w.value("max_thrust_n", c.max_thrust_n);
  w.close();

  const ControllerConfig& k = c.controllers;
  w.open("controllers");
  w.value("control_period_s", k.control_period_s);
  w.value("position_period_s", k.position_period_s);
  w.open("unit");
  write_pid(w, "position", k.unit.position);
  w.open("attitude");
  w.value("angle", yaml_list(k.unit.attitude.angle));
  w.value("rate", yaml_list(k.unit.attitude.rate));
  w.value("integral", yaml_list(k.unit.attitude.integral));
  w.value("input", k.unit.attitude.input);
  w.value("force", yaml_list(k.unit.attitude.force));
  w.close();
  w.value("max_target_tilt_rad", k.unit.max_target_tilt_rad);
  w.value("attitude_integral_limit_rad_s", yaml_list(k.unit.attitude_integral_limit_rad_s));
  w.value("z_allocation", std::string(to_string(k.unit.z_allocation)));
  w.close();
  w.open("assembled");
  write_pid(w, "position", k.assembled.position);
  write_pid(w, "attitude", k.assembled.attitude);
  w.value("pseudo_inverse_tolerance", k.assembled.pseudo_inverse_tolerance);
  w.close();
  w.open("transition");
  w.value("enabled", yaml_bool(k.transition.enabled));
  w.value("rate_per_cycle", k.transition.rate_per_cycle);
  w.value("cycle_s", k.transition_cycle_s);
  w.value("settle_weight", k.transition_settle_weight);
  w.close();
  w.open("carry_over");
  w.value("rule", std::string(to_string(k.carry_over.rule)));
  w.value("position", yaml_bool(k.carry_over.position));
  w.value("attitude", yaml_bool(k.carry_over.attitude));
  w.close();
  w.close();

  const DisturbanceConfig& d = c.disturbances;
  w.open("disturbances");
  w.open("gust");
  w.value("enabled", yaml_bool(d.gust.enabled));
  w.value("scale", d.gust.scale);
  w.value("mean_n", yaml_list(d.gust.mean_n));
  w.value("sigma_n", yaml_list(d.gust.sigma_n));
  w.value("correlation_time_s", d.gust.correlation_time_s);
  w.close();
  w.open("noise");
  w.value("enabled", yaml_bool(d.noise.enabled));
  w.value("scale", d.noise.scale);
  w.value("position_sigma_m", d.noise.position_sigma_m);
  w.value("velocity_sigma_mps", d.noise.velocity_sigma_mps);
  w.value("attitude_sigma_rad", d.noise.attitude_sigma_rad);
  w.value("angular_rate_sigma_radps", d.noise.angular_rate_sigma_radps);
  w.close();
  w.open("interaction");
  w.value("enabled", yaml_bool(d.interaction.enabled));
  w.value("scale", d.interaction.scale);
  w.value("gain_n", d.interaction.gain_n);
  w.value("range_m", d.interaction.range_m);
  w.value("softening_m", d.interaction.softening_m);
  w.close();
  if (d.impulses.empty()) {
    w.value("impulses", "[]");
  } else {
    w.open("impulses");
    for (const GustImpulse& i : d.impulses) {
      w.item("{time_s: " + yaml_number(i.time_s) + ", duration_s: " + yaml_number(i.duration_s) +
             ", unit: " + (i.on_male ? "male" : "female") + ", force_n: " + yaml_list(i.force_n) + "}");
    }
    w.close();
  }
  w.close();

  if (c.inputs.empty()) {
    w.value("inputs", "[]");
  } else {
    w.open("inputs");
    for (const TimedInput& i : c.inputs) {
      std::string text = "{time_s: " + yaml_number(i.time_s) + ", command: " + std::string(to_string(i.command));
      if (i.command == MissionCommand::kSensorDropout || i.command == MissionCommand::kPush) {
        text += ", ticks: " + std::to_string(i.ticks);
      }
      if (i.command == MissionCommand::kPush) {
        text += std::string(", unit: ") + (i.on_male ? "male" : "female") + ", force_n: " + yaml_list(i.force_n);
      }
      w.item(text + "}");
    }
    w.close();
  }

  const DockingTolerances& t = c.tolerances;
  w.open("tolerances");
  w.value("standby_distance_m", t.alignment.target_position_m.x());
  w.value("docked_distance_m", t.docking.target_position_m.x());
  w.open("alignment");
  w.value("y_m", t.alignment.half_width_m.y());
  w.value("z_m", t.alignment.half_width_m.z());
  w.value("yaw_rad", t.alignment.yaw_half_width_rad);
  w.close();
  w.open("docking");
  w.value("x_m", t.docking.half_width_m.x());
  w.value("y_m", t.docking.half_width_m.y());
  w.value("z_m", t.docking.half_width_m.z());
  w.value("yaw_rad", t.docking.yaw_half_width_rad);
  w.close();
  w.close();

  const MechanismConfig& m = c.mechanism;
  w.open("mechanism");
  w.value("drogue_radius_m", m.drogue_radius_m);
  w.value("capture_radius_m", m.capture_radius_m);
  w.value("drogue_depth_m", m.drogue_depth_m);
  w.value("guidance_stiffness_n_per_m", m.guidance_stiffness_n_per_m);
  w.value("guidance_damping_n_s_per_m", m.guidance_damping_n_s_per_m);
  w.value("magnet_force_n", m.magnet_force_n);
  w.value("magnet_range_m", m.magnet_range_m);
  w.value("seat_stiffness_n_per_m", m.seat_stiffness_n_per_m);
  w.value("seat_damping_n_s_per_m", m.seat_damping_n_s_per_m);
  w.value("magnet_time_s", m.magnet_time_s);
  w.value("pegs_time_s", m.pegs_time_s);
  w.close();

  const TimelineConfig& tl = c.timeline;
  w.open("timeline");
  w.value("assemble_at_s", tl.assemble_at_s);
  w.value("approach_speed_mps", tl.approach_speed_mps);
  w.value("hold_s", tl.hold_s);
  w.value("separation_speed_mps", tl.separation_speed_mps);
  w.value("separation_distance_m", tl.separation_distance_m);
  w.close();

  const SafetyConfig& s = c.safety;
  w.open("safety");
  w.value("floor_m", s.floor_m);
  w.value("ceiling_m", s.ceiling_m);
  w.value("max_tilt_rad", s.max_tilt_rad);
  w.value("min_separation_m", s.min_separation_m);
  w.value("standby_timeout_s", s.standby_timeout_s);
  w.value("approach_timeout_s", s.approach_timeout_s);
  w.value("docking_timeout_s", s.docking_timeout_s);
  w.value("assembly_timeout_s", s.assembly_timeout_s);
  w.value("separation_timeout_s", s.separation_timeout_s);
  w.value("abort_descent_mps", s.abort_descent_mps);
  w.value("abort_altitude_m", s.abort_altitude_m);
  w.value("abort_retreat_m", s.abort_retreat_m);
  w.close();
  return w.str();
}

}  // namespace trady
