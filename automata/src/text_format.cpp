#include "trady/automata/text_format.hpp"

#include <charconv>
#include <cmath>

namespace trady {

std::string format_number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
  return {buffer, end};
}

std::string csv_cell(std::string_view text) {
  if (text.find_first_of(",\"\n\r") == std::string_view::npos) return std::string(text);
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + '"';
}

std::string state_cell(ConstStateRef x) {
  std::string cell;
  for (Eigen::Index i = 0; i < x.size(); ++i) cell += (i ? ";" : "") + format_number(x[i]);
  return cell;
}

}  // namespace trady
