#include "trady/automata/text_format.hpp"

#include <cstdint>
#include <cstdio>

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

std::string printable_name_problem(std::string_view text, std::size_t max_bytes) {
  if (text.size() > max_bytes) {
    return "is " + std::to_string(text.size()) + " bytes long; at most " + std::to_string(max_bytes) + " are allowed";
  }
  std::size_t i = 0;
  std::size_t character = 0;
  while (i < text.size()) {
    const auto lead = static_cast<unsigned char>(text[i]);
    std::size_t length = 0;
    std::uint32_t code = 0;
    if (lead < 0x80) {
      length = 1;
      code = lead;
    } else if ((lead & 0xE0) == 0xC0) {
      length = 2;
      code = lead & 0x1F;
    } else if ((lead & 0xF0) == 0xE0) {
      length = 3;
      code = lead & 0x0F;
    } else if ((lead & 0xF8) == 0xF0) {
      length = 4;
      code = lead & 0x07;
    }
    bool valid = length > 0 && i + length <= text.size();
    for (std::size_t k = 1; valid && k < length; ++k) {
      const auto c = static_cast<unsigned char>(text[i + k]);
      valid = (c & 0xC0) == 0x80;
      code = (code << 6) | (c & 0x3F);
    }
    // Overlong forms, surrogates and code points above U+10FFFF are not UTF-8 either.
    static constexpr std::uint32_t kSmallest[] = {0, 0, 0x80, 0x800, 0x10000};
    valid = valid && code >= kSmallest[length] && !(code >= 0xD800 && code <= 0xDFFF) && code <= 0x10FFFF;
    if (!valid) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02X", lead);
      return "is not valid UTF-8 (byte " + std::to_string(i) + " is " + hex + "); save the file as UTF-8";
    }
    if (code < 0x20 || code == 0x7F || (code >= 0x80 && code < 0xA0)) {
      char name[12];
      std::snprintf(name, sizeof name, "U+%04X", static_cast<unsigned>(code));
      return std::string("holds the control character ") + name + " at character " + std::to_string(character) +
             " (line breaks and tabs are not allowed in a name)";
    }
    i += length;
    ++character;
  }
  return {};
}

}  // namespace trady
