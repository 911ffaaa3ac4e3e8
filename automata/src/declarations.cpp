#include "trady/automata/declarations.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "trady/automata/names.hpp"

namespace trady {
namespace {

template <typename Item>
int index_of(const std::vector<Item>& items, const std::string& name) {
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (items[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace

int AutomatonInterface::input_index(const std::string& name) const { return index_of(inputs, name); }
int AutomatonInterface::action_index(const std::string& name) const { return index_of(actions, name); }
int AutomatonInterface::parameter_index(const std::string& name) const { return index_of(parameters, name); }

void check_timeline(const AutomatonInterface& declarations, const InputTimeline& timeline) {
  double previous = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < timeline.size(); ++i) {
    const InputEvent& event = timeline[i];
    std::ostringstream where;
    where.precision(17);
    where << "input timeline, event " << i << " ('" << event.input << "' at t = " << event.time_s << " s): ";
    auto fail = [&](const std::string& what) { throw std::invalid_argument(where.str() + what); };
    if (!std::isfinite(event.time_s)) fail("the time must be finite");
    if (event.time_s < previous) fail("times must not decrease; sort the timeline");
    previous = event.time_s;
    const int k = declarations.input_index(event.input);
    if (k < 0) {
      std::vector<std::string_view> known;
      std::string list;
      for (const InputSpec& s : declarations.inputs) {
        known.push_back(s.name);
        list += (list.empty() ? "" : ", ") + s.name;
      }
      fail("the automaton declares no such input (it declares: " + (list.empty() ? std::string("none") : list) + ")" +
           did_you_mean(event.input, known));
    }
    const InputSpec& spec = declarations.inputs[static_cast<std::size_t>(k)];
    if (event.arguments.size() != spec.parameters.size()) {
      std::string names;
      for (const ParameterSpec& p : spec.parameters) names += (names.empty() ? "" : ", ") + p.name;
      fail(std::to_string(event.arguments.size()) + " arguments, the input takes " +
           std::to_string(spec.parameters.size()) + (names.empty() ? "" : " (" + names + ")"));
    }
    for (std::size_t j = 0; j < spec.parameters.size(); ++j) {
      const ParameterSpec& p = spec.parameters[j];
      const double v = event.arguments[j];
      if (!(std::isfinite(v) && v >= p.min && v <= p.max)) {
        std::ostringstream msg;
        msg.precision(17);
        msg << "argument '" << p.name << "' = " << v << (p.unit.empty() ? "" : " " + p.unit)
            << " is outside its range [" << p.min << ", " << p.max << "]";
        fail(msg.str());
      }
    }
  }
}

}  // namespace trady
