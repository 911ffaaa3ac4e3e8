#pragma once
// "Did you mean" hints for unknown names (inputs, keys, locations), one rule for the whole project.

#include <string>
#include <string_view>
#include <vector>

namespace trady {

/// Levenshtein distance between a and b.
[[nodiscard]] std::size_t edit_distance(std::string_view a, std::string_view b);

/// "; did you mean 'x'?" for the known name nearest to `name` when it is a near miss (at most two
/// edits), otherwise empty.
[[nodiscard]] std::string did_you_mean(std::string_view name, const std::vector<std::string_view>& known);
[[nodiscard]] std::string did_you_mean(std::string_view name, const std::vector<std::string>& known);

/// "a, b, c", or `none` for no names: how an error lists the names it knows.
[[nodiscard]] std::string list_names(const std::vector<std::string>& names, std::string_view none = "none");

}  // namespace trady
