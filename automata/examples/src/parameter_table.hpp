#pragma once
// One table per example ties its parameter struct's fields to the parameters its automaton
// declares (name, unit, range) and to the values a campaign or a falsifier passes back.

#include <algorithm>
#include <array>
#include <cstddef>
#include <stdexcept>

#include "trady/automata/builder.hpp"
#include "trady/automata/model.hpp"

namespace trady::examples::detail {

template <typename Parameters>
struct ParameterField {
  const char* name;
  const char* unit;
  double Parameters::*member;
  double min;
  double max;
  const char* description;
};

/// Declares every field with the value this automaton was built with (so that a spec naming the
/// parameter reads it) and the family's range, widened to hold that value if it lies outside.
template <typename Parameters, std::size_t N>
void declare_parameters(AutomatonBuilder& builder, const std::array<ParameterField<Parameters>, N>& table,
                        const Parameters& values) {
  for (const auto& f : table) {
    const double v = values.*f.member;
    builder.parameter(f.name, f.unit, v, std::min(f.min, v), std::max(f.max, v), f.description);
  }
}

/// The struct for values in table order (no values: the defaults).
template <typename Parameters, std::size_t N>
Parameters parameters_from(const std::array<ParameterField<Parameters>, N>& table, const ParameterValues& values) {
  Parameters p;
  if (values.empty()) return p;
  if (values.size() != N) {
    throw std::invalid_argument("expected " + std::to_string(N) + " parameter values, got " +
                                std::to_string(values.size()));
  }
  for (std::size_t i = 0; i < N; ++i) p.*table[i].member = values[i];
  return p;
}

}  // namespace trady::examples::detail
