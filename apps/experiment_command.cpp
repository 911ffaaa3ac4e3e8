#include "experiment_command.hpp"

#include <chrono>
#include <ostream>
#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>

#include "text_table.hpp"
#include "trady/robot/flight_experiments.hpp"

namespace trady::cli {
namespace {

using Clock = std::chrono::steady_clock;

FlightConditions conditions_of(const ExperimentCommandOptions& o) {
  FlightConditions c;
  c.seed = o.seed;
  c.disturbances = !o.calm;
  return c;
}

nlohmann::json run_json(const FlightRunResult& r, double wall_s) {
  return {{"body", std::string(to_string(r.body))},
          {"status", std::string(to_string(r.status))},
          {"message", r.message},
          {"position_rmse_m", r.position_rmse_m},
          {"max_position_error_m", r.max_position_error_m},
          {"max_abs_yaw_torque_nm", r.max_abs_yaw_torque_nm},
          {"max_thrust_n", r.max_thrust_n},
          {"max_tilt_rad", r.max_tilt_rad},
          {"solver_steps", r.statistics.steps},
          {"wall_time_s", wall_s}};
}

int report_failures(const std::vector<FlightRunResult>& runs, std::ostream& err) {
  int code = 0;
  for (const auto& r : runs) {
    if (r.status == RunStatus::kCompleted) continue;
    err << "trady: " << to_string(r.body) << " run ended with status " << to_string(r.status) << ": " << r.message
        << '\n';
    code = 1;
  }
  return code;
}

}  // namespace

ExperimentCommand add_experiment_command(CLI::App& app, ExperimentCommandOptions& options) {
  CLI::App* experiment = app.add_subcommand("experiment", "closed-loop flight experiments of the TRADY paper");
  experiment->require_subcommand(1);
  ExperimentCommand command;
  command.circle = experiment->add_subcommand(
      "circle", "track a circle (r 0.5 m, 1 m altitude, two laps a minute): unit vs assembled RMSE");
  command.yaw = experiment->add_subcommand("yaw", "yaw step at hover: largest yaw torque, unit vs assembled");
  for (CLI::App* sub : {command.circle, command.yaw}) {
    sub->add_option("--seed", options.seed, "seed of the gust and sensor-noise streams")->capture_default_str();
    sub->add_flag("--calm", options.calm, "turn gusts and sensor noise off");
    sub->add_flag("--json", options.json, "print JSON instead of a table");
  }
  command.circle->add_option("--duration", options.duration_s, "simulated time [s]")
      ->check(CLI::Range(10.0, 3600.0))
      ->capture_default_str();
  command.yaw->add_option("--step", options.yaw_step_rad, "yaw step [rad]")
      ->check(CLI::Range(0.05, 3.0))
      ->capture_default_str();
  return command;
}

int run_experiment_circle(const ExperimentCommandOptions& options, std::ostream& out, std::ostream& err) {
  const FlightConditions conditions = conditions_of(options);
  CircleOptions circle;
  circle.duration_s = options.duration_s;
  struct Row {
    FlightRunResult result;
    double wall_s;
    const char* paper;
  };
  std::vector<Row> rows;
  for (auto [body, paper] : {std::pair{FlightBody::kFemaleUnit, "4.1"}, std::pair{FlightBody::kMaleUnit, "3.5"},
                             std::pair{FlightBody::kAssembled, "0.83"}}) {
    const auto start = Clock::now();
    FlightRunResult r = run_circle(body, conditions, circle);
    rows.push_back({std::move(r), std::chrono::duration<double>(Clock::now() - start).count(), paper});
  }
  std::vector<FlightRunResult> results;
  for (const auto& row : rows) results.push_back(row.result);

  if (options.json) {
    nlohmann::json j;
    j["experiment"] = "circle";
    j["seed"] = options.seed;
    j["disturbances"] = !options.calm;
    j["duration_s"] = options.duration_s;
    j["runs"] = nlohmann::json::array();
    for (const auto& row : rows) j["runs"].push_back(run_json(row.result, row.wall_s));
    out << j.dump(2) << '\n';
    return report_failures(results, err);
  }
  out << "circle: radius " << format_fixed(circle.radius_m, 2) << " m at " << format_fixed(circle.altitude_m, 1)
      << " m, " << format_fixed(circle.laps_per_minute, 0) << " laps/min, " << format_fixed(options.duration_s, 0)
      << " s, RMSE over [" << format_fixed(circle.settle_s, 0) << ", " << format_fixed(options.duration_s, 0)
      << "] s; disturbances " << (options.calm ? "off" : "on") << ", seed " << options.seed << "\n\n";
  TextTable table({"body", "status", "RMSE [cm]", "paper [cm]", "max error [cm]", "max tilt [rad]", "max thrust [N]",
                   "solver steps", "wall [s]"},
                  {TextTable::Align::kLeft, TextTable::Align::kLeft, TextTable::Align::kRight, TextTable::Align::kRight,
                   TextTable::Align::kRight, TextTable::Align::kRight, TextTable::Align::kRight,
                   TextTable::Align::kRight, TextTable::Align::kRight});
  for (const auto& row : rows) {
    const auto& r = row.result;
    table.add_row({std::string(to_string(r.body)), std::string(to_string(r.status)),
                   format_fixed(100.0 * r.position_rmse_m, 2), row.paper,
                   format_fixed(100.0 * r.max_position_error_m, 2), format_fixed(r.max_tilt_rad, 3),
                   format_fixed(r.max_thrust_n, 2), std::to_string(r.statistics.steps), format_fixed(row.wall_s, 2)});
  }
  table.print(out);
  return report_failures(results, err);
}

int run_experiment_yaw(const ExperimentCommandOptions& options, std::ostream& out, std::ostream& err) {
  const FlightConditions conditions = conditions_of(options);
  std::vector<FlightRunResult> results;
  std::vector<double> walls;
  for (FlightBody body : {FlightBody::kFemaleUnit, FlightBody::kAssembled}) {
    const auto start = Clock::now();
    results.push_back(run_yaw_step(body, conditions, options.yaw_step_rad));
    walls.push_back(std::chrono::duration<double>(Clock::now() - start).count());
  }
  const double ratio = results[1].max_abs_yaw_torque_nm / std::max(1e-12, results[0].max_abs_yaw_torque_nm);
  if (options.json) {
    nlohmann::json j;
    j["experiment"] = "yaw";
    j["yaw_step_rad"] = options.yaw_step_rad;
    j["disturbances"] = !options.calm;
    j["runs"] = {run_json(results[0], walls[0]), run_json(results[1], walls[1])};
    j["assembled_to_unit_ratio"] = ratio;
    out << j.dump(2) << '\n';
    return report_failures(results, err);
  }
  out << "yaw step of " << format_fixed(options.yaw_step_rad, 2) << " rad at hover; disturbances "
      << (options.calm ? "off" : "on") << "\n\n";
  TextTable table({"body", "status", "max |yaw torque| [N·m]", "paper [N·m]", "max thrust [N]", "wall [s]"},
                  {TextTable::Align::kLeft, TextTable::Align::kLeft, TextTable::Align::kRight, TextTable::Align::kRight,
                   TextTable::Align::kRight, TextTable::Align::kRight});
  const char* paper[] = {"0.28", "2.4"};
  for (std::size_t i = 0; i < results.size(); ++i) {
    const auto& r = results[i];
    table.add_row({i == 0 ? "unit" : "assembled", std::string(to_string(r.status)),
                   format_fixed(r.max_abs_yaw_torque_nm, 3), paper[i], format_fixed(r.max_thrust_n, 2),
                   format_fixed(walls[i], 2)});
  }
  table.print(out);
  out << "\nassembled / unit: " << format_fixed(ratio, 1) << "× (paper ≈ 9×)\n";
  return report_failures(results, err);
}

}  // namespace trady::cli
