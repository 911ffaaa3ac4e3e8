#pragma once
// A model: a family of automata indexed by its declared parameters, with the simulation options it
// is meant to run with. Verification (campaigns, falsification, property tests) and the command
// line work on models: they draw or search the parameters, build the automaton, and run it.
//
//   ModelRegistry registry;
//   registry.add(Model::make("bouncing_ball", "a ball that bounces", build, options));
//   const Model& m = registry.get("bouncing_ball");
//   const HybridAutomaton a = m.build(m.defaults());

#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "trady/automata/hybrid_automaton.hpp"
#include "trady/automata/simulation_options.hpp"

namespace trady {

/// One value per declared parameter, in declaration order.
using ParameterValues = std::vector<double>;

struct Model {
  std::string name;
  std::string description;
  /// The parameters build() reads, with units, defaults and ranges: the automaton's own
  /// declarations (HybridAutomaton::declarations().parameters of the default build).
  std::vector<ParameterSpec> parameters;
  /// The automaton for the given values (checked by check_values() before the call).
  std::function<HybridAutomaton(const ParameterValues&)> build;
  /// The options its runs use for those values.
  std::function<SimulationOptions(const ParameterValues&)> options;
  /// The model's own inputs for those values (a scenario's operator commands), merged into every
  /// run's timeline before the inputs a campaign or a property test adds; empty: none.
  std::function<InputTimeline(const ParameterValues&)> base_inputs;

  /// A model whose parameters are those the automaton built from no values declares; build() then
  /// receives a full vector (the defaults where a caller gave none).
  /// @throws std::invalid_argument if the automaton's declared defaults lie outside their ranges.
  static Model make(std::string name, std::string description,
                    std::function<HybridAutomaton(const ParameterValues&)> build,
                    std::function<SimulationOptions(const ParameterValues&)> options);

  [[nodiscard]] ParameterValues defaults() const;
  /// Index of a parameter by name.
  /// @throws std::invalid_argument naming the unknown parameter, the nearest and the known ones.
  [[nodiscard]] std::size_t parameter_index(std::string_view name) const;
  /// The defaults with some values set by name.
  /// @throws std::invalid_argument as parameter_index() and check_values().
  [[nodiscard]] ParameterValues with(const std::map<std::string, double>& values) const;
  /// @throws std::invalid_argument for a wrong count or a value outside its range (naming it,
  /// its unit and its range).
  void check_values(const ParameterValues& values) const;
};

/// Models by name: the shipped examples, the mission, and what plug-ins add.
class ModelRegistry {
 public:
  /// @throws std::invalid_argument for a name already registered or an invalid name.
  void add(Model model);
  [[nodiscard]] const Model* find(std::string_view name) const;
  /// @throws std::invalid_argument naming the unknown model, the nearest and the known ones.
  [[nodiscard]] const Model& get(std::string_view name) const;
  [[nodiscard]] std::vector<std::string> names() const;

 private:
  std::vector<Model> models_;
};

}  // namespace trady
