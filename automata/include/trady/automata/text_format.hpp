#pragma once
// How every output file of trady writes numbers and text cells: one rule for CSV, JSON-adjacent
// text, reports and plot tables.

#include <string>
#include <string_view>

#include "trady/guards/state.hpp"

namespace trady {

/// The shortest text that reads back as the same double (std::to_chars); "nan", "inf", "-inf".
[[nodiscard]] std::string format_number(double value);

/// A CSV cell (RFC 4180): quoted, with quotes doubled, only when it holds a comma, a quote or a
/// line break.
[[nodiscard]] std::string csv_cell(std::string_view text);

/// A state as one cell: its components in format_number(), separated by ';'.
[[nodiscard]] std::string state_cell(ConstStateRef x);

}  // namespace trady
