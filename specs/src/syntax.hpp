#pragma once
// The lexical rules the parser and the printer share: which words are reserved and which names can
// be written without backticks.

#include <string_view>

namespace trady::specs::detail {

/// Operator words, constants and function names: a signal, location or label with one of these
/// names is written in backticks (`G`).
[[nodiscard]] bool is_keyword(std::string_view word);
/// The function names of expressions.
[[nodiscard]] bool is_function(std::string_view word);
/// A name the lexer reads as one token and that is not a keyword: an identifier, then any number of
/// ".part" (letters, digits, '_') and "[digits]" suffixes.
[[nodiscard]] bool is_plain_name(std::string_view name);

}  // namespace trady::specs::detail
