#include "trady/automata/state_layout.hpp"

#include <cctype>
#include <charconv>
#include <stdexcept>

#include "trady/automata/names.hpp"

namespace trady {
namespace {

bool identifier_part(std::string_view part) {
  if (part.empty()) return false;
  const auto first = static_cast<unsigned char>(part.front());
  if (!(std::isalpha(first) || first == '_')) return false;
  for (char ch : part) {
    const auto c = static_cast<unsigned char>(ch);
    if (!(std::isalnum(c) || c == '_')) return false;
  }
  return true;
}

bool dotted_identifier(std::string_view name) {
  std::size_t start = 0;
  for (;;) {
    const std::size_t dot = name.find('.', start);
    if (!identifier_part(name.substr(start, dot == std::string_view::npos ? dot : dot - start))) return false;
    if (dot == std::string_view::npos) return true;
    start = dot + 1;
  }
}

bool component_suffix(std::string_view suffix) {
  if (suffix.empty()) return false;
  for (char ch : suffix) {
    const auto c = static_cast<unsigned char>(ch);
    if (!(std::isalnum(c) || c == '_')) return false;
  }
  return true;
}

std::string unknown(std::string_view what, std::string_view name, const std::vector<std::string>& known) {
  std::vector<std::string_view> views(known.begin(), known.end());
  std::string message = "no " + std::string(what) + " '" + std::string(name) + "'" + did_you_mean(name, views);
  message += "; known: ";
  for (std::size_t i = 0; i < known.size(); ++i) message += (i ? ", " : "") + known[i];
  if (known.empty()) message += "none";
  return message;
}

}  // namespace

std::string StateSegment::component_name(int i) const {
  if (size == 1 && components.empty()) return name;
  if (!components.empty()) return name + "." + components.at(static_cast<std::size_t>(i));
  return name + "[" + std::to_string(i) + "]";
}

StateLayout StateLayout::scalars(const std::vector<std::string>& names) {
  StateLayout layout;
  for (const std::string& n : names) layout.scalar(n);
  return layout;
}

StateLayout StateLayout::unnamed(int dimension) {
  StateLayout layout;
  for (int i = 0; i < dimension; ++i) layout.scalar("x" + std::to_string(i));
  return layout;
}

StateLayout& StateLayout::segment(std::string name, int size, std::string unit, std::vector<std::string> components,
                                  std::string description) {
  if (!dotted_identifier(name)) {
    throw std::invalid_argument("state segment name '" + name +
                                "' is not a dotted identifier: use letters, digits and '_', parts separated by '.' "
                                "(e.g. 'female.position_m')");
  }
  if (size < 1) {
    throw std::invalid_argument("state segment '" + name + "' has size " + std::to_string(size) + "; it must be ≥ 1");
  }
  if (!components.empty() && static_cast<int>(components.size()) != size) {
    throw std::invalid_argument("state segment '" + name + "' has " + std::to_string(components.size()) +
                                " component names for size " + std::to_string(size));
  }
  for (const std::string& c : components) {
    if (!component_suffix(c)) {
      throw std::invalid_argument("state segment '" + name + "': component name '" + c +
                                  "' must be letters, digits and '_'");
    }
  }
  StateSegment added{std::move(name), dimension_, size, std::move(unit), std::move(components), std::move(description)};
  for (const StateSegment& s : segments_) {
    if (s.name == added.name) throw std::invalid_argument("state segment '" + added.name + "' is declared twice");
  }
  for (int i = 0; i < added.size; ++i) {
    if (const auto clash = find_component(added.component_name(i))) {
      throw std::invalid_argument("state segment '" + added.name + "': component '" + added.component_name(i) +
                                  "' has the name of component " + std::to_string(*clash) + " ('" +
                                  component_name(*clash) + "')");
    }
  }
  dimension_ += added.size;
  segments_.push_back(std::move(added));
  return *this;
}

StateLayout& StateLayout::scalar(std::string name, std::string unit, std::string description) {
  return segment(std::move(name), 1, std::move(unit), {}, std::move(description));
}

StateLayout& StateLayout::nest(const std::string& prefix, const StateLayout& inner) {
  for (const StateSegment& s : inner.segments_)
    segment(prefix + "." + s.name, s.size, s.unit, s.components, s.description);
  return *this;
}

const StateSegment* StateLayout::find_segment(std::string_view name) const {
  for (const StateSegment& s : segments_) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

const StateSegment& StateLayout::segment_named(std::string_view name) const {
  if (const StateSegment* s = find_segment(name)) return *s;
  std::vector<std::string> known;
  for (const StateSegment& s : segments_) known.push_back(s.name);
  throw std::out_of_range(unknown("state segment", name, known));
}

SegmentView StateLayout::view(std::string_view name) const {
  if (const StateSegment* s = find_segment(name)) return SegmentView{s->offset, s->size};
  // A prefix: every segment named "prefix.…", contiguous.
  const std::string prefix = std::string(name) + ".";
  int first = -1;
  int end = -1;
  for (const StateSegment& s : segments_) {
    if (s.name.compare(0, prefix.size(), prefix) != 0) continue;
    if (first < 0) {
      first = s.offset;
    } else if (s.offset != end) {
      throw std::out_of_range("the segments under '" + std::string(name) + "' are not contiguous");
    }
    end = s.offset + s.size;
  }
  if (first < 0) (void)segment_named(name);  // throws with the nearest name
  return SegmentView{first, end - first};
}

std::optional<int> StateLayout::find_component(std::string_view name) const {
  for (const StateSegment& s : segments_) {
    if (name.size() < s.name.size() || name.compare(0, s.name.size(), s.name) != 0) continue;
    const std::string_view rest = name.substr(s.name.size());
    if (rest.empty()) {
      if (s.size == 1 && s.components.empty()) return s.offset;
      continue;
    }
    if (rest.front() == '.' && !s.components.empty()) {
      for (int i = 0; i < s.size; ++i) {
        if (rest.substr(1) == s.components[static_cast<std::size_t>(i)]) return s.offset + i;
      }
    } else if (rest.front() == '[' && rest.back() == ']' && rest.size() > 2) {
      int i = -1;
      const auto digits = rest.substr(1, rest.size() - 2);
      const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), i);
      if (ec == std::errc{} && end == digits.data() + digits.size() && i >= 0 && i < s.size) return s.offset + i;
    }
  }
  return std::nullopt;
}

