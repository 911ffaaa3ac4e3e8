#include "trady/controllers/rotor_optimizer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlopt.hpp>

#include "trady/dynamics/static_thrust.hpp"

namespace trady {
namespace {

constexpr int kVariables = 8;

// evaluate_rotor_design() without the argument checks (the optimizer checks once, up front).
RotorDesignEvaluation evaluate_valid_design(const RotorDesignProblem& problem, const RotorAngles& angles_rad);
constexpr double kPolarUpper_rad = std::numbers::pi / 2.0;
constexpr double kAzimuthBound_rad = std::numbers::pi;

void require(bool condition, const std::string& message) {
  if (!condition) throw std::invalid_argument("RotorDesignProblem: " + message);
}

bool finite_non_negative(double value) { return std::isfinite(value) && value >= 0.0; }

std::vector<double> to_vector(const RotorAngles& angles) {
  std::vector<double> x(kVariables);
  for (int i = 0; i < 4; ++i) {
    x[2 * i] = angles[i](0);
    x[2 * i + 1] = angles[i](1);
  }
  return x;
}

RotorAngles to_angles(const double* x) {
  RotorAngles angles;
  for (int i = 0; i < 4; ++i) angles[i] = Eigen::Vector2d(x[2 * i], x[2 * i + 1]);
  return angles;
}

const char* status_name(nlopt::result result) {
  switch (result) {
    case nlopt::FAILURE:
      return "FAILURE";
    case nlopt::INVALID_ARGS:
      return "INVALID_ARGS";
    case nlopt::OUT_OF_MEMORY:
      return "OUT_OF_MEMORY";
    case nlopt::ROUNDOFF_LIMITED:
      return "ROUNDOFF_LIMITED";
    case nlopt::FORCED_STOP:
      return "FORCED_STOP";
    case nlopt::SUCCESS:
      return "SUCCESS";
    case nlopt::STOPVAL_REACHED:
      return "STOPVAL_REACHED";
    case nlopt::FTOL_REACHED:
      return "FTOL_REACHED";
    case nlopt::XTOL_REACHED:
      return "XTOL_REACHED";
    case nlopt::MAXEVAL_REACHED:
      return "MAXEVAL_REACHED";
    case nlopt::MAXTIME_REACHED:
      return "MAXTIME_REACHED";
    default:
      return "UNKNOWN";
  }
}

// The values NLopt sees, for one point: S, the ∗1/∗2 inequalities g ≤ 0 and the ∗4/∗5 equalities.
struct ConstraintValues {
  double score = 0.0;
  std::array<double, 4> inequalities{};  // margin − f_unit, margin − τ_unit, margin − f_assem, margin − τ_assem
  std::array<double, 3> hover_torque{};     // ∗4
  std::array<double, 2> hover_direction{};  // ∗5
};

ConstraintValues constraint_values(const RotorDesignProblem& problem, const RotorDesignEvaluation& e) {
  ConstraintValues values;
  values.score = e.score;
  const bool with_counter_torque = problem.counter_torque == CounterTorque::kInclude;
  const double unit_torque = with_counter_torque ? e.unit_torque_with_counter_torque_nm : e.unit_torque_nm;
  const double assembled_torque =
      with_counter_torque ? e.assembled_torque_with_counter_torque_nm : e.assembled_torque_nm;
  values.inequalities = {problem.minimum_margin - e.unit_force_n, problem.minimum_margin - unit_torque,
                         problem.minimum_margin - e.assembled_force_n, problem.minimum_margin - assembled_torque};
  for (int k = 0; k < 3; ++k) values.hover_torque[k] = e.hover_torque_residual_nm(k);
  for (int k = 0; k < 2; ++k) values.hover_direction[k] = e.hover_direction(k) - e.desired_hover_direction(k);
  return values;
}

double violation_of(const RotorDesignProblem& problem, const ConstraintValues& values) {
  double violation = 0.0;
  for (double g : values.inequalities) violation += std::max(0.0, g);
  for (double h : values.hover_torque) violation += std::max(0.0, std::abs(h) - problem.hover_torque_tolerance_nm);
  for (double h : values.hover_direction) {
    violation += std::max(0.0, std::abs(h) - problem.hover_direction_tolerance);
  }
  return violation;
}

// State shared by the NLopt callbacks. ISRES evaluates the objective and then the constraints at the
// same point, so the last evaluation is cached; the best point is tracked here.
class IsresProblem {
 public:
  explicit IsresProblem(const RotorDesignProblem& problem) : problem_(problem) {}

