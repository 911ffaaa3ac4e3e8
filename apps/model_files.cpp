#include "model_files.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "trady/automata/text_format.hpp"

namespace trady::cli {
namespace {

[[noreturn]] void fail_at(const std::string& path, const YAML::Node& node, const std::string& what) {
  const YAML::Mark m = node.Mark();
  std::string where = path;
  if (m.line >= 0) where += ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
  throw std::invalid_argument(where + ": " + what);
}

YAML::Node load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": cannot read the file");
  try {
    return YAML::Load(in);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(path + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                                ": not valid YAML: " + e.msg);
  }
}

std::optional<double> parse_number(std::string_view text) {
  while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
  while (!text.empty() && text.back() == ' ') text.remove_suffix(1);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  double v = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

double number(const std::string& path, const YAML::Node& node, const std::string& key) {
  if (!node.IsScalar()) fail_at(path, node, key + ": expected a number");
  const auto v = parse_number(node.Scalar());
  if (!v) fail_at(path, node, key + ": expected a finite number, got '" + node.Scalar() + "'");
  return *v;
}

Distribution distribution(const std::string& path, const YAML::Node& node, const std::string& key) {
  if (!node.IsScalar()) fail_at(path, node, key + ": expected a number or uniform(lo, hi), normal(mean, sd), fixed(v)");
  const std::string text = node.Scalar();
  if (const auto v = parse_number(text)) return Distribution::fixed(*v);
  const auto open = text.find('(');
  const auto close = text.rfind(')');
  if (open == std::string::npos || close != text.size() - 1) {
    fail_at(path, node, key + ": expected a number or uniform(lo, hi), normal(mean, sd), fixed(v), got '" + text + "'");
  }
  const std::string kind = text.substr(0, open);
  std::vector<double> args;
  std::stringstream inner(text.substr(open + 1, close - open - 1));
  for (std::string item; std::getline(inner, item, ',');) {
    const auto v = parse_number(item);
    if (!v) fail_at(path, node, key + ": '" + item + "' in '" + text + "' is not a finite number");
    args.push_back(*v);
  }
  if (kind == "fixed" && args.size() == 1) return Distribution::fixed(args[0]);
  if (kind == "uniform" && args.size() == 2) return Distribution::uniform(args[0], args[1]);
  if (kind == "normal" && args.size() == 2) return Distribution::normal(args[0], args[1]);
  fail_at(path, node, key + ": expected uniform(lo, hi), normal(mean, sd) or fixed(v), got '" + text + "'");
}

void only_keys(const std::string& path, const YAML::Node& map, const std::vector<std::string>& keys,
               const std::string& where) {
  if (!map.IsMap()) fail_at(path, map, where + ": expected a mapping");
  for (const auto& kv : map) {
    const std::string k = kv.first.as<std::string>();
    if (std::find(keys.begin(), keys.end(), k) == keys.end()) {
      std::string list;
      for (const auto& known : keys) list += (list.empty() ? "" : ", ") + known;
      fail_at(path, kv.first, where + ": unknown key '" + k + "'; the keys are: " + list);
    }
  }
}

// Runs `f` and rethrows its std::invalid_argument with the node's place in the file.
template <typename F>
auto at_node(const std::string& path, const YAML::Node& node, F&& f) {
  try {
    return f();
  } catch (const std::invalid_argument& e) {
    fail_at(path, node, e.what());
  }
}

}  // namespace

std::vector<std::pair<int, std::string>> read_spec_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": cannot read the spec file");
  std::vector<std::pair<int, std::string>> specs;
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    const auto last = line.find_last_not_of(" \t\r");
    specs.emplace_back(number, line.substr(first, last - first + 1));
  }
  if (specs.empty()) throw std::invalid_argument(path + ": the spec file holds no spec (one formula per line)");
  return specs;
}

