#include "trady/guards/docking_guards.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace trady {

namespace {

// The memo of memoised(): a few (accessor, t, x) → pose entries per thread, replaced round robin.
// Accessors are told apart by a process-wide serial number, never by an address that a later
// accessor could reuse.
struct PoseMemoEntry {
  std::uint64_t accessor = 0;  // 0: empty
  double t = 0.0;
  std::vector<double> x;
  RelativePose pose;
};

struct PoseMemo {
  std::array<PoseMemoEntry, 4> entries;
  std::size_t next = 0;
};

std::atomic<std::uint64_t> next_memo_serial{1};

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

RelativePoseAccessor memoised(RelativePoseAccessor accessor) {
  const std::uint64_t serial = next_memo_serial.fetch_add(1);
  return [serial, accessor = std::move(accessor)](double t, ConstStateRef x) {
    thread_local PoseMemo memo;
    const std::size_t n = static_cast<std::size_t>(x.size());
    for (const PoseMemoEntry& e : memo.entries) {
      if (e.accessor == serial && same_bits(e.t, t) && e.x.size() == n &&
          std::memcmp(e.x.data(), x.data(), n * sizeof(double)) == 0) {
        return e.pose;
      }
    }
    PoseMemoEntry& e = memo.entries[memo.next];
    memo.next = (memo.next + 1) % memo.entries.size();
    e.accessor = 0;  // invalid until complete, in case the accessor throws
    e.pose = accessor(t, x);
    e.t = t;
    e.x.assign(x.data(), x.data() + n);
    e.accessor = serial;
    return e.pose;
  };
}
namespace {

constexpr PoseAxis kAxes[] = {PoseAxis::kX, PoseAxis::kY, PoseAxis::kZ, PoseAxis::kYaw};

int index_of(PoseAxis axis) { return static_cast<int>(axis); }

double sign_of(BoxSide side) { return side == BoxSide::kUpper ? 1.0 : -1.0; }

std::string unit_of(PoseAxis axis) { return axis == PoseAxis::kYaw ? "rad" : "m"; }

std::string number(double v) {
  std::ostringstream out;
  out.precision(6);
  out << v;
  return out.str();
}

void check_accessor(const RelativePoseAccessor& accessor, const std::string& name, const char* where) {
  if (!accessor) throw std::invalid_argument(std::string(where) + ": accessor for '" + name + "' is empty");
}

}  // namespace

std::string to_string(PoseAxis axis) {
  switch (axis) {
    case PoseAxis::kX:
      return "x";
    case PoseAxis::kY:
      return "y";
    case PoseAxis::kZ:
      return "z";
    case PoseAxis::kYaw:
      return "yaw";
  }
  return "?";
}

std::string to_string(const BoxFace& face) {
  return to_string(face.axis) + (face.side == BoxSide::kUpper ? " upper" : " lower");
}

void PoseBox::validate(const std::string& name) const {
  const auto fail = [&](const std::string& field, const std::string& range, double got) {
    throw std::invalid_argument("PoseBox '" + name + "': " + field + " must be " + range + ", got " + number(got));
  };
  for (int i = 0; i < 3; ++i) {
    const std::string axis = to_string(kAxes[i]);
    if (!std::isfinite(target_position_m[i])) fail("target_position_m." + axis, "finite", target_position_m[i]);
    const double w = half_width_m[i];
    if (std::isnan(w) || w <= 0.0) fail("half_width_m." + axis, "in (0, +inf] m (+inf = unbounded)", w);
  }
  if (!std::isfinite(target_yaw_rad)) fail("target_yaw_rad", "finite", target_yaw_rad);
  const double wy = yaw_half_width_rad;
  if (std::isnan(wy) || wy <= 0.0 || (std::isfinite(wy) && wy >= std::numbers::pi)) {
    fail("yaw_half_width_rad", "in (0, pi) rad, or +inf for no yaw bound", wy);
  }
}

bool PoseBox::bounds(PoseAxis axis) const { return std::isfinite(half_width(axis)); }

double PoseBox::half_width(PoseAxis axis) const {
  return axis == PoseAxis::kYaw ? yaw_half_width_rad : half_width_m[index_of(axis)];
}

double PoseBox::target(PoseAxis axis) const {
  return axis == PoseAxis::kYaw ? target_yaw_rad : target_position_m[index_of(axis)];
}

double PoseBox::error(PoseAxis axis, const RelativePose& pose) const {
  if (axis == PoseAxis::kYaw) return relative_yaw_error(pose.yaw_rad, target_yaw_rad);
  const int i = index_of(axis);
  return pose.position_m[i] - target_position_m[i];
}

std::vector<BoxFace> PoseBox::faces() const {
  std::vector<BoxFace> out;
  for (PoseAxis axis : kAxes) {
    if (!bounds(axis)) continue;
    out.push_back({axis, BoxSide::kUpper});
    out.push_back({axis, BoxSide::kLower});
  }
  return out;
}

double PoseBox::margin(const BoxFace& face, const RelativePose& pose) const {
  assert(bounds(face.axis));
  const double w = half_width(face.axis);
  return (w - sign_of(face.side) * error(face.axis, pose)) / w;
}

bool holds(const PoseBox& box, const RelativePose& pose) {
  const auto faces = box.faces();
  return std::all_of(faces.begin(), faces.end(), [&](const BoxFace& f) { return box.margin(f, pose) >= 0.0; });
}

double robustness(const PoseBox& box, const RelativePose& pose) {
  double r = std::numeric_limits<double>::infinity();
  for (const BoxFace& f : box.faces()) r = std::min(r, box.margin(f, pose));
  return r;
}

std::vector<BoxFace> violated_faces(const PoseBox& box, const RelativePose& pose) {
  std::vector<BoxFace> out;
  for (const BoxFace& f : box.faces()) {
    if (box.margin(f, pose) < 0.0) out.push_back(f);
  }
  return out;
}

Predicate inside_predicate(const PoseBox& box, RelativePoseAccessor accessor, const std::string& name) {
  box.validate(name);
  check_accessor(accessor, name, "inside_predicate");
  Predicate p;
  for (const BoxFace& face : box.faces()) {
    const std::string axis = to_string(face.axis);
    const std::string label = name + ": " + (face.side == BoxSide::kUpper ? "e_" + axis : "-e_" + axis) +
                              " <= " + number(box.half_width(face.axis)) + " " + unit_of(face.axis);
    p.require(label, [box, face, accessor](double t, ConstStateRef x) { return box.margin(face, accessor(t, x)); });
  }
  return p;
}

std::vector<Predicate> exit_predicates(const PoseBox& box, RelativePoseAccessor accessor, const std::string& name) {
  box.validate(name);
  check_accessor(accessor, name, "exit_predicates");
  std::vector<Predicate> out;
  for (const BoxFace& face : box.faces()) {
    const std::string axis = to_string(face.axis);
    const std::string label = "not " + name + ": " + (face.side == BoxSide::kUpper ? "e_" + axis : "-e_" + axis) +
                              " >= " + number(box.half_width(face.axis)) + " " + unit_of(face.axis);
    // −margin = (±e − w) / w: ≥ 0 on and beyond the face.
    out.push_back(Predicate::at_least_zero(
        label, [box, face, accessor](double t, ConstStateRef x) { return -box.margin(face, accessor(t, x)); }));
  }
  return out;
}

std::optional<std::string> box_inclusion_violation(const PoseBox& inner, const PoseBox& outer,
                                                   const std::string& inner_name, const std::string& outer_name) {
  inner.validate(inner_name);
  outer.validate(outer_name);
  std::string problems;
  for (PoseAxis axis : kAxes) {
    if (!outer.bounds(axis)) continue;
    const std::string unit = " " + unit_of(axis);
    const double w_out = outer.half_width(axis);
    if (!inner.bounds(axis)) {
      problems += "; " + to_string(axis) + ": " + inner_name + " leaves it unbounded but " + outer_name +
                  " requires |e_" + to_string(axis) + "| <= " + number(w_out) + unit;
      continue;
    }
    const double w_in = inner.half_width(axis);
    const double d = axis == PoseAxis::kYaw ? std::abs(relative_yaw_error(inner.target(axis), outer.target(axis)))
                                            : std::abs(inner.target(axis) - outer.target(axis));
    if (d + w_in > w_out) {
      problems += "; " + to_string(axis) + ": " + inner_name + " reaches " + number(d + w_in) + unit + " from " +
                  outer_name + "'s target (target offset " + number(d) + unit + " + half-width " + number(w_in) + unit +
                  ") but " + outer_name + " allows only " + number(w_out) + unit;
    }
  }
  if (problems.empty()) return std::nullopt;
  return inner_name + " does not imply " + outer_name + problems.substr(1);
}

DockingTolerances DockingTolerances::paper(double standby_distance_m, double docked_offset_m) {
  if (!std::isfinite(standby_distance_m) || standby_distance_m <= 0.0) {
    throw std::invalid_argument("DockingTolerances::paper: standby_distance_m must be in (0, +inf) m, got " +
                                number(standby_distance_m));
  }
  if (!std::isfinite(docked_offset_m) || docked_offset_m <= 0.0) {
    throw std::invalid_argument("DockingTolerances::paper: docked_offset_m must be in (0, +inf) m, got " +
                                number(docked_offset_m));
  }
  constexpr double kFree = std::numeric_limits<double>::infinity();
  DockingTolerances t;
  t.alignment.target_position_m = {standby_distance_m, 0.0, 0.0};
  t.alignment.target_yaw_rad = -std::numbers::pi;
  t.alignment.half_width_m = {kFree, 0.02, 0.02};
  t.alignment.yaw_half_width_rad = 0.13;
  t.docking.target_position_m = {docked_offset_m, 0.0, 0.0};
  t.docking.target_yaw_rad = -std::numbers::pi;
  t.docking.half_width_m = {0.005, 0.01, 0.01};
  t.docking.yaw_half_width_rad = 0.01;
  return t;
}

std::optional<std::string> DockingTolerances::nesting_violation() const {
  return box_inclusion_violation(docking, alignment, "#2 (docking)", "#1 (alignment)");
}

void DockingTolerances::validate() const {
  alignment.validate("#1 (alignment)");
  docking.validate("#2 (docking)");
  if (auto why = nesting_violation()) throw std::invalid_argument("DockingTolerances: " + *why);
}

}  // namespace trady
