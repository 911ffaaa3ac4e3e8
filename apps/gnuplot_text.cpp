#include "gnuplot_text.hpp"

namespace trady::cli {
namespace {

bool control(char ch) {
  const auto c = static_cast<unsigned char>(ch);
  return c < 0x20 || c == 0x7f;
}

}  // namespace

std::string gnuplot_string(std::string_view text) {
  std::string out = "\"";
  for (char c : text) {
    if (control(c)) {
      out += ' ';
      continue;
    }
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + '"';
}

std::string gnuplot_comment(std::string_view text) {
  std::string out;
  for (char c : text) out += control(c) ? ' ' : c;
  while (!out.empty() && out.back() == '\\') out.pop_back();
  return out;
}

std::string shell_quoted(std::string_view text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace trady::cli