CampaignPlan read_plan_file(const std::string& path, const Model& model) {
  const YAML::Node root = load(path);
  CampaignPlan plan;
  if (root.IsNull()) return plan;
  only_keys(path, root, {"parameters", "inputs"}, "plan");
  if (const YAML::Node p = root["parameters"]) {
    if (!p.IsMap()) fail_at(path, p, "parameters: expected a mapping of parameter names to distributions");
    for (const auto& kv : p) {
      const std::string name = kv.first.as<std::string>();
      at_node(path, kv.first, [&] { return model.parameter_index(name); });
      plan.parameters[name] = distribution(path, kv.second, "parameters." + name);
    }
  }
  if (const YAML::Node inputs = root["inputs"]) {
    if (!inputs.IsSequence()) fail_at(path, inputs, "inputs: expected a list of {input, time_s, arguments}");
    for (std::size_t k = 0; k < inputs.size(); ++k) {
      const YAML::Node item = inputs[k];
      const std::string where = "inputs[" + std::to_string(k) + "]";
      only_keys(path, item, {"input", "time_s", "arguments"}, where);
      if (!item["input"]) fail_at(path, item, where + ": missing 'input' (the declared input's name)");
      InputDraw d;
      d.input = item["input"].as<std::string>();
      if (item["time_s"]) d.time_s = distribution(path, item["time_s"], where + ".time_s");
      if (const YAML::Node args = item["arguments"]) {
        if (!args.IsMap()) fail_at(path, args, where + ".arguments: expected a mapping of argument names");
        for (const auto& kv : args) {
          const std::string name = kv.first.as<std::string>();
          d.arguments[name] = distribution(path, kv.second, where + ".arguments." + name);
        }
      }
      plan.inputs.push_back(std::move(d));
      // Names and ranges are checked per input so that the error points at it.
      CampaignPlan one;
      one.inputs.push_back(plan.inputs.back());
      at_node(path, item, [&] {
        one.check(model);
        return 0;
      });
    }
  }
  at_node(path, root, [&] {
    plan.check(model);
    return 0;
  });
  return plan;
}

RunFile read_run_file(const std::string& path, const Model& model) {
  const YAML::Node root = load(path);
  only_keys(path, root, {"model", "parameters", "inputs", "seed", "end_time_s", "specs"}, "run file");
  RunFile run;
  run.model = root["model"] ? root["model"].as<std::string>() : model.name;
  if (run.model != model.name) {
    fail_at(path, root["model"], "the run is of model '" + run.model + "', not '" + model.name + "'");
  }
  std::map<std::string, double> values;
  if (const YAML::Node p = root["parameters"]) {
    if (!p.IsMap()) fail_at(path, p, "parameters: expected a mapping of parameter names to numbers");
    for (const auto& kv : p) {
      const std::string name = kv.first.as<std::string>();
      at_node(path, kv.first, [&] { return model.parameter_index(name); });
      values[name] = number(path, kv.second, "parameters." + name);
    }
  }
  run.draw.parameters = at_node(path, root, [&] { return model.with(values); });
  const HybridAutomaton automaton = model.build(run.draw.parameters);
  if (const YAML::Node inputs = root["inputs"]) {
    if (!inputs.IsSequence()) fail_at(path, inputs, "inputs: expected a list of {time_s, input, arguments}");
    for (std::size_t k = 0; k < inputs.size(); ++k) {
      const YAML::Node item = inputs[k];
      const std::string where = "inputs[" + std::to_string(k) + "]";
      only_keys(path, item, {"time_s", "input", "arguments"}, where);
      if (!item["input"] || !item["time_s"]) fail_at(path, item, where + ": needs 'time_s' and 'input'");
      InputEvent e;
      e.input = item["input"].as<std::string>();
      e.time_s = number(path, item["time_s"], where + ".time_s");
      const int index = automaton.declarations().input_index(e.input);
      if (index >= 0) {
        const InputSpec& spec = automaton.declarations().inputs[static_cast<std::size_t>(index)];
        std::map<std::string, double> given;
        if (const YAML::Node args = item["arguments"]) {
          if (!args.IsMap()) fail_at(path, args, where + ".arguments: expected a mapping of argument names");
          for (const auto& kv : args) given[kv.first.as<std::string>()] = number(path, kv.second, where + ".arguments");
        }
        for (const ParameterSpec& p : spec.parameters) {
          const auto it = given.find(p.name);
          e.arguments.push_back(it == given.end() ? p.default_value : it->second);
          if (it != given.end()) given.erase(it);
        }
        if (!given.empty())
          fail_at(path, item, where + ": input '" + e.input + "' has no argument '" + given.begin()->first + "'");
      }
      run.draw.inputs.push_back(std::move(e));
      at_node(path, item, [&] {
        check_timeline(automaton.declarations(), run.draw.inputs);
        return 0;
      });
    }
  }
  if (const YAML::Node t = root["end_time_s"]) run.end_time_s = number(path, t, "end_time_s");
  if (const YAML::Node s = root["seed"]) {
    try {
      run.draw.seed = s.as<std::uint64_t>();
    } catch (const YAML::Exception&) {
      fail_at(path, s, "seed: expected an unsigned 64-bit integer, got '" + s.Scalar() + "'");
    }
  }
  if (const YAML::Node s = root["specs"]) {
    if (!s.IsSequence()) fail_at(path, s, "specs: expected a list of formulas");
    for (const auto& f : s) run.specs.push_back(f.as<std::string>());
  }
  return run;
}

