#include "example_command.hpp"

#include <algorithm>
#include <ostream>
#include <stdexcept>

#include "run_warnings.hpp"
#include "text_table.hpp"
#include "trady/automata/simulator.hpp"
#include "trady/automata/trace_io.hpp"
#include "trady/examples/registry.hpp"

namespace trady::cli {
namespace {

std::string known_examples() { return join(trady::examples::example_names()); }

void require_known_example(const std::string& name) {
  const auto names = trady::examples::example_names();
  if (std::find(names.begin(), names.end(), name) == names.end()) {
    throw std::invalid_argument("unknown example '" + name + "'; known examples: " + known_examples());
  }
}

void print_events(std::ostream& out, const HybridAutomaton& automaton, const SimulationResult& result) {
  if (result.events.empty()) {
    out << "no events\n";
    return;
  }
  using Align = TextTable::Align;
  TextTable table(
      {"#", "time [s]", "from", "", "to", "label", "guard robustness"},
      {Align::kRight, Align::kRight, Align::kLeft, Align::kLeft, Align::kLeft, Align::kLeft, Align::kRight});
  for (std::size_t i = 0; i < result.events.size(); ++i) {
    const EventRecord& e = result.events[i];
    table.add_row({std::to_string(i + 1), format_fixed(e.time_s, 12), automaton.location(e.from).name, "→",
                   automaton.location(e.to).name, e.label, format_scientific(e.guard_robustness, 3)});
  }
  table.print(out);
}

void print_zeno(std::ostream& out, const ZenoReport& zeno) {
  out << "zeno: " << zeno.jumps_in_window << " jumps in the detection window; accumulation time estimate "
      << format_fixed(zeno.accumulation_time_estimate_s, 9) << " s\n";
  // The window usually repeats the same few edges: list each once, in order of first appearance.
  std::vector<std::string> edges;
  for (const auto& e : zeno.edges_involved) {
    if (std::find(edges.begin(), edges.end(), e) == edges.end()) edges.push_back(e);
  }
  std::vector<std::string> guards;
  for (const auto& g : zeno.guards_involved) {
    if (std::find(guards.begin(), guards.end(), g) == guards.end()) guards.push_back(g);
  }
  out << "  edges involved:  " << join(edges, ", ", "none") << '\n';
  out << "  guards involved: " << join(guards, ", ", "none") << '\n';
}

void print_statistics(std::ostream& out, const SolverStatistics& s) {
  TextTable table({"solver statistic", "count"}, {TextTable::Align::kLeft, TextTable::Align::kRight});
  const std::pair<const char*, long> rows[] = {
      {"steps", s.steps},
      {"rhs evaluations", s.rhs_evaluations},
      {"root evaluations", s.root_evaluations},
      {"jacobian evaluations", s.jacobian_evaluations},
      {"error test failures", s.error_test_failures},
      {"nonlinear iterations", s.nonlinear_iterations},
      {"nonlinear convergence failures", s.nonlinear_convergence_failures},
      {"reinitializations", s.reinitializations},
      {"solver rebuilds", s.solver_rebuilds},
      {"time events", s.time_events},
      {"jumps", s.jumps},
      {"nondeterministic choices", s.nondeterministic_choices},
  };
  for (const auto& [name, value] : rows) table.add_row({name, std::to_string(value)});
  table.print(out);
}

}  // namespace

CLI::App* add_example_command(CLI::App& app, ExampleCommandOptions& options) {
  CLI::App* sub = app.add_subcommand("example", "Simulate a shipped example and print its event log");
  sub->add_option("NAME", options.name, "Example to run, one of: " + known_examples())->required()->type_name("");
  sub->add_flag("--json", options.json, "Print the result as JSON (without the trace) instead of the text report");
  sub->add_option("--out", options.output_directory,
                  "Also write trace.csv, events.csv and result.json into this directory (created if missing)")
      ->type_name("DIR");
  sub->add_option_function<double>(
         "--end-time", [&options](const double& value) { options.end_time_s = value; },
         "End time of the run [s] (default: the example's own)")
      ->type_name("S");
  return sub;
}

int run_example_command(const ExampleCommandOptions& options, std::ostream& out, std::ostream& err) {
  require_known_example(options.name);
  const HybridAutomaton automaton = trady::examples::make_example(options.name);
  SimulationOptions simulation = trady::examples::example_options(options.name);
  if (options.end_time_s) simulation.end_time_s = *options.end_time_s;

  const Simulator simulator(automaton, simulation);
  const SimulationResult result = simulator.run();

  if (options.json) {
    out << result_to_json(automaton, result, false) << '\n';
  } else {
    out << "example " << options.name << ": status " << to_string(result.status) << " after " << result.events.size()
        << " event" << (result.events.size() == 1 ? "" : "s") << ", final time "
        << format_fixed(result.final_time_s, 12) << " s in " << automaton.location(result.final_location).name << '\n';
    out << '\n';
    print_events(out, automaton, result);
    out << "\nstatus:  " << to_string(result.status) << '\n';
    if (!result.message.empty()) out << "message: " << result.message << '\n';
    if (result.zeno) print_zeno(out, *result.zeno);
    out << '\n';
    print_statistics(out, result.statistics);
  }

  print_warnings(err, result.warnings);
  if (!options.output_directory.empty()) {
    write_result_files(options.output_directory, automaton, result);
    if (!options.json) out << "wrote trace.csv, events.csv and result.json to " << options.output_directory << '\n';
  }

  if (result.status == RunStatus::kCompleted || result.status == RunStatus::kZeno) return 0;
  err << "trady: example '" << options.name << "' stopped with status " << to_string(result.status);
  if (!result.message.empty()) err << ": " << result.message;
  err << '\n';
  return 1;
}

}  // namespace trady::cli
