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

/// What is wrong with `text` as a name that travels into file names' neighbours, reports, JSON,
/// CSV and plot scripts (a scenario's or an automaton's name): empty when it is valid UTF-8 of at
/// most `max_bytes` bytes without control characters (line breaks, tabs, DEL, C1); otherwise a
/// sentence that says which byte or character is wrong and where.
[[nodiscard]] std::string printable_name_problem(std::string_view text, std::size_t max_bytes = 200);

}  // namespace trady
