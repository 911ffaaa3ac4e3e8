#include "trady/automata/model.hpp"

#include <cmath>
#include <stdexcept>

#include "trady/automata/names.hpp"
#include "trady/automata/text_format.hpp"

namespace trady {
Model Model::make(std::string name, std::string description,
                  std::function<HybridAutomaton(const ParameterValues&)> build,
                  std::function<SimulationOptions(const ParameterValues&)> options) {
  Model m;
  m.name = std::move(name);
  m.description = std::move(description);
  m.parameters = build({}).declarations().parameters;
  for (const auto& p : m.parameters) {
    if (!(p.min <= p.default_value && p.default_value <= p.max)) {
      throw std::invalid_argument("model '" + m.name + "': the default of parameter '" + p.name + "' (" +
                                  format_number(p.default_value) + ") lies outside its range [" + format_number(p.min) +
                                  ", " + format_number(p.max) + "]");
    }
  }
  m.build = std::move(build);
  m.options = std::move(options);
  return m;
}

ParameterValues Model::defaults() const {
  ParameterValues v;
  for (const auto& p : parameters) v.push_back(p.default_value);
  return v;
}

std::size_t Model::parameter_index(std::string_view name) const {
  std::vector<std::string> known;
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    if (parameters[i].name == name) return i;
    known.push_back(parameters[i].name);
  }
  throw std::invalid_argument("model '" + this->name + "' has no parameter '" + std::string(name) + "'" +
                              did_you_mean(name, known) + "; its parameters are: " + list_names(known));
}

ParameterValues Model::with(const std::map<std::string, double>& values) const {
  ParameterValues v = defaults();
  for (const auto& [name, value] : values) v[parameter_index(name)] = value;
  check_values(v);
  return v;
}

void Model::check_values(const ParameterValues& values) const {
  if (values.size() != parameters.size()) {
    throw std::invalid_argument("model '" + name + "' takes " + std::to_string(parameters.size()) +
                                " parameter values, got " + std::to_string(values.size()));
  }
  for (std::size_t i = 0; i < values.size(); ++i) {
    const ParameterSpec& p = parameters[i];
    if (!(std::isfinite(values[i]) && values[i] >= p.min && values[i] <= p.max)) {
      throw std::invalid_argument("model '" + name + "': parameter '" + p.name + "' = " + format_number(values[i]) +
                                  (p.unit.empty() ? "" : " " + p.unit) + " lies outside its range [" +
                                  format_number(p.min) + ", " + format_number(p.max) + "]");
    }
  }
}

void ModelRegistry::add(Model model) {
  if (const std::string problem = printable_name_problem(model.name, 100); !problem.empty() || model.name.empty()) {
    throw std::invalid_argument("a model's name must be printable and not empty: " + problem);
  }
  if (find(model.name) != nullptr) throw std::invalid_argument("model '" + model.name + "' is already registered");
  models_.push_back(std::move(model));
}

const Model* ModelRegistry::find(std::string_view name) const {
  for (const auto& m : models_) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

const Model& ModelRegistry::get(std::string_view name) const {
  if (const Model* m = find(name)) return *m;
  const auto known = names();
  throw std::invalid_argument("unknown model '" + std::string(name) + "'" + did_you_mean(name, known) +
                              "; the models are: " + list_names(known));
}

std::vector<std::string> ModelRegistry::names() const {
  std::vector<std::string> out;
  for (const auto& m : models_) out.push_back(m.name);
  return out;
}

}  // namespace trady
