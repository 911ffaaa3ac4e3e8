// Properties of the docking conditions #1 and #2 (equation:hash_1, equation:hash_2, table:hash_cond)
// with the paper's tolerances: on the boxes themselves, on the guard predicates built from them, on
// the mission automaton's edges, and on the validation of user tolerances. Every property is also run
// once on a deliberately broken variant with rc::check, which must find (and shrink) a counterexample:
// a property that cannot fail tests nothing.
//
// Seeds and case counts come from RC_PARAMS (e.g. RC_PARAMS="max_success=2000 seed=7"); without it a
// fixed default seed is used. A failing property prints its seed and its shrunk input. The broken
// variants (GuardPropertyCanFail) fail on purpose inside rc::check, so RapidCheck's closing "Some of
// your RapidCheck properties had failures … reproduce" hint refers to them, not to a bug.
//
// Faces. The generated poses include values exactly on the faces of both boxes (y, z exactly; the
// yaw face −π ± w_ψ up to the rounding of its sum). On a face a box holds (margin 0) AND that face's
// exit predicate holds (−margin = 0): the exit family is the closure of the outside, so the
// mission's "misaligned" edges are enabled exactly when robustness(#1) ≤ 0, which is ¬#1 plus the
// boundary of #1. The simulator gives the back-edges their own priority for that instant.

#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <numbers>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "grid_generators.hpp"
#include "trady/guards/docking_guards.hpp"
#include "trady/guards/relative_pose.hpp"
#include "trady/robot/mission.hpp"
#include "trady/robot/mission_config.hpp"
#include "trady/verification/fsm_properties.hpp"

