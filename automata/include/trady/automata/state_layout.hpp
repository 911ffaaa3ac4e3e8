#pragma once
// The typed state: a vector of doubles described as named segments with units.
//
//   StateLayout unit;
//   unit.segment("position_m", 3, "m", {"x", "y", "z"}).segment("velocity_mps", 3, "m/s", {"x", "y", "z"});
//   StateLayout pair;
//   pair.nest("female", unit).nest("male", unit).scalar("clock_s", "s");
//   pair.component("male.position_m.z")   // 8
//   pair.view("female.velocity_mps").of(x)   // x.segment(3, 3)
//
// A location's layout names its continuous state (trace and CSV headers come from it), the
// automaton's discrete layout names its discrete variables; specifications, model files and the
// HAL's state mapping address components by these names, never by integer offsets.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "trady/guards/state.hpp"

namespace trady {

/// One named block of consecutive components.
struct StateSegment {
  std::string name;  ///< dotted path, e.g. "female.position_m"
  int offset = 0;    ///< index of its first component in the state
  int size = 1;
  std::string unit;                     ///< e.g. "m", "N", "1" (documentation; names carry units too)
  std::vector<std::string> components;  ///< one suffix per component ("x", "y", "z"), or empty
  std::string description;

  /// "name" for a scalar, "name.suffix" with component suffixes, else "name[i]".
  [[nodiscard]] std::string component_name(int i) const;
};

/// A view of one segment resolved once (by name) and applied to any state of its layout: cheap
/// enough for a flow or a guard that runs millions of times.
struct SegmentView {
  int offset = 0;
  int size = 0;
  /// x.segment(offset, size): writable for a StateVector or StateRef, read-only for a ConstStateRef.
  template <typename Vector>
  [[nodiscard]] auto of(Vector& x) const {
    return x.segment(offset, size);
  }
  template <typename Vector>
  [[nodiscard]] auto of(const Vector& x) const {
    return x.segment(offset, size);
  }
};

/// Named segments in order; the dimension is the sum of their sizes.
class StateLayout {
 public:
  StateLayout() = default;
  /// One scalar segment per name ({"h", "v"}): the layout of a state given as a list of names.
  /// @throws std::invalid_argument as segment().
  static StateLayout scalars(const std::vector<std::string>& names);
  /// Scalars "x0", "x1", …: the layout of a state that names nothing.
  static StateLayout unnamed(int dimension);

  /// Appends a segment of `size` components.
  /// @throws std::invalid_argument for a name that is not a dotted identifier (letters, digits and
  /// '_', parts separated by '.'), a name used before or whose components' names would clash with
  /// another's, size < 1, or a component list of another length than size.
  StateLayout& segment(std::string name, int size, std::string unit = "", std::vector<std::string> components = {},
                       std::string description = "");
  /// Appends a scalar segment.
  StateLayout& scalar(std::string name, std::string unit = "", std::string description = "");
  /// Appends every segment of `inner` under "prefix." (a unit's layout inside a pair's).
  StateLayout& nest(const std::string& prefix, const StateLayout& inner);

  [[nodiscard]] int dimension() const { return dimension_; }
  [[nodiscard]] bool empty() const { return segments_.empty(); }
  [[nodiscard]] const std::vector<StateSegment>& segments() const { return segments_; }

  [[nodiscard]] const StateSegment* find_segment(std::string_view name) const;
  /// @throws std::out_of_range naming the unknown segment and the nearest known one.
  [[nodiscard]] const StateSegment& segment_named(std::string_view name) const;
  /// The typed view of a segment, or of every segment under a prefix that is contiguous
  /// ("female" in a layout nested with nest("female", …)).
  /// @throws std::out_of_range as segment_named() (or for a prefix whose segments are not contiguous).
  [[nodiscard]] SegmentView view(std::string_view name) const;

  /// Index of a component: "seg" (a scalar), "seg.suffix", or "seg[i]" (0-based, for any segment).
  [[nodiscard]] std::optional<int> find_component(std::string_view name) const;
  /// @throws std::out_of_range naming the unknown component and the nearest known one.
  [[nodiscard]] int component(std::string_view name) const;
  /// Every component's name, in state order (trace and CSV headers).
  [[nodiscard]] std::vector<std::string> component_names() const;
  /// The name of component i.
  /// @throws std::out_of_range for i outside [0, dimension).
  [[nodiscard]] std::string component_name(int i) const;
  /// The unit of component i ("" when not given).
  [[nodiscard]] const std::string& unit_of(int i) const;

  friend bool operator==(const StateLayout& a, const StateLayout& b);

 private:
  [[nodiscard]] const StateSegment& segment_at(int i) const;
  std::vector<StateSegment> segments_;
  int dimension_ = 0;
};

bool operator==(const StateLayout& a, const StateLayout& b);
bool operator==(const StateSegment& a, const StateSegment& b);

}  // namespace trady