  const ConstraintValues& at(const double* x) {
    if (has_last_ && std::equal(x, x + kVariables, last_x_.begin())) return last_values_;
    std::copy(x, x + kVariables, last_x_.begin());
    has_last_ = true;
    try {
      const RotorDesignEvaluation evaluation = evaluate_valid_design(problem_, to_angles(x));
      last_values_ = constraint_values(problem_, evaluation);
      consider(evaluation);
    } catch (const std::invalid_argument&) {
      // No upward force at all (every α = π/2): an infeasible point with a large, finite penalty.
      last_values_ = ConstraintValues{};
      last_values_.score = -1e6;
      last_values_.inequalities.fill(1e6);
    }
    return last_values_;
  }

  [[nodiscard]] bool has_best() const { return has_best_; }
  [[nodiscard]] const RotorDesignEvaluation& best() const { return best_; }

 private:
  void consider(const RotorDesignEvaluation& candidate) {
    const bool better = [&] {
      if (!has_best_) return true;
      if (candidate.feasible() != best_.feasible()) return candidate.feasible();
      if (candidate.feasible()) return candidate.score > best_.score;
      return candidate.constraint_violation < best_.constraint_violation;
    }();
    if (better) {
      best_ = candidate;
      has_best_ = true;
    }
  }

  const RotorDesignProblem& problem_;
  std::array<double, kVariables> last_x_{};
  bool has_last_ = false;
  ConstraintValues last_values_;
  RotorDesignEvaluation best_;
  bool has_best_ = false;
};

double objective(unsigned, const double* x, double*, void* data) {
  return static_cast<IsresProblem*>(data)->at(x).score;
}

template <int Index>
double inequality(unsigned, const double* x, double*, void* data) {
  return static_cast<IsresProblem*>(data)->at(x).inequalities[Index];
}

void hover_torque(unsigned m, double* result, unsigned, const double* x, double*, void* data) {
  const auto& values = static_cast<IsresProblem*>(data)->at(x).hover_torque;
  std::copy(values.begin(), values.begin() + m, result);
}

void hover_direction(unsigned m, double* result, unsigned, const double* x, double*, void* data) {
  const auto& values = static_cast<IsresProblem*>(data)->at(x).hover_direction;
  std::copy(values.begin(), values.begin() + m, result);
}

void check_angles(const RotorAngles& angles, const char* what) {
  for (int i = 0; i < 4; ++i) {
    if (!angles[i].allFinite()) {
      throw std::invalid_argument(std::string(what) + ": the angles of rotor " + std::to_string(i + 1) +
                                  " must be finite");
    }
  }
}

}  // namespace

RotorAngles published_rotor_angles() {
  return {Eigen::Vector2d(0.45, 0.73), Eigen::Vector2d(0.52, -2.1), Eigen::Vector2d(0.52, 2.1),
          Eigen::Vector2d(0.45, -0.73)};
}

void RotorDesignProblem::validate() const {
  trady::validate(unit_body);
  for (int i = 0; i < 4; ++i) {
    require(rotor_positions_m[i].allFinite(), "rotor_positions_m[" + std::to_string(i) + "] must be finite");
    require(spins[i] == 1 || spins[i] == -1, "spins[" + std::to_string(i) + "] must be +1 or -1");
  }
  require(std::isfinite(max_thrust_n) && max_thrust_n > 0.0, "max_thrust_n must be a finite value > 0 N");
  require(std::isfinite(counter_torque_coefficient_m), "counter_torque_coefficient_m must be finite");
  require(std::isfinite(docked_distance_m) && docked_distance_m > 0.0,
          "docked_distance_m must be a finite value > 0 m");
  require(std::isfinite(desired_acceleration_mps2), "desired_acceleration_mps2 must be finite");
  require(std::isfinite(gravity_mps2) && gravity_mps2 > 0.0, "gravity_mps2 must be a finite value > 0 m/s^2");
  require(finite_non_negative(force_weight_per_n) && finite_non_negative(torque_weight_per_nm),
          "the weights w1 (force_weight_per_n) and w2 (torque_weight_per_nm) must be finite and >= 0");
  require(force_weight_per_n + torque_weight_per_nm > 0.0, "at least one of the weights w1, w2 must be > 0");
  require(std::isfinite(minimum_margin), "minimum_margin must be finite");
  require(finite_non_negative(hover_torque_tolerance_nm), "hover_torque_tolerance_nm must be finite and >= 0");
  require(finite_non_negative(hover_direction_tolerance), "hover_direction_tolerance must be finite and >= 0");
}

UnitModel rotor_design_unit(const RotorDesignProblem& problem, const RotorAngles& angles_rad) {
  check_angles(angles_rad, "rotor_design_unit");
  const std::vector<Eigen::Vector3d> positions(problem.rotor_positions_m.begin(), problem.rotor_positions_m.end());
  const std::vector<Eigen::Vector2d> angles(angles_rad.begin(), angles_rad.end());
  const std::vector<int> spins(problem.spins.begin(), problem.spins.end());
  return {problem.unit_body, RotorConfiguration::from_angles(
                                 positions, angles, spins, problem.counter_torque_coefficient_m, problem.max_thrust_n)};
}

RotorDesignEvaluation evaluate_rotor_design(const RotorDesignProblem& problem, const RotorAngles& angles_rad) {
  problem.validate();
  check_angles(angles_rad, "evaluate_rotor_design");
  return evaluate_valid_design(problem, angles_rad);
}

namespace {

RotorDesignEvaluation evaluate_valid_design(const RotorDesignProblem& problem, const RotorAngles& angles_rad) {
  const UnitModel unit = rotor_design_unit(problem, angles_rad);
  const RotorConfiguration unit_rotors = unit.rotors_about_center_of_mass();
  const AssembledModel assembled = assemble(unit, unit, problem.docked_distance_m);
  const double unit_mass_kg = unit.body.mass_kg;
  const double g = problem.gravity_mps2;

  RotorDesignEvaluation e;
  e.angles_rad = angles_rad;
  const GuaranteedWrench unit_plain = guaranteed_wrench(unit_rotors, unit_mass_kg, CounterTorque::kOmit, g);
  const GuaranteedWrench unit_counter = guaranteed_wrench(unit_rotors, unit_mass_kg, CounterTorque::kInclude, g);
  const GuaranteedWrench assembled_plain =
      guaranteed_wrench(assembled.rotors, assembled.body.mass_kg, CounterTorque::kOmit, g);
  const GuaranteedWrench assembled_counter =
      guaranteed_wrench(assembled.rotors, assembled.body.mass_kg, CounterTorque::kInclude, g);
  e.unit_force_n = unit_plain.force_n();
  e.unit_torque_nm = unit_plain.torque_nm();
  e.unit_torque_with_counter_torque_nm = unit_counter.torque_nm();
  e.assembled_force_n = assembled_plain.force_n();
  e.assembled_torque_nm = assembled_plain.torque_nm();
  e.assembled_torque_with_counter_torque_nm = assembled_counter.torque_nm();
  const bool with_counter_torque = problem.counter_torque == CounterTorque::kInclude;
  e.score = problem.force_weight_per_n * e.assembled_force_n +
            problem.torque_weight_per_nm *
                (with_counter_torque ? e.assembled_torque_with_counter_torque_nm : e.assembled_torque_nm);

  // ∗3–∗5 with λ_s = m g / ‖Q_tran 1‖ (equation:constraint_2, equation:constraint_3).
  const StaticHover hover =
      static_hover(unit_rotors, unit_mass_kg, StaticThrustMethod::kUniform, problem.counter_torque, g);
  e.static_thrust_n = hover.lambda_s_n(0);
  e.hover_force_residual_n = hover.hover_force_n.norm() - unit_mass_kg * g;
  e.hover_torque_residual_nm = hover.torque_residual_nm;
  e.hover_direction = hover.hover_force_n.normalized();
  e.hover_tilt_about_y_rad = hover.tilt_about_y_rad;
  e.desired_tilt_about_y_rad = std::atan(problem.desired_acceleration_mps2 / g);
  e.desired_hover_direction =
      Eigen::Vector3d(std::sin(e.desired_tilt_about_y_rad), 0.0, std::cos(e.desired_tilt_about_y_rad));
  e.hover_direction_error_rad = std::atan2(e.hover_direction.cross(e.desired_hover_direction).norm(),
                                           e.hover_direction.dot(e.desired_hover_direction));
  e.unit_force_about_hover_force_n =
      inscribed_ball(unit_rotors.translational_allocation(), problem.max_thrust_n, hover.hover_force_n).radius;

  e.constraint_violation = violation_of(problem, constraint_values(problem, e));
  return e;
}

}  // namespace

RotorOptimizationResult optimize_rotor_design(const RotorDesignProblem& problem, const RotorOptimizerOptions& options) {
  problem.validate();
  if (options.max_evaluations <= 0) {
    throw std::invalid_argument("optimize_rotor_design: max_evaluations must be > 0, got " +
                                std::to_string(options.max_evaluations));
  }
  if (options.population < 0) {
    throw std::invalid_argument("optimize_rotor_design: population must be >= 0 (0 = NLopt's default), got " +
                                std::to_string(options.population));
  }
  if (!finite_non_negative(options.max_time_s)) {
    throw std::invalid_argument("optimize_rotor_design: max_time_s must be finite and >= 0 (0 = no limit)");
  }
  check_angles(options.initial_angles_rad, "optimize_rotor_design");
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector2d& a = options.initial_angles_rad[i];
    if (a(0) < 0.0 || a(0) > kPolarUpper_rad || std::abs(a(1)) > kAzimuthBound_rad) {
      throw std::invalid_argument("optimize_rotor_design: initial angles of rotor " + std::to_string(i + 1) +
                                  " lie outside the bounds alpha in [0, pi/2], beta in [-pi, pi]");
    }
  }