namespace trady {

/// Counterexamples print the pose in full precision (RapidCheck finds this by ADL).
void showValue(const RelativePose& pose, std::ostream& os) {
  const auto old = os.precision(17);
  os << "{x=" << pose.position_m.x() << " m, y=" << pose.position_m.y() << " m, z=" << pose.position_m.z()
     << " m, yaw=" << pose.yaw_rad << " rad}";
  os.precision(old);
}

namespace {

namespace loc = mission_location;
using test_support::around;
constexpr double kPi = std::numbers::pi;

// RapidCheck reads RC_PARAMS on the first property; a value set in the environment wins.
struct DefaultRapidCheckSeed {
  DefaultRapidCheckSeed() { ::setenv("RC_PARAMS", "seed=20240612", /*overwrite=*/0); }
};
const DefaultRapidCheckSeed default_seed;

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

struct Mission {
  MissionConfig config;
  MissionModels models;
  HybridAutomaton automaton;
};

Mission make(const MissionConfig& config, HybridAutomaton automaton) {
  return Mission{config, MissionModels::from(config), std::move(automaton)};
}

const Mission& shipped() {
  static const Mission m = make(MissionConfig::paper_default(), make_mission(MissionConfig::paper_default()));
  return m;
}

/// The paper's mission with both units' motion capture biased (the builder must compensate).
const Mission& biased() {
  static const Mission m = [] {
    MissionConfig c = MissionConfig::paper_default();
    c.female.position_bias_m = Eigen::Vector3d(0.012, -0.007, 0.004);
    c.male.position_bias_m = Eigen::Vector3d(-0.003, 0.009, -0.011);
    return make(c, make_mission(c));
  }();
  return m;
}

std::vector<EdgeId> edges_labelled(const HybridAutomaton& h, const std::string& source, const std::string& label) {
  std::vector<EdgeId> out;
  for (EdgeId e : h.out_edges(h.location_id(source))) {
    if (h.edge(e).label == label) out.push_back(e);
  }
  return out;
}

bool any_holds(const HybridAutomaton& h, const std::vector<EdgeId>& edges, ConstStateRef x) {
  return std::any_of(edges.begin(), edges.end(), [&](EdgeId e) { return h.edge(e).guard.holds(0.0, x, 0.0); });
}

/// A random mission state whose guards see `pose`.
StateVector random_state(const Mission& m, const RelativePose& pose) {
  const double female_yaw = *around(0.0, kPi);
  const double altitude = *around(1.2, 0.5);
  const double clock = *around(5.0, 5.0);
  const double assembly_clock = *around(10.0, 10.0);
  return mission_state_from_relative_pose(m.config, m.models, pose, female_yaw, altitude, clock, assembly_clock);
}

RelativePose seen_by_guards(const Mission& m, ConstStateRef x) {
  const UnitFrames f = measured_frames(m.config, m.models, false, x);
  return relative_pose(f.female, f.male);
}

// --- the properties, each a function so that a broken variant runs the same code -----------------

/// #2 ⇒ #1 for every generated pose.
void docking_implies_alignment(const DockingTolerances& t) {
  const RelativePose p = *gen_pose(t);
  RC_CLASSIFY(holds(t.docking, p), "in #2");
  RC_ASSERT(!holds(t.docking, p) || holds(t.alignment, p));
}

using RobustnessFunction = std::function<double(const PoseBox&, const RelativePose&)>;

/// robustness ≥ 0 ⇔ holds, for both boxes.
void robustness_sign_agrees(const DockingTolerances& t, const RobustnessFunction& robustness_of) {
  const RelativePose p = *gen_pose(t);
  for (const PoseBox* box : {&t.alignment, &t.docking}) {
    RC_LOG() << (box == &t.alignment ? "#1" : "#2") << ": robustness " << robustness_of(*box, p) << ", holds "
             << holds(*box, p) << "\n";
    RC_ASSERT((robustness_of(*box, p) >= 0.0) == holds(*box, p));
  }
}

/// The guard predicates of a box, on a state that is the pose itself (x, y, z, yaw): the inside
/// predicate is the box, the exit family holds exactly on the closure of the outside (robustness
/// ≤ 0), and on a face both hold.
void guard_predicates_agree(const DockingTolerances& t, const PoseBox& box, const std::vector<Predicate>& exits) {
  const RelativePoseAccessor pose_in_state = [](double, ConstStateRef x) {
    RelativePose p;
    p.position_m = x.head<3>();
    p.yaw_rad = x[3];
    return p;
  };
  const Predicate inside = inside_predicate(box, pose_in_state, "box");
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

/// The mission's edges read the boxes: aligned (standby → approach) ⇔ #1, dockable (approach →
/// docking) ⇔ #2, some misaligned (approach → standby) ⇔ robustness(#1) ≤ 0, some lost_dock
/// (docking → approach) ⇔ robustness(#2) ≤ 0; evaluated at a state built from the pose and compared
/// with the boxes at the pose the guards see there.
void mission_edges_agree_with_boxes(const Mission& m) {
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

/// The state builder reproduces the pose for the guards (to 1e-12).
void state_builder_reproduces_pose(const Mission& m) {
  const RelativePose p = *gen_pose(m.config.tolerances);
  const StateVector x = random_state(m, p);
  RC_ASSERT(x.size() == MissionLayout::kSeparateSize);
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

/// A user's #2 built around the paper's #1: per lateral axis (y, z, yaw) kept inside #1 with a
/// margin, or widened, or shifted beyond it (all ≥ 5 % away from the boundary, so the verdict does
/// not hinge on rounding). `breaks` says whether #2 ⇒ #1 fails; `first_broken_key` names the first
/// failing axis in the order the validator checks them.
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

rc::Gen<ToleranceCase> gen_tolerance_case() {
  return rc::gen::exec([] {
    ToleranceCase c;
    c.tolerances = DockingTolerances::paper();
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

using ToleranceValidator = std::function<void(const DockingTolerances&)>;

std::optional<std::string> rejection(const std::function<void()>& validate) {
  try {
    validate();
  } catch (const std::invalid_argument& e) {
    return std::string(e.what());
  }
  return std::nullopt;
}

/// A generated #2 is rejected by `validator` exactly when it breaks #2 ⇒ #1; with
/// `check_mission_config`, MissionConfig::validate() agrees and names the first failing key.
void tolerance_validation_flags_nesting(const ToleranceValidator& validator, bool check_mission_config) {
  const ToleranceCase c = *gen_tolerance_case();
  RC_CLASSIFY(c.breaks, "breaks #2 => #1");
  const auto by_validator = rejection([&] { validator(c.tolerances); });
  RC_LOG() << "validator: " << by_validator.value_or("accepted") << "\n";
  RC_ASSERT(by_validator.has_value() == c.breaks);
  if (!check_mission_config) return;
  RC_ASSERT(c.tolerances.nesting_violation().has_value() == c.breaks);
  MissionConfig config = MissionConfig::paper_default();
  config.tolerances = c.tolerances;
  const auto by_config = rejection([&] { config.validate(); });
  RC_LOG() << "MissionConfig::validate: " << by_config.value_or("accepted") << "\n";
  RC_ASSERT(by_config.has_value() == c.breaks);
  if (c.breaks) RC_ASSERT(by_config->find(c.first_broken_key) != std::string::npos);
}

// --- the shipped properties --------------------------------------------------------------------

const DockingTolerances& paper_tolerances() {
  static const DockingTolerances t = MissionConfig::paper_default().tolerances;
  return t;
}

RC_GTEST_PROP(GuardProperty, DockingImpliesAlignment, ()) { docking_implies_alignment(paper_tolerances()); }

RC_GTEST_PROP(GuardProperty, RobustnessSignAgreesWithHolds, ()) {
  robustness_sign_agrees(paper_tolerances(), [](const PoseBox& b, const RelativePose& p) { return robustness(b, p); });
}

RC_GTEST_PROP(GuardProperty, AlignmentPredicatesAgreeWithTheBox, ()) {
  const DockingTolerances& t = paper_tolerances();
  static const std::vector<Predicate> exits = exit_predicates(
      t.alignment,
      [](double, ConstStateRef x) {
        return RelativePose{x.head<3>(), x[3]};
      },
      "#1");
  guard_predicates_agree(t, t.alignment, exits);
}

RC_GTEST_PROP(GuardProperty, DockingPredicatesAgreeWithTheBox, ()) {
  const DockingTolerances& t = paper_tolerances();
  static const std::vector<Predicate> exits = exit_predicates(
      t.docking,
      [](double, ConstStateRef x) {
        return RelativePose{x.head<3>(), x[3]};
      },
      "#2");
  guard_predicates_agree(t, t.docking, exits);
}

RC_GTEST_PROP(GuardProperty, MissionEdgesAgreeWithTheBoxes, ()) { mission_edges_agree_with_boxes(shipped()); }

RC_GTEST_PROP(GuardProperty, StateBuilderReproducesThePose, ()) { state_builder_reproduces_pose(shipped()); }

RC_GTEST_PROP(GuardProperty, StateBuilderCompensatesMotionCaptureBias, ()) { state_builder_reproduces_pose(biased()); }

RC_GTEST_PROP(GuardProperty, ValidationFlagsExactlyTheToleranceSetsThatBreakNesting, ()) {
  tolerance_validation_flags_nesting([](const DockingTolerances& t) { t.validate(); }, true);
}

// The paper's own tolerances, and one hand-made case of each kind.
TEST(GuardProperty, HandMadeToleranceSets) {
  EXPECT_NO_THROW(paper_tolerances().validate());
  EXPECT_NO_THROW(MissionConfig::paper_default().validate());
  DockingTolerances widened = paper_tolerances();
  widened.docking.half_width_m.z() = 0.021;
  EXPECT_THROW(widened.validate(), std::invalid_argument);
  DockingTolerances shifted = paper_tolerances();
  shifted.docking.target_yaw_rad = -kPi + 0.125;  // 0.125 + 0.01 > 0.13
  EXPECT_THROW(shifted.validate(), std::invalid_argument);
  MissionConfig config = MissionConfig::paper_default();
  config.tolerances = shifted;
  const auto why = rejection([&] { config.validate(); });
  ASSERT_TRUE(why.has_value());
  EXPECT_NE(why->find("tolerances.docking.yaw_rad"), std::string::npos) << *why;
}

TEST(GuardProperty, StateBuilderRejectsNonFiniteInput) {
  const Mission& m = shipped();
  RelativePose p;
  p.position_m = Eigen::Vector3d(0.5, std::numeric_limits<double>::quiet_NaN(), 0.0);
  EXPECT_THROW((void)mission_state_from_relative_pose(m.config, m.models, p, 0.0, 1.0, 0.0, 0.0),
               std::invalid_argument);
}

// --- each property can fail --------------------------------------------------------------------

TEST(GuardPropertyCanFail, DockingWiderThanAlignment) {
  DockingTolerances broken = paper_tolerances();
  broken.docking.half_width_m.y() = 0.05;  // #2 reaches 5 cm sideways, #1 only 2 cm
  const bool passed = rc::check("#2 => #1 with a #2 wider than #1 in y", [&] { docking_implies_alignment(broken); });
  EXPECT_FALSE(passed);
}

TEST(GuardPropertyCanFail, RobustnessThatForgetsTheYaw) {
  const RobustnessFunction position_only = [](const PoseBox& b, const RelativePose& p) {
    double r = std::numeric_limits<double>::infinity();
    for (const BoxFace& f : b.faces()) {
      if (f.axis != PoseAxis::kYaw) r = std::min(r, b.margin(f, p));
    }
    return r;
  };
  const bool passed = rc::check("robustness >= 0 <=> holds, with a robustness that ignores the yaw faces",
                                [&] { robustness_sign_agrees(paper_tolerances(), position_only); });
  EXPECT_FALSE(passed);
}

TEST(GuardPropertyCanFail, ExitsOfTheWrongBox) {
  const DockingTolerances& t = paper_tolerances();
  const std::vector<Predicate> exits_of_alignment = exit_predicates(
      t.alignment,
      [](double, ConstStateRef x) {
        return RelativePose{x.head<3>(), x[3]};
      },
      "#1");
  const bool passed = rc::check("the docking box against the alignment box's exit predicates",
                                [&] { guard_predicates_agree(t, t.docking, exits_of_alignment); });
  EXPECT_FALSE(passed);
}

TEST(GuardPropertyCanFail, SwappedGuardsOnAlignedAndDockable) {
  // GIVEN the mission with the guards of "aligned" and "dockable" swapped
  const MissionConfig config = MissionConfig::paper_default();
  AutomatonSpec spec = mission_spec(config);
  auto find = [&](const std::string& label) {
    auto it =
        std::find_if(spec.edges.begin(), spec.edges.end(), [&](const EdgeSpec& e) { return e.edge.label == label; });
    EXPECT_NE(it, spec.edges.end()) << label;
    return it;
  };
  std::swap(find("aligned")->edge.guard, find("dockable")->edge.guard);
  const Mission swapped = make(config, HybridAutomaton::from_spec(std::move(spec)));
  // WHEN the agreement property runs on it THEN RapidCheck finds a counterexample
  const bool passed = rc::check("mission edges agree with the boxes, with swapped guards",
                                [&] { mission_edges_agree_with_boxes(swapped); });
  EXPECT_FALSE(passed);
}

TEST(GuardPropertyCanFail, ValidatorThatChecksOnlyEachBox) {
  const ToleranceValidator per_box_only = [](const DockingTolerances& t) {
    t.alignment.validate("#1");
    t.docking.validate("#2");
  };
  const bool passed = rc::check("validation flags broken nesting, with a validator that never compares the boxes",
                                [&] { tolerance_validation_flags_nesting(per_box_only, false); });
  EXPECT_FALSE(passed);
}

}  // namespace
}  // namespace trady
