#include "rotors_command.hpp"

#include <cmath>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "text_table.hpp"
#include "trady/controllers/rotor_optimizer.hpp"

namespace trady::cli {
namespace {

using Json = nlohmann::ordered_json;
using Align = TextTable::Align;

RotorDesignProblem problem_from(const RotorsCommandOptions& options) {
  RotorDesignProblem problem;
  problem.force_weight_per_n = options.force_weight;
  problem.torque_weight_per_nm = options.torque_weight;
  problem.validate();
  return problem;
}

const char* yes_no(bool value) { return value ? "yes" : "no"; }

bool counter_torque_in_problem(const RotorDesignProblem& problem) {
  return problem.counter_torque == CounterTorque::kInclude;
}

double unit_torque_of(const RotorDesignProblem& problem, const RotorDesignEvaluation& e) {
  return counter_torque_in_problem(problem) ? e.unit_torque_with_counter_torque_nm : e.unit_torque_nm;
}

double assembled_torque_of(const RotorDesignProblem& problem, const RotorDesignEvaluation& e) {
  return counter_torque_in_problem(problem) ? e.assembled_torque_with_counter_torque_nm : e.assembled_torque_nm;
}

// A number rounded to `digits`, without the sign of a value that rounds to zero ("-0.0000").
std::string fixed_without_negative_zero(double value, int digits) {
  const double half_unit = 0.5 * std::pow(10.0, -digits);
  return format_fixed(std::abs(value) < half_unit ? 0.0 : value, digits);
}

std::string vector_text(const Eigen::Vector3d& v, int digits) {
  return "(" + fixed_without_negative_zero(v.x(), digits) + ", " + fixed_without_negative_zero(v.y(), digits) + ", " +
         fixed_without_negative_zero(v.z(), digits) + ")";
}

void print_angles(std::ostream& out, const RotorDesignProblem& problem, const RotorAngles& angles) {
  TextTable table({"rotor", "position [m]", "alpha [rad]", "beta [rad]", "spin"},
                  {Align::kRight, Align::kLeft, Align::kRight, Align::kRight, Align::kRight});
  for (int i = 0; i < 4; ++i) {
    table.add_row({std::to_string(i + 1), vector_text(problem.rotor_positions_m[i], 2), format_fixed(angles[i](0), 4),
                   format_fixed(angles[i](1), 4), problem.spins[i] > 0 ? "+1" : "-1"});
  }
  table.print(out);
}

void print_guaranteed(std::ostream& out, const RotorDesignEvaluation& e, bool with_paper) {
  std::vector<std::string> header = {"guaranteed minimum"};
  if (with_paper) header.emplace_back("paper");
  header.insert(header.end(), {"ours, no counter torque", "ours, with counter torque"});
  TextTable table(header, {Align::kLeft, Align::kRight, Align::kRight, Align::kRight});
  using P = PublishedGuaranteedWrenches;
  const auto row = [&](const std::string& name, double paper, double plain, double counter, int digits) {
    std::vector<std::string> cells = {name};
    if (with_paper) cells.push_back(format_fixed(paper, 2));
    cells.push_back(format_fixed(plain, digits));
    cells.push_back(format_fixed(counter, digits));
    table.add_row(cells);
  };
  // Forces do not depend on the counter torque: both columns agree by definition.
  row("f_min,unit [N]", P::kUnitForce_n, e.unit_force_n, e.unit_force_n, 3);
  row("tau_min,unit [N m]", P::kUnitTorque_nm, e.unit_torque_nm, e.unit_torque_with_counter_torque_nm, 3);
  row("f_min,assem [N]", P::kAssembledForce_n, e.assembled_force_n, e.assembled_force_n, 3);
  row("tau_min,assem [N m]", P::kAssembledTorque_nm, e.assembled_torque_nm, e.assembled_torque_with_counter_torque_nm,
      3);
  table.print(out);
  out << "  f_min,unit about the unit's hover force F_z instead of (0, 0, m g): "
      << format_fixed(e.unit_force_about_hover_force_n, 3) << " N\n";
}

void print_constraints(std::ostream& out, const RotorDesignProblem& problem, const RotorDesignEvaluation& e) {
  TextTable table({"constraint", "value", "required", "met"});
  const double margin = problem.minimum_margin;
  const double unit_torque = unit_torque_of(problem, e);
  const double assembled_torque = assembled_torque_of(problem, e);
  table.add_row({"*1 f_min (unit, assem)",
                 format_fixed(e.unit_force_n, 3) + ", " + format_fixed(e.assembled_force_n, 3) + " N", "> 0",
                 yes_no(e.unit_force_n >= margin && e.assembled_force_n >= margin)});
  table.add_row({"*2 tau_min (unit, assem)",
                 format_fixed(unit_torque, 3) + ", " + format_fixed(assembled_torque, 3) + " N m", "> 0",
                 yes_no(unit_torque >= margin && assembled_torque >= margin)});
  table.add_row({"*3 |lambda_s Q_tran 1| - m g", format_scientific(e.hover_force_residual_n, 2) + " N",
                 "= 0 (lambda_s = m g / |Q_tran 1|)", yes_no(std::abs(e.hover_force_residual_n) <= 1e-9)});
  table.add_row({"*4 lambda_s Q_rot 1", vector_text(e.hover_torque_residual_nm, 4) + " N m",
                 "|each| <= " + format_scientific(problem.hover_torque_tolerance_nm, 0),
                 yes_no(e.hover_torque_residual_nm.cwiseAbs().maxCoeff() <= problem.hover_torque_tolerance_nm)});
  const Eigen::Vector3d miss = e.hover_direction - e.desired_hover_direction;
  table.add_row({"*5 angle(F_z, R_C,des^T z)", format_fixed(e.hover_direction_error_rad, 4) + " rad",
                 "|x|, |y| of F_z/|F_z| - R_C,des^T z <= " + format_scientific(problem.hover_direction_tolerance, 0),
                 yes_no(std::abs(miss.x()) <= problem.hover_direction_tolerance &&
                        std::abs(miss.y()) <= problem.hover_direction_tolerance)});
  table.print(out);
  out << "  lambda_s = " << format_fixed(e.static_thrust_n, 4) << " N per rotor; F_z leans "
      << format_fixed(e.hover_tilt_about_y_rad, 4)
      << " rad towards +x (target atan(a/g) = " << format_fixed(e.desired_tilt_about_y_rad, 4)
      << " rad); *4 and tau_min in S " << (counter_torque_in_problem(problem) ? "include" : "omit")
      << " the counter torque\n";
  out << "  S = w1 f_min,assem + w2 tau_min,assem = " << format_fixed(e.score, 4)
      << " (w1 = " << format_fixed(problem.force_weight_per_n, 3)
      << " /N, w2 = " << format_fixed(problem.torque_weight_per_nm, 3)
      << " /(N m)); all constraints met: " << yes_no(e.feasible()) << '\n';
}

Json vector_json(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }

Json evaluation_json(const RotorDesignProblem& problem, const RotorDesignEvaluation& e) {
  Json angles = Json::array();
  for (const Eigen::Vector2d& a : e.angles_rad) angles.push_back(Json::array({a(0), a(1)}));
  Json j;
  j["angles_rad"] = angles;
  j["unit"] = {{"f_min_n", e.unit_force_n},
               {"tau_min_nm", e.unit_torque_nm},
               {"tau_min_with_counter_torque_nm", e.unit_torque_with_counter_torque_nm},
               {"f_min_about_hover_force_n", e.unit_force_about_hover_force_n}};
  j["assembled"] = {{"f_min_n", e.assembled_force_n},
                    {"tau_min_nm", e.assembled_torque_nm},
                    {"tau_min_with_counter_torque_nm", e.assembled_torque_with_counter_torque_nm}};
  j["score"] = e.score;
  j["constraints"] = {
      {"static_thrust_n", e.static_thrust_n},
      {"c3_hover_force_residual_n", e.hover_force_residual_n},
      {"c4_hover_torque_residual_nm", vector_json(e.hover_torque_residual_nm)},
      {"c5_hover_direction_error_rad", e.hover_direction_error_rad},
      {"hover_tilt_about_y_rad", e.hover_tilt_about_y_rad},
      {"desired_tilt_about_y_rad", e.desired_tilt_about_y_rad},
      {"violation", e.constraint_violation},
      {"feasible", e.feasible()},
  };
  j["problem"] = {{"w1_per_n", problem.force_weight_per_n},
                  {"w2_per_nm", problem.torque_weight_per_nm},
                  {"counter_torque_in_score_and_c4", counter_torque_in_problem(problem)},
                  {"c4_tolerance_nm", problem.hover_torque_tolerance_nm},
                  {"c5_tolerance", problem.hover_direction_tolerance},
                  {"docked_distance_m", problem.docked_distance_m}};
  return j;
}

Json paper_json() {
  using P = PublishedGuaranteedWrenches;
  return {{"f_min_unit_n", P::kUnitForce_n},
          {"tau_min_unit_nm", P::kUnitTorque_nm},
          {"f_min_assembled_n", P::kAssembledForce_n},
          {"tau_min_assembled_nm", P::kAssembledTorque_nm}};
}

}  // namespace

RotorsCommand add_rotors_command(CLI::App& app, RotorsCommandOptions& options) {
  RotorsCommand command;
  command.rotors = app.add_subcommand("rotors", "Rotor configuration: guaranteed force/torque and the ISRES design");
  command.rotors->require_subcommand(1);
  const auto add_common_options = [&options](CLI::App* sub) {
    sub->add_option("--force-weight", options.force_weight, "Weight w1 of f_min,assem in S [1/N]")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    sub->add_option("--torque-weight", options.torque_weight, "Weight w2 of tau_min,assem in S [1/(N m)]")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    sub->add_flag("--json", options.json, "Print one JSON object instead of the text report");
  };
  command.evaluate = command.rotors->add_subcommand(
      "evaluate", "f_min and tau_min of the published angles (table:op_result) beside the paper's values");
  add_common_options(command.evaluate);
  command.optimize = command.rotors->add_subcommand("optimize", "Maximise S subject to *1-*5 with NLopt's ISRES");
  command.optimize->add_option("--seed", options.seed, "Seed of NLopt's random stream")->capture_default_str();
  command.optimize->add_option("--evaluations", options.evaluations, "Objective evaluations")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command.optimize->add_option("--population", options.population, "ISRES population (0 = NLopt's default)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  add_common_options(command.optimize);
  return command;
}

int run_rotors_evaluate(const RotorsCommandOptions& options, std::ostream& out) {
  const RotorDesignProblem problem = problem_from(options);
  const RotorDesignEvaluation e = evaluate_rotor_design(problem, published_rotor_angles());
  if (options.json) {
    Json j;
    j["command"] = "rotors evaluate";
    j["paper"] = paper_json();
    j["ours"] = evaluation_json(problem, e);
    out << j.dump(2) << '\n';
    return 0;
  }
  out << "rotor configuration: the published angles (table:op_result), u = (sin a cos b, sin a sin b, cos a)\n\n";
  print_angles(out, problem, e.angles_rad);
  out << '\n';
  print_guaranteed(out, e, true);
  out << "\nconstraints of equation:prob_state\n";
  print_constraints(out, problem, e);
  return 0;
}

int run_rotors_optimize(const RotorsCommandOptions& options, std::ostream& out, std::ostream& err) {
  const RotorDesignProblem problem = problem_from(options);
  RotorOptimizerOptions settings;
  settings.seed = options.seed;
  settings.max_evaluations = options.evaluations;
  settings.population = options.population;
  const RotorOptimizationResult r = optimize_rotor_design(problem, settings);
  const RotorDesignEvaluation published = evaluate_rotor_design(problem, published_rotor_angles());

  if (options.json) {
    Json j;
    j["command"] = "rotors optimize";
    j["seed"] = options.seed;
    j["evaluations"] = r.evaluations;
    j["population"] = options.population;
    j["wall_time_s"] = r.wall_time_s;
    j["nlopt_status"] = r.nlopt_status;
    j["found_feasible"] = r.found_feasible;
    j["best"] = evaluation_json(problem, r.best);
    j["published_score"] = published.score;
    out << j.dump(2) << '\n';
  } else {
    out << "ISRES (NLopt GN_ISRES): seed " << options.seed << ", " << r.evaluations << " evaluations, population "
        << (options.population > 0 ? std::to_string(options.population) : std::string("default")) << ", "
        << format_fixed(r.wall_time_s, 3) << " s, status " << r.nlopt_status << '\n';
    out << (r.found_feasible ? "best feasible design\n\n" : "no feasible design found; least-violating design\n\n");
    print_angles(out, problem, r.best.angles_rad);
    out << '\n';
    print_guaranteed(out, r.best, false);
    out << "\nconstraints of equation:prob_state\n";
    print_constraints(out, problem, r.best);
    out << "  published angles, evaluated the same way: S = " << format_fixed(published.score, 4)
        << " (all constraints met: " << yes_no(published.feasible()) << ")\n";
  }
  if (r.found_feasible) return 0;
  err << "trady: rotors optimize: no design met *1-*5 within " << r.evaluations << " evaluations (least violation "
      << format_scientific(r.best.constraint_violation, 2) << "); raise --evaluations\n";
  return 1;
}

}  // namespace trady::cli
