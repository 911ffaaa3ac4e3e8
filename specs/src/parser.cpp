#include "trady/specs/parser.hpp"

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <optional>
#include <vector>

#include "syntax.hpp"

namespace trady::specs {

namespace detail {

namespace {
constexpr std::array<std::string_view, 24> kKeywords = {
    "G",   "F",   "H",  "O",       "U",    "S",     "always", "eventually", "historically", "once", "until", "since",
    "not", "and", "or", "implies", "true", "false", "in",     "event",      "inf",          "abs",  "min",   "max"};
constexpr std::array<std::string_view, 6> kFunctions = {"abs", "min", "max", "sqrt", "exp", "log"};

bool identifier_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0 || c == '_'; }
bool identifier_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_'; }
bool temporal_letter(std::string_view w) {
  return w.size() == 1 && std::string_view("GFHOUS").find(w[0]) != std::string_view::npos;
}

// The length of the plain name at the start of `text` (0 if none), the lexer's rule.
std::size_t plain_name_length(std::string_view text) {
  if (text.empty() || !identifier_start(text[0])) return 0;
  std::size_t i = 1;
  while (i < text.size() && identifier_char(text[i])) ++i;
  const bool temporal = temporal_letter(text.substr(0, i));
  for (;;) {
    if (i + 1 < text.size() && text[i] == '.' && identifier_char(text[i + 1])) {
      i += 2;
      while (i < text.size() && identifier_char(text[i])) ++i;
      continue;
    }
    if (!temporal && i < text.size() && text[i] == '[') {
      std::size_t j = i + 1;
      while (j < text.size() && std::isdigit(static_cast<unsigned char>(text[j])) != 0) ++j;
      if (j > i + 1 && j < text.size() && text[j] == ']') {
        i = j + 1;
        continue;
      }
    }
    return i;
  }
}
}  // namespace

bool is_keyword(std::string_view word) {
  for (auto k : kKeywords) {
    if (k == word) return true;
  }
  return is_function(word);
}

bool is_function(std::string_view word) {
  for (auto f : kFunctions) {
    if (f == word) return true;
  }
  return false;
}

bool is_plain_name(std::string_view name) {
  return !name.empty() && plain_name_length(name) == name.size() && !is_keyword(name);
}

}  // namespace detail

namespace {

std::size_t column_of(std::string_view text, std::size_t position) {
  std::size_t column = 1;
  for (std::size_t i = 0; i < position && i < text.size(); ++i) {
    if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) ++column;  // count code points
  }
  return column;
}

std::string error_message(std::string_view text, std::size_t position, const std::string& problem) {
  std::string shown;
  for (char c : text) shown += (c == '\n' || c == '\r' || c == '\t') ? ' ' : c;
  const std::size_t column = column_of(text, position);
  return "spec at column " + std::to_string(column) + ": " + problem + "\n  " + shown + "\n  " +
         std::string(column - 1, ' ') + "^";
}

}  // namespace

SpecError::SpecError(std::string_view text, std::size_t position, const std::string& problem)
    : std::invalid_argument(error_message(text, position, problem)),
      position_(position),
      column_(column_of(text, position)),
      problem_(problem) {}

namespace {

enum class Tok {
  kEnd,
  kName,  // a plain name or keyword, or a backtick-quoted name (quoted = true)
  kNumber,
  kLParen,
  kRParen,
  kLBracket,
  kRBracket,
  kComma,
  kNot,      // !
  kAnd,      // & &&
  kOr,       // | ||
  kImplies,  // ->
  kIff,      // <->
  kLess,
  kLessEqual,
  kGreater,
  kGreaterEqual,
  kEqual,     // == (refused with a hint)
  kNotEqual,  // != (refused with a hint)
  kPlus,
  kMinus,
  kStar,
  kSlash,
};

struct Token {
  Tok kind = Tok::kEnd;
  std::size_t position = 0;
  std::size_t length = 0;
  std::string text;  // a name's text (unquoted)
  bool quoted = false;
  double number = 0.0;
};

class Parser {
 public:
  explicit Parser(std::string_view text) : text_(text) { tokenize(); }