  nlopt::opt optimizer(nlopt::GN_ISRES, kVariables);
  std::vector<double> lower(kVariables), upper(kVariables);
  for (int i = 0; i < 4; ++i) {
    lower[2 * i] = 0.0;
    upper[2 * i] = kPolarUpper_rad;
    lower[2 * i + 1] = -kAzimuthBound_rad;
    upper[2 * i + 1] = kAzimuthBound_rad;
  }
  optimizer.set_lower_bounds(lower);
  optimizer.set_upper_bounds(upper);

  IsresProblem state(problem);
  optimizer.set_max_objective(objective, &state);
  optimizer.add_inequality_constraint(inequality<0>, &state, 0.0);
  optimizer.add_inequality_constraint(inequality<1>, &state, 0.0);
  optimizer.add_inequality_constraint(inequality<2>, &state, 0.0);
  optimizer.add_inequality_constraint(inequality<3>, &state, 0.0);
  optimizer.add_equality_mconstraint(hover_torque, &state, std::vector<double>(3, problem.hover_torque_tolerance_nm));
  optimizer.add_equality_mconstraint(hover_direction, &state,
                                     std::vector<double>(2, problem.hover_direction_tolerance));
  optimizer.set_maxeval(options.max_evaluations);
  if (options.population > 0) optimizer.set_population(static_cast<unsigned>(options.population));
  if (options.max_time_s > 0.0) optimizer.set_maxtime(options.max_time_s);

  nlopt::srand(options.seed);
  std::vector<double> x = to_vector(options.initial_angles_rad);
  double value = 0.0;
  nlopt::result status = nlopt::FAILURE;
  const auto start = std::chrono::steady_clock::now();
  try {
    status = optimizer.optimize(x, value);
  } catch (const nlopt::roundoff_limited&) {
    status = nlopt::ROUNDOFF_LIMITED;
  }
  const auto stop = std::chrono::steady_clock::now();

  RotorOptimizationResult result;
  result.wall_time_s = std::chrono::duration<double>(stop - start).count();
  result.evaluations = optimizer.get_numevals();
  result.nlopt_status = status_name(status);
  if (!state.has_best()) {
    throw std::runtime_error("optimize_rotor_design: ISRES evaluated no valid point (NLopt status " +
                             result.nlopt_status + ")");
  }
  result.best = state.best();
  result.found_feasible = result.best.feasible();
  return result;
}

}  // namespace trady