int StateLayout::component(std::string_view name) const {
  if (const auto i = find_component(name)) return *i;
  throw std::out_of_range(unknown("state component", name, component_names()));
}

std::vector<std::string> StateLayout::component_names() const {
  std::vector<std::string> names;
  names.reserve(static_cast<std::size_t>(dimension_));
  for (const StateSegment& s : segments_) {
    for (int i = 0; i < s.size; ++i) names.push_back(s.component_name(i));
  }
  return names;
}

const StateSegment& StateLayout::segment_at(int i) const {
  for (const StateSegment& s : segments_) {
    if (i >= s.offset && i < s.offset + s.size) return s;
  }
  throw std::out_of_range("state component " + std::to_string(i) + " is outside the layout (dimension " +
                          std::to_string(dimension_) + ")");
}

std::string StateLayout::component_name(int i) const {
  const StateSegment& s = segment_at(i);
  return s.component_name(i - s.offset);
}

const std::string& StateLayout::unit_of(int i) const { return segment_at(i).unit; }

bool operator==(const StateSegment& a, const StateSegment& b) {
  return a.name == b.name && a.offset == b.offset && a.size == b.size && a.unit == b.unit &&
         a.components == b.components;
}

bool operator==(const StateLayout& a, const StateLayout& b) { return a.segments_ == b.segments_; }

}  // namespace trady