  Formula parse() {
    Formula f = formula();
    if (peek().kind != Tok::kEnd) fail(peek(), "expected an operator (&, |, ->, <->, U, S) or the end of the spec");
    return f;
  }

 private:
  [[noreturn]] void fail(std::size_t position, const std::string& problem) const {
    throw SpecError(text_, position, problem);
  }
  [[noreturn]] void fail(const Token& t, const std::string& expected) const {
    fail(t.position, expected + ", found " + describe(t));
  }

  std::string describe(const Token& t) const {
    if (t.kind == Tok::kEnd) return "the end of the spec";
    return "'" + std::string(text_.substr(t.position, t.length)) + "'";
  }

  void tokenize() {
    std::size_t i = 0;
    const auto at = [&](std::size_t k) { return k < text_.size() ? text_[k] : '\0'; };
    while (i < text_.size()) {
      const char c = text_[i];
      if (std::isspace(static_cast<unsigned char>(c)) != 0) {
        ++i;
        continue;
      }
      Token t;
      t.position = i;
      if (c == '`') {
        std::size_t j = i + 1;
        for (;;) {
          if (j >= text_.size()) fail(i, "a name in backticks is not closed: add the closing `");
          if (text_[j] == '`') {
            if (at(j + 1) == '`') {
              t.text += '`';
              j += 2;
              continue;
            }
            break;
          }
          t.text += text_[j++];
        }
        if (t.text.empty()) fail(i, "a name in backticks is empty");
        t.kind = Tok::kName;
        t.quoted = true;
        t.length = j + 1 - i;
        i = j + 1;
        tokens_.push_back(std::move(t));
        continue;
      }
      if (const std::size_t n = detail::plain_name_length(text_.substr(i)); n > 0) {
        t.kind = Tok::kName;
        t.text = std::string(text_.substr(i, n));
        t.length = n;
        i += n;
        tokens_.push_back(std::move(t));
        continue;
      }
      if (std::isdigit(static_cast<unsigned char>(c)) != 0 ||
          (c == '.' && std::isdigit(static_cast<unsigned char>(at(i + 1))) != 0)) {
        std::size_t j = i;
        while (std::isdigit(static_cast<unsigned char>(at(j))) != 0) ++j;
        if (at(j) == '.') {
          ++j;
          while (std::isdigit(static_cast<unsigned char>(at(j))) != 0) ++j;
        }
        if (at(j) == 'e' || at(j) == 'E') {
          std::size_t k = j + 1;
          if (at(k) == '+' || at(k) == '-') ++k;
          if (std::isdigit(static_cast<unsigned char>(at(k))) == 0) fail(k, "expected the digits of the exponent");
          while (std::isdigit(static_cast<unsigned char>(at(k))) != 0) ++k;
          j = k;
        }
        if (identifier_like(at(j))) fail(j, "expected an operator after the number");
        const std::string digits(text_.substr(i, j - i));
        const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), t.number);
        if (ec != std::errc() || end != digits.data() + digits.size() || !std::isfinite(t.number)) {
          fail(i, "the number '" + digits + "' is out of the range of a double");
        }
        t.kind = Tok::kNumber;
        t.length = j - i;
        i = j;
        tokens_.push_back(std::move(t));
        continue;
      }
      const auto symbol = [&](Tok kind, std::size_t length) {
        t.kind = kind;
        t.length = length;
        i += length;
        tokens_.push_back(t);
      };
      switch (c) {
        case '(':
          symbol(Tok::kLParen, 1);
          break;
        case ')':
          symbol(Tok::kRParen, 1);
          break;
        case '[':
          symbol(Tok::kLBracket, 1);
          break;
        case ']':
          symbol(Tok::kRBracket, 1);
          break;
        case ',':
          symbol(Tok::kComma, 1);
          break;
        case '+':
          symbol(Tok::kPlus, 1);
          break;
        case '*':
          symbol(Tok::kStar, 1);
          break;
        case '/':
          symbol(Tok::kSlash, 1);
          break;
        case '!':
          at(i + 1) == '=' ? symbol(Tok::kNotEqual, 2) : symbol(Tok::kNot, 1);
          break;
        case '&':
          symbol(Tok::kAnd, at(i + 1) == '&' ? 2 : 1);
          break;
        case '|':
          symbol(Tok::kOr, at(i + 1) == '|' ? 2 : 1);
          break;
        case '-':
          at(i + 1) == '>' ? symbol(Tok::kImplies, 2) : symbol(Tok::kMinus, 1);
          break;
        case '<':
          if (at(i + 1) == '-' && at(i + 2) == '>') {
            symbol(Tok::kIff, 3);
          } else {
            at(i + 1) == '=' ? symbol(Tok::kLessEqual, 2) : symbol(Tok::kLess, 1);
          }
          break;
        case '>':
          at(i + 1) == '=' ? symbol(Tok::kGreaterEqual, 2) : symbol(Tok::kGreater, 1);
          break;
        case '=':
          symbol(Tok::kEqual, at(i + 1) == '=' ? 2 : 1);
          break;
        default: {
          std::size_t n = 1;  // show the whole UTF-8 character
          while (i + n < text_.size() && (static_cast<unsigned char>(text_[i + n]) & 0xC0) == 0x80) ++n;
          fail(i, "unexpected character '" + std::string(text_.substr(i, n)) +
                      "'; a name with other characters than letters, digits, '_', '.' and [index] goes in backticks");
        }
      }
    }
    Token end;
    end.kind = Tok::kEnd;
    end.position = text_.size();
    tokens_.push_back(end);
  }

  static bool identifier_like(char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0 || c == '_'; }

  const Token& peek(std::size_t ahead = 0) const { return tokens_[std::min(next_ + ahead, tokens_.size() - 1)]; }
  const Token& take() { return tokens_[next_ < tokens_.size() - 1 ? next_++ : next_]; }
  bool word(std::string_view w, std::size_t ahead = 0) const {
    const Token& t = peek(ahead);
    return t.kind == Tok::kName && !t.quoted && t.text == w;
  }
  bool take_word(std::string_view a, std::string_view b = {}) {
    if (word(a) || (!b.empty() && word(b))) {
      take();
      return true;
    }
    return false;
  }
  const Token& expect(Tok kind, const char* expected) {
    if (peek().kind != kind) fail(peek(), std::string("expected ") + expected);
    return take();
  }

  static Formula node(Formula::Kind kind, std::size_t position, std::vector<Formula> operands) {
    Formula f;
    f.kind = kind;
    f.position = position;
    f.operands = std::move(operands);
    return f;
  }

  Formula formula() {
    Formula left = implies();
    while (peek().kind == Tok::kIff) {
      take();
      Formula right = implies();
      const std::size_t p = left.position;
      left = node(Formula::Kind::kIff, p, {std::move(left), std::move(right)});
    }
    return left;
  }

  Formula implies() {
    Formula left = disjunction();
    if (peek().kind == Tok::kImplies || word("implies")) {
      take();
      Formula right = implies();
      const std::size_t p = left.position;
      return node(Formula::Kind::kImplies, p, {std::move(left), std::move(right)});
    }
    return left;
  }

  Formula disjunction() {
    Formula left = conjunction();
    while (peek().kind == Tok::kOr || word("or")) {
      take();
      Formula right = conjunction();
      const std::size_t p = left.position;
      left = node(Formula::Kind::kOr, p, {std::move(left), std::move(right)});
    }
    return left;
  }

  Formula conjunction() {
    Formula left = until();
    while (peek().kind == Tok::kAnd || word("and")) {
      take();
      Formula right = until();
      const std::size_t p = left.position;
      left = node(Formula::Kind::kAnd, p, {std::move(left), std::move(right)});
    }
    return left;
  }

  Formula until() {
    Formula left = unary();
    for (;;) {
      Formula::Kind kind;
      if (word("U") || word("until")) {
        kind = Formula::Kind::kUntil;
      } else if (word("S") || word("since")) {
        kind = Formula::Kind::kSince;
      } else {
        return left;
      }
      take();
      const Interval window = optional_interval();
      Formula right = unary();
      const std::size_t p = left.position;
      left = node(kind, p, {std::move(left), std::move(right)});
      left.interval = window;
    }
  }

  Formula unary() {
    const Token& t = peek();
    if (t.kind == Tok::kNot || word("not")) {
      take();
      return node(Formula::Kind::kNot, t.position, {unary()});
    }
    if (t.kind == Tok::kName && !t.quoted) {
      static const std::pair<std::string_view, Formula::Kind> kUnary[] = {
          {"G", Formula::Kind::kAlways},       {"always", Formula::Kind::kAlways},
          {"F", Formula::Kind::kEventually},   {"eventually", Formula::Kind::kEventually},
          {"H", Formula::Kind::kHistorically}, {"historically", Formula::Kind::kHistorically},
          {"O", Formula::Kind::kOnce},         {"once", Formula::Kind::kOnce},
      };
      for (const auto& [w, kind] : kUnary) {
        if (t.text != w) continue;
        const std::size_t p = t.position;
        take();
        const Interval window = optional_interval();
        Formula f = node(kind, p, {unary()});
        f.interval = window;
        return f;
      }
    }
    return primary();
  }

  Interval optional_interval() {
    Interval window;
    if (peek().kind != Tok::kLBracket) return window;
    take();
    window.lower = interval_bound("the lower bound of the interval [a, b] (a number of seconds)");
    expect(Tok::kComma, "',' between the interval's bounds");
    const Token& upper = peek();
    window.upper = interval_bound("the upper bound of the interval [a, b] (a number of seconds or inf)");
    expect(Tok::kRBracket, "']' closing the interval");
    if (!std::isfinite(window.lower)) fail(upper, "the interval's lower bound must be finite");
    if (window.upper < window.lower) {
      fail(upper.position, "the interval's upper bound " + describe(upper) + " is below its lower bound");
    }
    return window;
  }

  double interval_bound(const char* expected) {
    if (word("inf")) {
      take();
      return kUnbounded;
    }
    if (peek().kind == Tok::kMinus)
      fail(peek(), "an interval's bounds are ≥ 0 (time ahead or behind the current sample)");
    return expect(Tok::kNumber, expected).number;
  }

  Formula primary() {
    const Token& t = peek();
    if (word("true") || word("false")) {
      take();
      return node(t.text == "true" ? Formula::Kind::kTrue : Formula::Kind::kFalse, t.position, {});
    }
    if ((word("in") || word("event")) && peek(1).kind == Tok::kLParen) {
      const bool location = t.text == "in";
      take();
      take();
      const Token& name = peek();
      if (name.kind != Tok::kName) {
        fail(name, location ? "expected a location name in in(...)" : "expected an edge label in event(...)");
      }
      take();
      expect(Tok::kRParen, "')'");
      Formula f = node(location ? Formula::Kind::kInLocation : Formula::Kind::kEvent, t.position, {});
      f.name = name.text;
      return f;
    }
    if (t.kind == Tok::kLParen) {
      // "(a + b) > c" and "(a > c)" both start with '(': read a comparison first, and if that fails,
      // a parenthesised formula; report the error that got further.
      const std::size_t start = next_;
      std::optional<SpecError> as_comparison;
      try {
        return comparison();
      } catch (const SpecError& e) {
        as_comparison = e;
      }
      next_ = start;
      try {
        take();
        Formula inner = formula();
        expect(Tok::kRParen, "')' closing the parenthesis");
        return inner;
      } catch (const SpecError& e) {
        if (as_comparison->position() > e.position()) throw *as_comparison;
        throw;
      }
    }
    return comparison();
  }

  Formula comparison() {
    const std::size_t p = peek().position;
    Formula f;
    f.kind = Formula::Kind::kCompare;
    f.position = p;
    f.lhs = expression();
    const Token& op = peek();
    switch (op.kind) {
      case Tok::kLess:
        f.relation = Relation::kLess;
        break;
      case Tok::kLessEqual:
        f.relation = Relation::kLessEqual;
        break;
      case Tok::kGreater:
        f.relation = Relation::kGreater;
        break;
      case Tok::kGreaterEqual:
        f.relation = Relation::kGreaterEqual;
        break;
      case Tok::kEqual:
      case Tok::kNotEqual:
        fail(op.position,
             "(in)equality has no robust meaning on real signals (its robustness is never positive); write "
             "abs(a - b) <= tolerance or abs(a - b) > tolerance");
      default:
        fail(op, "expected a comparison (<, <=, >, >=) after the expression '" +
                     std::string(text_.substr(p, op.position - p)) + "'");
    }
    take();
    f.rhs = expression();
    return f;
  }

  static Expression binary(Expression::Kind kind, Expression a, Expression b) {
    Expression e;
    e.kind = kind;
    e.position = a.position;
    e.operands.push_back(std::move(a));
    e.operands.push_back(std::move(b));
    return e;
  }

  Expression expression() {
    Expression left = term();
    for (;;) {
      if (peek().kind == Tok::kPlus) {
        take();
        left = binary(Expression::Kind::kAdd, std::move(left), term());
      } else if (peek().kind == Tok::kMinus) {
        take();
        left = binary(Expression::Kind::kSubtract, std::move(left), term());
      } else {
        return left;
      }
    }
  }

  Expression term() {
    Expression left = factor();
    for (;;) {
      if (peek().kind == Tok::kStar) {
        take();
        left = binary(Expression::Kind::kMultiply, std::move(left), factor());
      } else if (peek().kind == Tok::kSlash) {
        take();
        left = binary(Expression::Kind::kDivide, std::move(left), factor());
      } else {
        return left;
      }
    }
  }

  Expression factor() {
    const Token& t = peek();
    Expression e;
    e.position = t.position;
    if (t.kind == Tok::kNumber) {
      take();
      e.kind = Expression::Kind::kConstant;
      e.value = t.number;
      return e;
    }
    if (t.kind == Tok::kMinus) {
      take();
      if (peek().kind == Tok::kNumber) {  // a negative literal is one constant (the printer's form)
        e.kind = Expression::Kind::kConstant;
        e.value = -take().number;
        return e;
      }
      if (word("inf")) {
        take();
        e.kind = Expression::Kind::kConstant;
        e.value = -kUnbounded;
        return e;
      }
      e.kind = Expression::Kind::kNegate;
      e.operands.push_back(factor());
      return e;
    }
    if (t.kind == Tok::kLParen) {
      take();
      Expression inner = expression();
      expect(Tok::kRParen, "')' closing the parenthesis");
      return inner;
    }
    if (t.kind == Tok::kName) {
      if (!t.quoted && t.text == "inf") {
        take();
        e.kind = Expression::Kind::kConstant;
        e.value = kUnbounded;
        return e;
      }
      if (!t.quoted && detail::is_function(t.text)) {
        const std::string name = t.text;
        take();
        expect(Tok::kLParen, ("'(' after the function " + name).c_str());
        e.kind = Expression::Kind::kFunction;
        e.name = name;
        e.operands.push_back(expression());
        while (peek().kind == Tok::kComma) {
          take();
          e.operands.push_back(expression());
        }
        const bool variadic = name == "min" || name == "max";
        if (variadic ? e.operands.size() < 2 : e.operands.size() != 1) {
          fail(t.position, name + (variadic ? " takes two or more arguments" : " takes one argument") + ", got " +
                               std::to_string(e.operands.size()));
        }
        expect(Tok::kRParen, "')' closing the function's arguments");
        return e;
      }
      if (!t.quoted && detail::is_keyword(t.text)) {
        fail(t, "expected an expression (a keyword is not a signal: write `" + t.text + "` for a signal of that name)");
      }
      take();
      e.kind = Expression::Kind::kSignal;
      e.name = t.text;
      return e;
    }
    fail(t, "expected an expression (a number, a signal name, a function such as abs(...), or '(')");
  }

  std::string_view text_;
  std::vector<Token> tokens_;
  std::size_t next_ = 0;
};

}  // namespace

Formula parse_formula(std::string_view text) { return Parser(text).parse(); }

}  // namespace trady::specs
