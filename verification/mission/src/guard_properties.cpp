#include "trady/verification/guard_properties.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <ostream>
#include <stdexcept>

#include <rapidcheck.h>

#include "grid_generators.hpp"
#include "trady/verification/fsm_properties.hpp"

namespace trady {

void showValue(const RelativePose& pose, std::ostream& os) {
  const auto old = os.precision(17);
  os << "{x=" << pose.position_m.x() << " m, y=" << pose.position_m.y() << " m, z=" << pose.position_m.z()
     << " m, yaw=" << pose.yaw_rad << " rad}";
  os.precision(old);
}

namespace {

namespace loc = mission_location;
using property_support::around;
constexpr double kPi = std::numbers::pi;

// --- generators --------------------------------------------------------------------------------

/// Which part of the pose space a generated pose concentrates on.
enum class Focus { kBroad, kAlignment, kDocking };

/// One coordinate: mostly uniform (over the broad range, or ±1.2 half-widths around the focused
/// box's target), sometimes exactly on a face (of the focused box, or of either box when broad).
rc::Gen<double> gen_axis(PoseAxis axis, Focus focus, const DockingTolerances& t) {
  const bool yaw = axis == PoseAxis::kYaw;
  // The broad ranges: x ∈ [0.3, 0.7] m, y, z ∈ [−0.05, 0.05] m, yaw ∈ −π ± 0.3 rad.
  rc::Gen<double> main = axis == PoseAxis::kX ? around(0.5, 0.2) : yaw ? around(-kPi, 0.3) : around(0.0, 0.05);
  std::vector<const PoseBox*> boxes = {&t.alignment, &t.docking};
  if (focus != Focus::kBroad) {
    const PoseBox* focused = focus == Focus::kAlignment ? &t.alignment : &t.docking;
    boxes = {focused};
    if (focused->bounds(axis)) main = around(focused->target(axis), 1.2 * focused->half_width(axis));
  }
  std::vector<double> faces;
  for (const PoseBox* box : boxes) {
    if (!box->bounds(axis)) continue;
    faces.push_back(box->target(axis) + box->half_width(axis));
    faces.push_back(box->target(axis) - box->half_width(axis));
  }
  if (faces.empty()) return main;
  return rc::gen::weightedOneOf<double>({{3, main}, {1, rc::gen::elementOf(faces)}});
}

/// A pose, half of the time around the fine box #2 (the one whose boundary matters most).
rc::Gen<RelativePose> gen_pose(const DockingTolerances& t) {
  const auto focus =
      rc::gen::weightedElement<Focus>({{1, Focus::kBroad}, {1, Focus::kAlignment}, {2, Focus::kDocking}});
  return rc::gen::mapcat(focus, [t](Focus f) {
    return rc::gen::apply(
        [](double x, double y, double z, double yaw) {
          RelativePose p;
          p.position_m = Eigen::Vector3d(x, y, z);
          p.yaw_rad = yaw;
          return p;
        },
        gen_axis(PoseAxis::kX, f, t), gen_axis(PoseAxis::kY, f, t), gen_axis(PoseAxis::kZ, f, t),
        gen_axis(PoseAxis::kYaw, f, t));
  });
}

// --- the mission -------------------------------------------------------------------------------

std::vector<EdgeId> edges_labelled(const HybridAutomaton& h, const std::string& source, const std::string& label) {
  std::vector<EdgeId> out;
  for (EdgeId e : h.out_edges(h.location_id(source))) {
    if (h.edge(e).label == label) out.push_back(e);
  }
  return out;
}

bool any_holds(const HybridAutomaton& h, const std::vector<EdgeId>& edges, ConstStateRef x) {
  return std::any_of(edges.begin(), edges.end(),
                     [&](EdgeId e) { return h.edge(e).guard.holds(0.0, x, h.initial_discrete(), 0.0); });
}

/// A random mission state whose guards see `pose`.
StateVector random_state(const MissionUnderTest& m, const RelativePose& pose) {
  const double female_yaw = *around(0.0, kPi);
  const double altitude = *around(1.2, 0.5);
  const double clock = *around(5.0, 5.0);
  const double assembly_clock = *around(10.0, 10.0);
  return mission_state_from_relative_pose(m.config, m.models, pose, female_yaw, altitude, clock, assembly_clock);
}

RelativePose seen_by_guards(const MissionUnderTest& m, ConstStateRef x) {
  const UnitFrames f = measured_frames(m.config, m.models, false, x);
  return relative_pose(f.female, f.male);
}

RelativePose pose_of_state(double, ConstStateRef x) { return RelativePose{x.head<3>(), x[3]}; }

// --- generated tolerance sets ----------------------------------------------------------------------

/// A user's #2 built around the base's #1; `breaks` says whether #2 ⇒ #1 fails, `first_broken_key`
/// names the first failing axis in the order the validator checks them.
struct ToleranceCase {
  DockingTolerances tolerances;
  bool breaks = false;
  std::string first_broken_key;
};

void showValue(const ToleranceCase& c, std::ostream& os) {
  const PoseBox& d = c.tolerances.docking;
  const auto old = os.precision(17);
  os << "#2 target (" << d.target_position_m.transpose() << ", yaw " << d.target_yaw_rad << "), half-widths ("
     << d.half_width_m.transpose() << ", yaw " << d.yaw_half_width_rad << "), breaks " << c.breaks;
  os.precision(old);
}

enum class AxisMode { kKeep, kWiden, kShift };

rc::Gen<ToleranceCase> gen_tolerance_case(const DockingTolerances& base) {
  return rc::gen::exec([base] {
    ToleranceCase c;
    c.tolerances = base;
    PoseBox& inner = c.tolerances.docking;
    const PoseBox& outer = c.tolerances.alignment;
    inner.half_width_m.x() = 0.001 + *around(0.01, 0.009);
    struct Axis {
      PoseAxis axis;
      const char* key;
    };
    for (const Axis& a : {Axis{PoseAxis::kY, "y_m"}, Axis{PoseAxis::kZ, "z_m"}, Axis{PoseAxis::kYaw, "yaw_rad"}}) {
      const double w_outer = outer.half_width(a.axis);
      const AxisMode mode =
          *rc::gen::weightedElement<AxisMode>({{4, AxisMode::kKeep}, {1, AxisMode::kWiden}, {1, AxisMode::kShift}});
      const double sign = *rc::gen::element(1.0, -1.0);
      double w = 0.0;
      double d = 0.0;
      switch (mode) {
        case AxisMode::kKeep:  // d + w ≤ 0.95 W
          w = w_outer * *around(0.475, 0.425);
          d = (0.95 * w_outer - w) * *around(0.5, 0.5);
          break;
        case AxisMode::kWiden:  // w ≥ 1.05 W
          w = w_outer * *around(1.5, 0.45);
          d = 0.05 * w_outer * *around(0.5, 0.5);
          break;
        case AxisMode::kShift:  // d + w ≥ 1.05 W with a narrow box
          w = w_outer * *around(0.475, 0.425);
          d = 1.05 * w_outer - w + w_outer * *around(0.5, 0.5);
          break;
      }
      if (a.axis == PoseAxis::kYaw) {
        inner.yaw_half_width_rad = w;
        inner.target_yaw_rad = outer.target_yaw_rad + sign * d;
      } else {
        const int i = a.axis == PoseAxis::kY ? 1 : 2;
        inner.half_width_m[i] = w;
        inner.target_position_m[i] = outer.target_position_m[i] + sign * d;
      }
      if (mode != AxisMode::kKeep && !c.breaks) {
        c.breaks = true;
        c.first_broken_key = std::string("tolerances.docking.") + a.key;
      }
    }
    return c;
  });
}

std::optional<std::string> rejection(const std::function<void()>& validate) {
  try {
    validate();
  } catch (const std::invalid_argument& e) {
    return std::string(e.what());
  }
  return std::nullopt;
}

}  // namespace

MissionUnderTest MissionUnderTest::from(const MissionConfig& config, HybridAutomaton automaton) {
  return MissionUnderTest{config, MissionModels::from(config), std::move(automaton)};
}

MissionUnderTest MissionUnderTest::shipped(const MissionConfig& config) { return from(config, make_mission(config)); }

void docking_implies_alignment_case(const DockingTolerances& t) {
  const RelativePose p = *gen_pose(t);
  RC_CLASSIFY(holds(t.docking, p), "in #2");
  RC_ASSERT(!holds(t.docking, p) || holds(t.alignment, p));
}

void robustness_sign_case(const DockingTolerances& t, const BoxRobustness& robustness_of) {
  const BoxRobustness r =
      robustness_of ? robustness_of : [](const PoseBox& b, const RelativePose& p) { return robustness(b, p); };
  const RelativePose p = *gen_pose(t);
  for (const PoseBox* box : {&t.alignment, &t.docking}) {
    RC_LOG() << (box == &t.alignment ? "#1" : "#2") << ": robustness " << r(*box, p) << ", holds " << holds(*box, p)
             << "\n";
    RC_ASSERT((r(*box, p) >= 0.0) == holds(*box, p));
  }
}

std::vector<Predicate> pose_state_exit_predicates(const PoseBox& box, const std::string& name) {
  return exit_predicates(box, pose_of_state, name);
}

void guard_predicates_case(const DockingTolerances& t, const PoseBox& box, const std::vector<Predicate>& exits) {
  const Predicate inside = inside_predicate(box, pose_of_state, "box");
  const RelativePose p = *gen_pose(t);
  StateVector x(4);
  x << p.position_m, p.yaw_rad;
  const double r = robustness(box, p);
  const bool exit_holds =
      std::any_of(exits.begin(), exits.end(), [&](const Predicate& e) { return e.holds(0.0, x, 0.0); });
  RC_CLASSIFY(r == 0.0, "on a face");
  RC_ASSERT(inside.holds(0.0, x, 0.0) == holds(box, p));
  RC_ASSERT(exit_holds == (r <= 0.0));
  RC_ASSERT((inside.holds(0.0, x, 0.0) && exit_holds) == (r == 0.0));
}

void mission_edges_case(const MissionUnderTest& m) {
  const HybridAutomaton& h = m.automaton;
  const DockingTolerances& t = m.config.tolerances;
  const RelativePose p = *gen_pose(t);
  const StateVector x = random_state(m, p);
  const RelativePose seen = seen_by_guards(m, x);
  RC_LOG() << "seen by the guards: ";
  showValue(seen, RC_LOG());
  RC_LOG() << "\n";
  RC_CLASSIFY(holds(t.alignment, seen), "in #1");
  RC_CLASSIFY(holds(t.docking, seen), "in #2");
  RC_ASSERT(any_holds(h, edges_labelled(h, loc::kStandby, "aligned"), x) == holds(t.alignment, seen));
  RC_ASSERT(any_holds(h, edges_labelled(h, loc::kApproach, "dockable"), x) == holds(t.docking, seen));
  RC_ASSERT(any_holds(h, edges_labelled(h, loc::kApproach, "misaligned"), x) == (robustness(t.alignment, seen) <= 0.0));
  RC_ASSERT(any_holds(h, edges_labelled(h, loc::kDocking, "lost_dock"), x) == (robustness(t.docking, seen) <= 0.0));
}

void state_builder_case(const MissionUnderTest& m) {
  const RelativePose p = *gen_pose(m.config.tolerances);
  const StateVector x = random_state(m, p);
  RC_ASSERT(x.size() == m.automaton.location(m.automaton.location_id(loc::kStandby)).layout.dimension());
  const RelativePose seen = seen_by_guards(m, x);
  RC_LOG() << "seen: ";
  showValue(seen, RC_LOG());
  RC_LOG() << "\n";
  RC_ASSERT((seen.position_m - p.position_m).cwiseAbs().maxCoeff() <= 1e-12);
  RC_ASSERT(std::abs(relative_yaw_error(seen.yaw_rad, p.yaw_rad)) <= 1e-12);
  // Both {C} frames level.
  const UnitFrames f = measured_frames(m.config, m.models, false, x);
  RC_ASSERT(std::abs(f.female.orientation.toRotationMatrix()(2, 2) - 1.0) <= 1e-12);
  RC_ASSERT(std::abs(f.male.orientation.toRotationMatrix()(2, 2) - 1.0) <= 1e-12);
}

void tolerance_validation_case(const MissionConfig& base, const ToleranceValidator& validator,
                               bool check_mission_config) {
  const ToleranceCase c = *gen_tolerance_case(base.tolerances);
  RC_CLASSIFY(c.breaks, "breaks #2 => #1");
  const auto by_validator = rejection([&] { validator(c.tolerances); });
  RC_LOG() << "validator: " << by_validator.value_or("accepted") << "\n";
  RC_ASSERT(by_validator.has_value() == c.breaks);
  if (!check_mission_config) return;
  RC_ASSERT(c.tolerances.nesting_violation().has_value() == c.breaks);
  MissionConfig config = base;
  config.tolerances = c.tolerances;
  const auto by_config = rejection([&] { config.validate(); });
  RC_LOG() << "MissionConfig::validate: " << by_config.value_or("accepted") << "\n";
  RC_ASSERT(by_config.has_value() == c.breaks);
  if (c.breaks) RC_ASSERT(by_config->find(c.first_broken_key) != std::string::npos);
}

}  // namespace trady
