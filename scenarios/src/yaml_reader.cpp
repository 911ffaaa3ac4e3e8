#include "trady/scenarios/yaml_reader.hpp"

#include <algorithm>
#include <charconv>
#include <limits>
#include <system_error>

#include "trady/automata/names.hpp"

namespace trady {
namespace {

std::string join_path(const std::string& path, std::string_view key) {
  return path.empty() ? std::string(key) : path + "." + std::string(key);
}

}  // namespace

std::string format_error(const std::string& file, int line, int column, const std::string& key,
                         const std::string& problem) {
  std::string text = file;
  if (line > 0) text += ":" + std::to_string(line) + ":" + std::to_string(column);
  text += ": ";
  if (!key.empty()) text += key + ": ";
  return text + problem;
}

std::string join(std::initializer_list<std::string_view> names) {
  std::string text;
  for (std::string_view name : names) {
    if (!text.empty()) text += ", ";
    text += name;
  }
  return text;
}

/// How a node looks, for "got …" in messages.
std::string describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing (null)";
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) {
    return "a list of " + std::to_string(node.size()) + (node.size() == 1 ? " item" : " items");
  }
  return "a map";
}

bool is_key_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.'; }

/// The parent of a key path: "a.b[2]" → "a.b", "a.b" → "a", "a" → "".
std::string parent_path(const std::string& path) {
  if (!path.empty() && path.back() == ']') {
    const auto open = path.rfind('[');
    if (open != std::string::npos) return path.substr(0, open);
  }
  const auto dot = path.rfind('.');
  return dot == std::string::npos ? std::string() : path.substr(0, dot);
}

const YamlEntry* find(const YamlEntries& entries, std::string_view key) {
  const auto it = entries.find(key);
  return it == entries.end() ? nullptr : &it->second;
}

void YamlReader::fail(const YAML::Mark& mark, const std::string& key, const std::string& problem) const {
  const bool known = !mark.is_null() && mark.line >= 0;
  throw ScenarioError(source_, known ? mark.line + 1 : 0, known ? mark.column + 1 : 0, key, problem);
}

YamlEntry YamlReader::load(std::string_view text) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    fail(e.mark, "",
         "YAML syntax error: " + e.msg + "; expected well-formed YAML (check indentation, brackets and quotes)");
  }
  return YamlEntry{root, root.Mark(), ""};
}

YamlEntries YamlReader::map(const YamlEntry& entry, std::initializer_list<std::string_view> known) {
  YamlEntries entries;
  if (!entry.value.IsDefined() || entry.value.IsNull()) return entries;  // "gust:" alone: nothing to override
  if (!entry.value.IsMap()) {
    fail(entry, "expected a map with the keys " + join(known) + ", got " + describe(entry.value));
  }
  for (auto it = entry.value.begin(); it != entry.value.end(); ++it) {
    const YAML::Node key = it->first;  // a copy: GCC 12 warns on the reference into the iterator's temporary
    if (!key.IsScalar()) fail(key.Mark(), entry.path, "keys must be plain names, got " + describe(key));
    const std::string name = key.Scalar();
    const std::string path = join_path(entry.path, name);
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      fail(key.Mark(), path,
           "unknown key; known keys here: " + join(known) +
               did_you_mean(name, std::vector<std::string_view>(known.begin(), known.end())));
    }
    if (entries.contains(name)) fail(key.Mark(), path, "duplicate key; give each key once");
    marks_[path] = key.Mark();
    entries.emplace(name, YamlEntry{it->second, key.Mark(), path});
  }
  return entries;
}

std::vector<YamlEntry> YamlReader::list(const YamlEntry& entry, std::optional<std::size_t> size,
                                        const std::string& items) {
  const std::string expected = "expected a list of " + (size ? std::to_string(*size) + " " : std::string()) + items;
  if (!entry.value.IsSequence()) fail(entry, expected + ", got " + describe(entry.value));
  if (size && entry.value.size() != *size) fail(entry, expected + ", got " + describe(entry.value));
  std::vector<YamlEntry> out;
  for (std::size_t i = 0; i < entry.value.size(); ++i) {
    const YAML::Node item = entry.value[i];
    const YAML::Mark mark = item.Mark().is_null() ? entry.mark : item.Mark();
    const std::string path = entry.path + "[" + std::to_string(i) + "]";
    marks_[path] = mark;
    out.push_back(YamlEntry{item, mark, path});
  }
  return out;
}

double YamlReader::number(const YamlEntry& entry) const {
  double value = 0.0;
  if (!entry.value.IsScalar() || !YAML::convert<double>::decode(entry.value, value)) {
    fail(entry, "expected a number, got " + describe(entry.value));
  }
  return value;
}

bool YamlReader::boolean(const YamlEntry& entry) const {
  bool value = false;
  if (!entry.value.IsScalar() || !YAML::convert<bool>::decode(entry.value, value)) {
    fail(entry, "expected true or false, got " + describe(entry.value));
  }
  return value;
}

std::string YamlReader::text(const YamlEntry& entry) const {
  if (!entry.value.IsScalar()) fail(entry, "expected a string, got " + describe(entry.value));
  return entry.value.Scalar();
}

std::uint64_t YamlReader::whole_number(const YamlEntry& entry) const {
  const std::string expected =
      "expected a whole number in [0, " + std::to_string(std::numeric_limits<std::uint64_t>::max()) + "], got ";
  if (!entry.value.IsScalar()) fail(entry, expected + describe(entry.value));
  const std::string& s = entry.value.Scalar();
  std::uint64_t value = 0;
  const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (s.empty() || error != std::errc() || end != s.data() + s.size()) fail(entry, expected + describe(entry.value));
  return value;
}

int YamlReader::integer(const YamlEntry& entry, int min, int max) const {
  const double v = number(entry);
  if (v != static_cast<double>(static_cast<long long>(v)) || v < min || v > max) {
    fail(entry, "expected a whole number in [" + std::to_string(min) + ", " + std::to_string(max) + "], got " +
                    describe(entry.value));
  }
  return static_cast<int>(v);
}

}  // namespace trady
