#include "trady/specs/formula.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "syntax.hpp"
#include "trady/automata/text_format.hpp"

namespace trady::specs {

bool operator==(const Expression& a, const Expression& b) {
  if (a.kind != b.kind || a.operands != b.operands) return false;
  switch (a.kind) {
    case Expression::Kind::kConstant:
      // Bitwise for the round trip: -0 and 0 differ in print, NaN never parses.
      return a.value == b.value && std::signbit(a.value) == std::signbit(b.value);
    case Expression::Kind::kSignal:
    case Expression::Kind::kFunction:
      return a.name == b.name;
    default:
      return true;
  }
}

bool operator==(const Formula& a, const Formula& b) {
  if (a.kind != b.kind || a.operands != b.operands) return false;
  switch (a.kind) {
    case Formula::Kind::kCompare:
      return a.relation == b.relation && a.lhs == b.lhs && a.rhs == b.rhs;
    case Formula::Kind::kInLocation:
    case Formula::Kind::kEvent:
      return a.name == b.name;
    default:
      return !is_temporal(a.kind) || a.interval == b.interval;
  }
}

bool is_future(Formula::Kind kind) {
  return kind == Formula::Kind::kAlways || kind == Formula::Kind::kEventually || kind == Formula::Kind::kUntil;
}
bool is_past(Formula::Kind kind) {
  return kind == Formula::Kind::kHistorically || kind == Formula::Kind::kOnce || kind == Formula::Kind::kSince;
}
bool is_temporal(Formula::Kind kind) { return is_future(kind) || is_past(kind); }

namespace {

std::string quoted_name(const std::string& name) {
  if (detail::is_plain_name(name)) return name;
  std::string out = "`";
  for (char c : name) {
    out += c;
    if (c == '`') out += '`';  // a backtick inside a quoted name is doubled
  }
  return out + "`";
}

std::string interval_text(const Interval& interval) {
  if (interval.lower == 0.0 && !interval.bounded()) return "";
  return "[" + format_number(interval.lower) + ", " + format_number(interval.upper) + "]";
}

const char* relation_text(Relation r) {
  switch (r) {
    case Relation::kLess:
      return "<";
    case Relation::kLessEqual:
      return "<=";
    case Relation::kGreater:
      return ">";
    case Relation::kGreaterEqual:
      return ">=";
  }
  return "?";
}

void print(const Expression& e, std::string& out) {
  using K = Expression::Kind;
  switch (e.kind) {
    case K::kConstant:
      out += format_number(e.value);
      return;
    case K::kSignal:
      out += quoted_name(e.name);
      return;
    case K::kNegate:
      out += "-(";
      print(e.operands[0], out);
      out += ")";
      return;
    case K::kFunction:
      out += e.name + "(";
      for (std::size_t i = 0; i < e.operands.size(); ++i) {
        if (i > 0) out += ", ";
        print(e.operands[i], out);
      }
      out += ")";
      return;
    default: {
      const char* op = e.kind == K::kAdd        ? " + "
                       : e.kind == K::kSubtract ? " - "
                       : e.kind == K::kMultiply ? " * "
                                                : " / ";
      out += "(";
      print(e.operands[0], out);
      out += op;
      print(e.operands[1], out);
      out += ")";
    }
  }
}

void print(const Formula& f, std::string& out) {
  using K = Formula::Kind;
  switch (f.kind) {
    case K::kTrue:
      out += "true";
      return;
    case K::kFalse:
      out += "false";
      return;
    case K::kCompare:
      out += "(";
      print(f.lhs, out);
      out += " ";
      out += relation_text(f.relation);
      out += " ";
      print(f.rhs, out);
      out += ")";
      return;
    case K::kInLocation:
      out += "in(" + quoted_name(f.name) + ")";
      return;
    case K::kEvent:
      out += "event(" + quoted_name(f.name) + ")";
      return;
    case K::kNot:
      out += "!";
      print(f.operands[0], out);
      return;
    case K::kAlways:
    case K::kEventually:
    case K::kHistorically:
    case K::kOnce:
      out += f.kind == K::kAlways ? "G" : f.kind == K::kEventually ? "F" : f.kind == K::kHistorically ? "H" : "O";
      out += interval_text(f.interval);
      out += "(";
      print(f.operands[0], out);
      out += ")";
      return;
    default: {
      std::string op;
      switch (f.kind) {
        case K::kAnd:
          op = " & ";
          break;
        case K::kOr:
          op = " | ";
          break;
        case K::kImplies:
          op = " -> ";
          break;
        case K::kIff:
          op = " <-> ";
          break;
        case K::kUntil:
          op = " U" + interval_text(f.interval) + " ";
          break;
        default:
          op = " S" + interval_text(f.interval) + " ";
          break;
      }
      out += "(";
      print(f.operands[0], out);
      out += op;
      print(f.operands[1], out);
      out += ")";
    }
  }
}

void collect(const Expression& e, std::vector<std::string>& names) {
  if (e.kind == Expression::Kind::kSignal && std::find(names.begin(), names.end(), e.name) == names.end()) {
    names.push_back(e.name);
  }
  for (const auto& o : e.operands) collect(o, names);
}

void collect(const Formula& f, std::vector<std::string>& names) {
  if (f.kind == Formula::Kind::kCompare) {
    collect(f.lhs, names);
    collect(f.rhs, names);
  }
  for (const auto& o : f.operands) collect(o, names);
}

}  // namespace

std::string to_string(const Expression& expression) {
  std::string out;
  print(expression, out);
  return out;
}

std::string to_string(const Formula& formula) {
  std::string out;
  print(formula, out);
  return out;
}

std::vector<std::string> signal_names(const Formula& formula) {
  std::vector<std::string> names;
  collect(formula, names);
  return names;
}

bool is_past_time(const Formula& formula) {
  if (is_future(formula.kind)) return false;
  return std::all_of(formula.operands.begin(), formula.operands.end(),
                     [](const Formula& f) { return is_past_time(f); });
}

double future_horizon_s(const Formula& formula) {
  double inner = 0.0;
  for (const auto& o : formula.operands) inner = std::max(inner, future_horizon_s(o));
  return is_future(formula.kind) ? formula.interval.upper + inner : inner;
}

}  // namespace trady::specs
