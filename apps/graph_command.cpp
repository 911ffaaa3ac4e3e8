#include "graph_command.hpp"

#include <algorithm>
#include <ostream>
#include <stdexcept>

#include "text_table.hpp"
#include "trady/automata/graph_analysis.hpp"
#include "trady/examples/registry.hpp"

namespace trady::cli {
namespace {

const char* yes_no(bool value) { return value ? "yes" : "no"; }

bool contains(const std::vector<LocationId>& ids, LocationId id) {
  return std::find(ids.begin(), ids.end(), id) != ids.end();
}

std::vector<std::string> location_names(const HybridAutomaton& h, const std::vector<LocationId>& ids) {
  std::vector<std::string> names;
  for (LocationId id : ids) names.push_back(h.location(id).name);
  return names;
}

HybridAutomaton load_model(const std::string& model) {
  const auto names = trady::examples::example_names();
  if (std::find(names.begin(), names.end(), model) == names.end()) {
    throw std::invalid_argument("unknown model '" + model + "'; known models: " + join(names));
  }
  return trady::examples::make_example(model);
}

void print_text(std::ostream& out, const HybridAutomaton& h, const GraphAnalysis& a) {
  using Align = TextTable::Align;
  out << "automaton " << h.name() << ": " << h.location_count() << " location" << (h.location_count() == 1 ? "" : "s")
      << ", " << h.edge_count() << " edge" << (h.edge_count() == 1 ? "" : "s") << ", initial location "
      << h.location(h.initial_location()).name << "\n\n";

  out << "locations\n";
  TextTable locations({"id", "name", "dim", "terminal", "reachable", "invariant"},
                      {Align::kRight, Align::kLeft, Align::kRight});
  for (LocationId v = 0; v < h.location_count(); ++v) {
    const Location& loc = h.location(v);
    locations.add_row({std::to_string(v), loc.name, std::to_string(loc.dimension), yes_no(loc.terminal),
                       yes_no(contains(a.reachable, v)), loc.invariant.describe()});
  }
  locations.print(out);

  out << "\nedges\n";
  if (h.edge_count() == 0) {
    out << "  none\n";
  } else {
    TextTable edges(
        {"id", "label", "source", "", "target", "guard", "priority", "urgent"},
        {Align::kRight, Align::kLeft, Align::kLeft, Align::kLeft, Align::kLeft, Align::kLeft, Align::kRight});
    for (EdgeId e = 0; e < h.edge_count(); ++e) {
      const Edge& edge = h.edge(e);
      edges.add_row({std::to_string(e), edge.label, h.location(h.source(e)).name, "→", h.location(h.target(e)).name,
                     edge.guard.describe(), std::to_string(edge.priority), yes_no(edge.urgent)});
    }
    edges.print(out);
  }

  out << "\nanalysis\n";
  TextTable analysis({"question", "answer"});
  analysis.add_row({"unreachable locations", join(location_names(h, a.unreachable), ", ", "none")});
  analysis.add_row({"deadlocks", join(location_names(h, a.deadlocks), ", ", "none")});
  for (std::size_t c = 0; c < a.strongly_connected_components.size(); ++c) {
    analysis.add_row({"strongly connected component " + std::to_string(c + 1),
                      "{" + join(location_names(h, a.strongly_connected_components[c])) + "}"});
  }
  if (a.zeno_candidate_cycles.empty()) analysis.add_row({"zeno-candidate cycles", "none"});
  for (std::size_t c = 0; c < a.zeno_candidate_cycles.size(); ++c) {
    std::vector<std::string> steps;
    for (EdgeId e : a.zeno_candidate_cycles[c]) steps.push_back(h.describe_edge(e));
    analysis.add_row({"zeno-candidate cycle " + std::to_string(c + 1), join(steps, ", ")});
  }
  analysis.print(out);
}

}  // namespace

CLI::App* add_graph_command(CLI::App& app, GraphCommandOptions& options) {
  CLI::App* sub = app.add_subcommand("graph", "Show a model's locations and edges and analyse its graph");
  sub->add_option("MODEL", options.model, "Model to analyse, one of: " + join(trady::examples::example_names()))
      ->required()
      ->type_name("");
  sub->add_option("--format", options.format, "Output: text (aligned tables), dot (Graphviz) or json")
      ->check(CLI::IsMember({"text", "dot", "json"}))
      ->capture_default_str();
  return sub;
}

int run_graph_command(const GraphCommandOptions& options, std::ostream& out) {
  const HybridAutomaton automaton = load_model(options.model);
  const GraphAnalysis analysis = analyze_graph(automaton);
  if (options.format == "dot") {
    out << to_dot(automaton, &analysis);
  } else if (options.format == "json") {
    out << to_json(automaton, analysis) << '\n';
  } else if (options.format == "text") {
    print_text(out, automaton, analysis);
  } else {
    throw std::invalid_argument("unknown format '" + options.format + "'; use text, dot or json");
  }
  return 0;
}

}  // namespace trady::cli
