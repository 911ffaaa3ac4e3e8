#pragma once
// Reading STL formulas from text.
//
// Grammar (lowest precedence first; binary operators are left-associative except ->):
//   formula    := implies ('<->' implies)*
//   implies    := or ('->' implies)?                      also: implies
//   or         := and (('|' | '||' | 'or') and)*
//   and        := until (('&' | '&&' | 'and') until)*
//   until      := unary (('U' | 'S' | 'until' | 'since') interval? unary)*
//   unary      := ('!' | 'not') unary
//               | ('G' | 'F' | 'H' | 'O' | 'always' | 'eventually' | 'historically' | 'once') interval? unary
//               | primary
//   primary    := 'true' | 'false' | 'in' '(' name ')' | 'event' '(' name ')' | '(' formula ')' | comparison
//   comparison := expression ('<' | '<=' | '>' | '>=') expression
//   expression := term (('+' | '-') term)*;  term := factor (('*' | '/') factor)*
//   factor     := number | 'inf' | name | function '(' expression (',' expression)* ')' | '-' factor | '(' expression
//   ')' interval   := '[' number ',' (number | 'inf') ']'        seconds, 0 ≤ lower ≤ upper name       := identifier
//   ('.' part | '[' digits ']')*   or any text in backticks (`` doubles a backtick)
// Functions: abs, sqrt, exp, log (one argument), min, max (two or more). An operator without an
// interval has the window [0, inf]. `G x > 0 & y > 0` reads as `(G x > 0) & (y > 0)`.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

#include "trady/specs/formula.hpp"

namespace trady::specs {

/// A specification that cannot be read or evaluated: what() says where (column, with the text and a
/// caret under the place) and what was expected there.
class SpecError : public std::invalid_argument {
 public:
  SpecError(std::string_view text, std::size_t position, const std::string& problem);
  [[nodiscard]] std::size_t position() const { return position_; }  ///< byte offset into the text
  [[nodiscard]] std::size_t column() const { return column_; }      ///< 1-based, in characters
  [[nodiscard]] const std::string& problem() const { return problem_; }

 private:
  std::size_t position_;
  std::size_t column_;
  std::string problem_;
};

/// @throws SpecError for text that is not a formula of the grammar above.
[[nodiscard]] Formula parse_formula(std::string_view text);

}  // namespace trady::specs
