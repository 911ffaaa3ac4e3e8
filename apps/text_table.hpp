#pragma once
// Plain-text tables with aligned columns, and number formatting for the command line.

#include <iosfwd>
#include <string>
#include <vector>

namespace trady::cli {

/// Rows of cells printed with every column padded to its widest cell (width counted in UTF-8 code
/// points, so "→" and "∧" take one column).
class TextTable {
 public:
  enum class Align { kLeft, kRight };

  explicit TextTable(std::vector<std::string> header, std::vector<Align> alignment = {});

  /// Appends a row (missing cells are blank, extra cells are an error).
  /// @throws std::invalid_argument when the row has more cells than the header.
  void add_row(std::vector<std::string> cells);
  [[nodiscard]] bool empty() const { return rows_.empty(); }

  /// Writes the header, a rule and the rows, each line prefixed with `indent`.
  void print(std::ostream& out, const std::string& indent = "  ") const;

 private:
  std::vector<std::string> header_;
  std::vector<Align> alignment_;
  std::vector<std::vector<std::string>> rows_;
};

/// Display width of a UTF-8 string in code points.
std::size_t display_width(const std::string& text);
/// printf-style "%.<digits>f".
std::string format_fixed(double value, int digits);
/// "%.<digits>e", or "+inf" / "-inf" / "nan".
std::string format_scientific(double value, int digits);
/// "a, b, c" (or `empty_text` for no items).
std::string join(const std::vector<std::string>& items, const std::string& separator = ", ",
                 const std::string& empty_text = "");

}  // namespace trady::cli
