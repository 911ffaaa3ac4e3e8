#pragma once
// Text that reaches gnuplot or /bin/sh from a scenario (its name, labels): quoted once, here, so
// that no character of an input file can end a string, a comment or a script line.

#include <string>
#include <string_view>

namespace trady::cli {

/// A double-quoted gnuplot string literal: '"' and '\' escaped, every control character (a line
/// break ends a gnuplot command) replaced by a space.
[[nodiscard]] std::string gnuplot_string(std::string_view text);
/// Text for a gnuplot '#' comment line: every control character replaced by a space, so the
/// comment cannot be ended early (a '\' at its end would continue it onto the next line: dropped).
[[nodiscard]] std::string gnuplot_comment(std::string_view text);
/// A single-quoted word for /bin/sh ('\'' for a quote inside).
[[nodiscard]] std::string shell_quoted(std::string_view text);

}  // namespace trady::cli
