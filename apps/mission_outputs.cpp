#include "mission_outputs.hpp"

#include "trady/automata/atomic_file.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "trady/automata/text_format.hpp"
#include "trady/automata/trace_io.hpp"
#include "trady/scenarios/scenario.hpp"

namespace trady::cli {
namespace {

namespace fs = std::filesystem;

// JSON has no infinities or NaN: write them as null.
nlohmann::json finite_or_null(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

template <typename T>
nlohmann::json optional_json(const std::optional<T>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

nlohmann::json statistics_json(const SolverStatistics& s) {
  return {{"steps", s.steps},
          {"rhs_evaluations", s.rhs_evaluations},
          {"root_evaluations", s.root_evaluations},
          {"jacobian_evaluations", s.jacobian_evaluations},
          {"error_test_failures", s.error_test_failures},
          {"nonlinear_iterations", s.nonlinear_iterations},
          {"nonlinear_convergence_failures", s.nonlinear_convergence_failures},
          {"reinitializations", s.reinitializations},
          {"solver_rebuilds", s.solver_rebuilds},
          {"time_events", s.time_events},
          {"jumps", s.jumps},
          {"nondeterministic_choices", s.nondeterministic_choices}};
}

[[noreturn]] void fail(const fs::path& path, const std::string& what, const std::string& reason) {
  throw std::runtime_error("cannot " + what + " " + path.string() + ": " + reason);
}

}  // namespace

void write_mission_events_csv(std::ostream& out, const MissionRun& run) {
  write_events_csv(out, *run.automaton, run.result);
}

void write_mission_trace_csv(std::ostream& out, const MissionTable& table) {
  // columns[0] is the time; the location goes right after it.
  out << (table.columns.empty() ? std::string("time_s") : csv_cell(table.columns[0])) << ",location";
  for (std::size_t c = 1; c < table.columns.size(); ++c) out << ',' << csv_cell(table.columns[c]);
  out << '\n';
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const std::vector<double>& row = table.rows[r];
    out << (row.empty() ? std::string() : format_number(row[0])) << ','
        << csv_cell(r < table.locations.size() ? table.locations[r] : std::string());
    for (std::size_t c = 1; c < row.size(); ++c) out << ',' << format_number(row[c]);
    out << '\n';
  }
}

nlohmann::json mission_summary_json(const MissionRun& run, const MissionSummary& s) {
  nlohmann::json j;
  j["scenario"] = s.name;
  j["seed"] = s.seed;
  j["semantics"] = s.semantics;
  j["transition_enabled"] = run.config.controllers.transition.enabled;
  j["outcome"] = s.outcome;
  j["abort_cause"] = s.abort_cause.empty() ? nlohmann::json(nullptr) : nlohmann::json(s.abort_cause);
  j["status"] = std::string(to_string(s.status));
  j["message"] = s.message;
  j["warnings"] = nlohmann::json::parse(warnings_to_json(run.result.warnings));

  nlohmann::json visits = nlohmann::json::array();
  for (const LocationVisit& v : s.visits) {
    visits.push_back({{"location", v.location},
                      {"enter_s", v.enter_s},
                      {"leave_s", v.leave_s},
                      {"duration_s", v.leave_s - v.enter_s},
                      {"left_by", v.left_by.empty() ? nlohmann::json(nullptr) : nlohmann::json(v.left_by)}});
  }
  j["locations"] = visits;

  j["docking_duration_s"] = optional_json(s.docking_duration_s);
  j["capture_time_s"] = optional_json(s.capture_time_s);
  j["release_time_s"] = optional_json(s.release_time_s);
  j["alignment_retries"] = s.alignment_retries;
  j["docking_retries"] = s.docking_retries;

  nlohmann::json switches = nlohmann::json::array();
  for (const SwitchSummary& w : s.switches) {
    switches.push_back({{"time_s", w.time_s},
                        {"direction", w.to_assembled ? "to_assembled" : "to_unit"},
                        {"total_before_n", w.total_before_n},
                        {"total_new_raw_n", w.total_new_raw_n},
                        {"total_new_applied_n", w.total_new_applied_n},
                        {"total_jump_n", w.total_jump_n},
                        {"max_rise_m", w.max_rise_m},
                        {"altitude_excursion_m", w.altitude_excursion_m},
                        {"altitude_excursion_before_m", w.altitude_excursion_before_m},
                        {"peak_desired_thrust_n", w.peak_desired_thrust_n},
                        {"max_thrust_n", s.max_thrust_n},
                        {"exceeds_max_thrust", w.peak_desired_thrust_n > s.max_thrust_n},
                        {"clipped_samples", w.clipped_samples},
                        {"window_s", kSwitchWindow_s}});
  }
  j["switches"] = switches;

  j["rotor_thrust"] = {{"peak_desired_n", s.peak_desired_thrust_n},
                       {"peak_desired_time_s", s.peak_desired_time_s},
                       {"max_thrust_n", s.max_thrust_n},
                       {"exceeds_max_thrust", s.peak_desired_thrust_n > s.max_thrust_n},
                       {"saturated_ticks", s.saturated_ticks},
                       {"control_ticks", s.control_ticks}};
  j["solver_statistics"] = statistics_json(s.statistics);
  j["simulated_s"] = s.simulated_s;
  j["wall_time_s"] = s.wall_time_s;
  j["real_time_factor"] = finite_or_null(s.real_time_factor);
  j["events"] = run.result.events.size();
  j["scenario_yaml"] = to_yaml(run.config);
  return j;
}

void prepare_output_directory(const std::string& directory) {
  const fs::path dir(directory);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) fail(dir, "create the output directory", ec ? ec.message() : "not a directory");
  // A temporary that is never published: proves the directory takes files, and leaves nothing.
  AtomicFile probe(dir / ".trady-write-test");
  probe.stream() << "probe\n";
  probe.write();
}

std::vector<std::string> write_mission_outputs(const std::string& directory, const MissionRun& run,
                                               const MissionSummary& summary, const MissionTable& table) {
  const fs::path dir(directory);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) fail(dir, "create the output directory", ec ? ec.message() : "not a directory");

  // Build everything that can fail for reasons other than the file system first.
  const std::string summary_text = mission_summary_json(run, summary).dump(2) + '\n';
  const std::string yaml_text = to_yaml(run.config);

  struct Output {
    const char* name;
    std::function<void(std::ostream&)> produce;
  };
  const Output outputs[] = {
      {kEventsFile, [&](std::ostream& o) { write_mission_events_csv(o, run); }},
      {kTraceFile, [&](std::ostream& o) { write_mission_trace_csv(o, table); }},
      {kSummaryFile, [&](std::ostream& o) { o << summary_text; }},
      {kScenarioFile, [&](std::ostream& o) { o << yaml_text; }},
  };

  // Every file is written before any is renamed into place.
  std::vector<AtomicFile> files;
  files.reserve(std::size(outputs));
  for (const Output& o : outputs) {
    files.emplace_back(dir / o.name);
    o.produce(files.back().stream());
    files.back().write();
  }
  std::vector<std::string> written;
  for (AtomicFile& f : files) {
    f.publish();
    written.push_back(f.target().string());
  }
  return written;
}

}  // namespace trady::cli