std::string run_file_text(const Model& model, const RunFile& run, const std::string& comment) {
  YAML::Emitter y;
  y << YAML::Comment(comment) << YAML::Newline;
  y << YAML::BeginMap;
  y << YAML::Key << "model" << YAML::Value << model.name;
  y << YAML::Key << "parameters" << YAML::Value << YAML::BeginMap;
  for (std::size_t i = 0; i < model.parameters.size(); ++i) {
    y << YAML::Key << model.parameters[i].name << YAML::Value << format_number(run.draw.parameters[i]);
  }
  y << YAML::EndMap;
  y << YAML::Key << "inputs" << YAML::Value << YAML::BeginSeq;
  const HybridAutomaton automaton = model.build(run.draw.parameters);
  for (const InputEvent& e : run.draw.inputs) {
    y << YAML::Flow << YAML::BeginMap << YAML::Key << "time_s" << YAML::Value << format_number(e.time_s);
    y << YAML::Key << "input" << YAML::Value << e.input;
    const int index = automaton.declarations().input_index(e.input);
    y << YAML::Key << "arguments" << YAML::Value << YAML::BeginMap;
    if (index >= 0) {
      const InputSpec& spec = automaton.declarations().inputs[static_cast<std::size_t>(index)];
      for (std::size_t j = 0; j < spec.parameters.size(); ++j) {
        y << YAML::Key << spec.parameters[j].name << YAML::Value << format_number(e.arguments[j]);
      }
    }
    y << YAML::EndMap << YAML::EndMap;
  }
  y << YAML::EndSeq;
  y << YAML::Key << "seed" << YAML::Value << run.draw.seed;
  if (run.end_time_s) y << YAML::Key << "end_time_s" << YAML::Value << format_number(*run.end_time_s);
  if (!run.specs.empty()) {
    y << YAML::Key << "specs" << YAML::Value << YAML::BeginSeq;
    for (const auto& s : run.specs) y << YAML::SingleQuoted << s;
    y << YAML::EndSeq;
  }
  y << YAML::EndMap;
  return std::string(y.c_str()) + "\n";
}

ParameterValues apply_parameter_assignments(const Model& model, ParameterValues values,
                                            const std::vector<std::string>& assignments) {
  for (const auto& a : assignments) {
    const auto eq = a.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw std::invalid_argument("--param '" + a + "': expected NAME=VALUE");
    }
    const auto v = parse_number(std::string_view(a).substr(eq + 1));
    if (!v) throw std::invalid_argument("--param '" + a + "': the value is not a finite number");
    values[model.parameter_index(a.substr(0, eq))] = *v;
  }
  model.check_values(values);
  return values;
}

}  // namespace trady::cli
