#include "trady/automata/trace_io.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <ostream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "trady/automata/text_format.hpp"

namespace trady {
namespace {

std::string_view kind_name(SampleKind kind) {
  switch (kind) {
    case SampleKind::kOutput:
      return "output";
    case SampleKind::kPreJump:
      return "pre_jump";
    case SampleKind::kPostJump:
      return "post_jump";
    case SampleKind::kInitial:
      return "initial";
    case SampleKind::kFinal:
      return "final";
  }
  return "output";
}

// Column i is named after state i when every location that has it agrees; otherwise x<i>.
std::vector<std::string> state_columns(const HybridAutomaton& automaton) {
  std::vector<std::string> names(static_cast<std::size_t>(automaton.max_dimension()));
  for (std::size_t i = 0; i < names.size(); ++i) {
    std::string common;
    bool agree = true;
    for (LocationId v = 0; v < automaton.location_count(); ++v) {
      const std::vector<std::string> loc_names = automaton.location(v).state_names();
      if (i >= loc_names.size()) continue;
      if (common.empty()) common = loc_names[i];
      agree = agree && loc_names[i] == common;
    }
    names[i] = agree && !common.empty() ? common : "x" + std::to_string(i);
  }
  return names;
}

nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json state_json(const StateVector& x) {
  nlohmann::json a = nlohmann::json::array();
  for (Eigen::Index i = 0; i < x.size(); ++i) a.push_back(number_or_null(x[i]));
  return a;
}

nlohmann::json warnings_array(const std::vector<RunWarning>& warnings) {
  nlohmann::json out = nlohmann::json::array();
  for (const RunWarning& w : warnings) {
    out.push_back({{"kind", w.kind}, {"time_s", w.time_s}, {"message", w.message}, {"count", w.count}});
  }
  return out;
}

}  // namespace

std::string warnings_to_json(const std::vector<RunWarning>& warnings) { return warnings_array(warnings).dump(); }

void write_trace_csv(std::ostream& out, const HybridAutomaton& automaton, const SimulationResult& result) {
  const auto columns = state_columns(automaton);
  out << "time_s,location,kind";
  for (const auto& c : columns) out << ',' << csv_cell(c);
  out << '\n';
  for (const auto& s : result.trace) {
    out << format_number(s.time_s) << ',' << csv_cell(automaton.location(s.location).name) << ',' << kind_name(s.kind);
    for (std::size_t i = 0; i < columns.size(); ++i) {
      out << ',';
      if (static_cast<Eigen::Index>(i) < s.state.size()) out << format_number(s.state[static_cast<Eigen::Index>(i)]);
    }
    out << '\n';
  }
  out.flush();
}

std::string events_csv_header() {
  return "time_s,iteration,from,to,label,guard_robustness,actions,pre_state,post_state";
}

std::string events_csv_row(const HybridAutomaton& automaton, const EventRecord& e) {
  std::string actions;
  for (std::size_t i = 0; i < e.actions.size(); ++i) actions += (i ? ";" : "") + e.actions[i];
  return format_number(e.time_s) + ',' + std::to_string(e.iteration) + ',' + csv_cell(automaton.location(e.from).name) +
         ',' + csv_cell(automaton.location(e.to).name) + ',' + csv_cell(e.label) + ',' +
         format_number(e.guard_robustness) + ',' + csv_cell(actions) + ',' + state_cell(e.pre_state) + ',' +
         state_cell(e.post_state);
}

void write_events_csv(std::ostream& out, const HybridAutomaton& automaton, const SimulationResult& result) {
  out << events_csv_header() << '\n';
  for (const auto& e : result.events) out << events_csv_row(automaton, e) << '\n';
  out.flush();
}

std::string result_to_json(const HybridAutomaton& automaton, const SimulationResult& result, bool include_trace) {
  using nlohmann::json;
  json j;
  j["automaton"] = automaton.name();
  j["status"] = std::string(to_string(result.status));
  j["message"] = result.message;
  j["final_time_s"] = result.final_time_s;
  j["final_location"] = automaton.location(result.final_location).name;
  j["final_state"] = state_json(result.final_state);
  json events = json::array();
  for (const auto& e : result.events) {
    events.push_back({{"time_s", e.time_s},
                      {"iteration", e.iteration},
                      {"from", automaton.location(e.from).name},
                      {"to", automaton.location(e.to).name},
                      {"label", e.label},
                      {"guard_robustness", number_or_null(e.guard_robustness)},
                      {"pre_state", state_json(e.pre_state)},
                      {"post_state", state_json(e.post_state)},
                      {"actions", e.actions}});
  }
  j["events"] = std::move(events);
  const auto& s = result.statistics;
  j["statistics"] = {{"steps", s.steps},
                     {"rhs_evaluations", s.rhs_evaluations},
                     {"root_evaluations", s.root_evaluations},
                     {"jacobian_evaluations", s.jacobian_evaluations},
                     {"error_test_failures", s.error_test_failures},
                     {"nonlinear_iterations", s.nonlinear_iterations},
                     {"nonlinear_convergence_failures", s.nonlinear_convergence_failures},
                     {"reinitializations", s.reinitializations},
                     {"solver_rebuilds", s.solver_rebuilds},
                     {"time_events", s.time_events},
                     {"inputs", s.inputs},
                     {"jumps", s.jumps},
                     {"nondeterministic_choices", s.nondeterministic_choices}};
  if (result.zeno) {
    j["zeno"] = {{"accumulation_time_estimate_s", result.zeno->accumulation_time_estimate_s},
                 {"jumps_in_window", result.zeno->jumps_in_window},
                 {"edges_involved", result.zeno->edges_involved},
                 {"guards_involved", result.zeno->guards_involved}};
  } else {
    j["zeno"] = nullptr;
  }
  j["warnings"] = warnings_array(result.warnings);
  if (include_trace) {
    json trace = json::array();
    for (const auto& t : result.trace) {
      trace.push_back({{"time_s", t.time_s},
                       {"location", automaton.location(t.location).name},
                       {"kind", std::string(kind_name(t.kind))},
                       {"state", state_json(t.state)}});
    }
    j["trace"] = std::move(trace);
  }
  return j.dump(2);
}

void write_result_files(const std::string& directory, const HybridAutomaton& automaton,
                        const SimulationResult& result) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(directory, ec);
  if (ec) throw std::runtime_error("cannot create output directory '" + directory + "': " + ec.message());
  auto open = [&](const std::string& name) {
    const fs::path path = fs::path(directory) / name;
    std::ofstream out(path);
    if (!out) throw std::runtime_error("cannot write '" + path.string() + "': check the directory's permissions");
    return out;
  };
  {
    auto out = open("trace.csv");
    write_trace_csv(out, automaton, result);
  }
  {
    auto out = open("events.csv");
    write_events_csv(out, automaton, result);
  }
  {
    auto out = open("result.json");
    out << result_to_json(automaton, result, false) << '\n';
  }
}

}  // namespace trady
