// Determinism of the mission FSM: in every location, at random states, the highest-priority edges
// that are enabled all lead to the same outcome.
//
// Definition (DeterminismRule::kSameOutcome, see fsm_properties.hpp): "at most one enabled edge of
// the highest priority" is too strict for this automaton by design. ¬#1 is a disjunction written as
// one edge per face, and near a box corner two faces are violated at once; the hazards are one edge
// per unit and per cause (the floor below both units, a collision while below the floor…). Those
// edges share their target and their reset, so firing any of them gives the same next state. The
// property is therefore: all enabled edges of the highest priority lead to the same target location
// and their resets give the same state and discrete variables (checked by applying them).
//
// States: separate-layout locations get a state from mission_state_from_relative_pose (level units,
// relative pose around the standby/docking poses incl. the faces of #1 and #2, altitudes around the
// floor and the ceiling, clocks around every timeout); docked-layout locations get the pair at rest
// with a random attitude (up to beyond the tilt limit) and random clocks. Each generated case is
// checked in every location of the matching layout.
//
// Seeds and case counts come from RC_PARAMS; without it a fixed default seed is used. The broken
// variant (DeterminismPropertyCanFail) fails on purpose inside rc::check, so RapidCheck's closing
// "Some of your RapidCheck properties had failures … reproduce" hint refers to it, not to a bug.

#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <numbers>
#include <ostream>
#include <string>
#include <vector>

#include "grid_generators.hpp"
#include "trady/robot/mission.hpp"
#include "trady/robot/mission_config.hpp"
#include "trady/verification/fsm_properties.hpp"

namespace trady {
namespace {

namespace loc = mission_location;
using test_support::around;
using test_support::up_from;
constexpr double kPi = std::numbers::pi;

// RapidCheck reads RC_PARAMS on the first property; a value set in the environment wins.
struct DefaultRapidCheckSeed {
  DefaultRapidCheckSeed() { ::setenv("RC_PARAMS", "seed=20240613", /*overwrite=*/0); }
};
const DefaultRapidCheckSeed default_seed;

/// Mostly `main`, sometimes exactly one of `special`.
rc::Gen<double> or_exactly(rc::Gen<double> main, std::vector<double> special) {
  return rc::gen::weightedOneOf<double>({{3, std::move(main)}, {1, rc::gen::elementOf(std::move(special))}});
}

std::vector<double> faces(const DockingTolerances& t, PoseAxis axis) {
  std::vector<double> out;
  for (const PoseBox* box : {&t.alignment, &t.docking}) {
    if (!box->bounds(axis)) continue;
    out.push_back(box->target(axis) + box->half_width(axis));
    out.push_back(box->target(axis) - box->half_width(axis));
  }
  return out;
}

/// One generated situation, used in every location of the matching layout.
struct MissionCase {
  double time_s = 0.0;
  // Separate layout.
  RelativePose male_in_female;
  double female_yaw_rad = 0.0;
  double altitude_m = 1.0;
  double clock_s = 0.0;
  double assembly_clock_s = 0.0;
  // Docked layout.
  Eigen::Vector3d pair_roll_pitch_yaw_rad = Eigen::Vector3d::Zero();
};

void showValue(const MissionCase& c, std::ostream& os) {
  const auto old = os.precision(17);
  os << "t " << c.time_s << " s; male in female (" << c.male_in_female.position_m.transpose() << ") m, yaw "
     << c.male_in_female.yaw_rad << " rad; female yaw " << c.female_yaw_rad << " rad; altitude " << c.altitude_m
     << " m; clock " << c.clock_s << " s; assembly clock " << c.assembly_clock_s << " s; pair roll/pitch/yaw ("
     << c.pair_roll_pitch_yaw_rad.transpose() << ") rad";
  os.precision(old);
}

/// The instants at which a clock guard of the mission switches.
std::vector<double> clock_thresholds(const MissionConfig& c) {
  const double w = c.controllers.transition_settle_weight;
  const double settle_s = (w / (1.0 - w)) / c.controllers.transition.rate_per_cycle * c.controllers.transition_cycle_s;
  return {0.0,
          c.safety.standby_timeout_s,
          c.safety.approach_timeout_s,
          c.safety.docking_timeout_s,
          c.safety.separation_timeout_s,
          c.safety.assembly_timeout_s,
          c.timeline.hold_s,
          std::max(c.mechanism.magnet_time_s, c.mechanism.pegs_time_s),
          settle_s};
}

rc::Gen<MissionCase> gen_case(const MissionConfig& config) {
  return rc::gen::exec([config] {
    const DockingTolerances& t = config.tolerances;
    MissionCase c;
    c.time_s = *or_exactly(around(3.0, 3.0), {config.timeline.assemble_at_s});
    // Around the standby pose, around the docked pose, or anywhere from collision to separated.
    const int focus = *rc::gen::inRange(0, 3);
    const double x_center = focus == 0   ? 0.5
                            : focus == 1 ? t.alignment.target(PoseAxis::kX)
                                         : t.docking.target(PoseAxis::kX);
    const double x_range = focus == 0 ? 0.3 : focus == 1 ? 0.1 : 0.02;
    const PoseBox& box = focus == 2 ? t.docking : t.alignment;
    const double lateral = focus == 0 ? 0.05 : 1.2 * box.half_width(PoseAxis::kY);
    const double yaw = focus == 0 ? 0.3 : 1.2 * box.half_width(PoseAxis::kYaw);
    c.male_in_female.position_m.x() = *or_exactly(around(x_center, x_range), faces(t, PoseAxis::kX));
    c.male_in_female.position_m.y() = *or_exactly(around(0.0, lateral), faces(t, PoseAxis::kY));
    c.male_in_female.position_m.z() = *or_exactly(around(0.0, lateral), faces(t, PoseAxis::kZ));
    c.male_in_female.yaw_rad = *or_exactly(around(-kPi, yaw), faces(t, PoseAxis::kYaw));
    c.female_yaw_rad = *around(0.0, kPi);
    c.altitude_m =
        *rc::gen::weightedOneOf<double>({{4, around(1.4, 0.9)},
                                         {1, rc::gen::element(config.safety.floor_m, config.safety.ceiling_m)},
                                         {1, around(1.4, 1.5)}});
    const std::vector<double> thresholds = clock_thresholds(config);
    auto clock = [&] {
      return *rc::gen::weightedOneOf<double>(
          {{3, up_from(0.0, 3.0)}, {1, rc::gen::elementOf(thresholds)}, {1, up_from(0.0, 70.0)}});
    };
    c.clock_s = clock();
    c.assembly_clock_s = clock();
    c.pair_roll_pitch_yaw_rad = Eigen::Vector3d(*around(0.0, 1.2), *around(0.0, 1.2), *around(0.0, kPi));
    return c;
  });
}

struct Mission {
  MissionConfig config;
  MissionModels models;
  HybridAutomaton automaton;
};

const Mission& shipped() {
  static const Mission m{MissionConfig::paper_default(), MissionModels::from(MissionConfig::paper_default()),
                         make_mission(MissionConfig::paper_default())};
  return m;
}

Eigen::Quaterniond from_roll_pitch_yaw(const Eigen::Vector3d& rpy) {
  return Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX());
}

/// The property: in every location, the highest-priority enabled edges agree on the outcome.
void highest_priority_choice_is_deterministic(const HybridAutomaton& h, const MissionConfig& config,
                                              const MissionModels& models) {
  const MissionCase c = *gen_case(config);
  const StateVector separate = mission_state_from_relative_pose(config, models, c.male_in_female, c.female_yaw_rad,
                                                                c.altitude_m, c.clock_s, c.assembly_clock_s);
  const StateVector docked =
      mission_docked_state(models, Eigen::Vector3d(0.0, 0.0, c.altitude_m),
                           from_roll_pitch_yaw(c.pair_roll_pitch_yaw_rad), c.clock_s, c.assembly_clock_s);
  int shared_outcomes = 0;
  for (LocationId id = 0; id < h.location_count(); ++id) {
    const StateVector& x = h.location(id).dimension == MissionLayout::kSeparateSize ? separate : docked;
    if (const auto conflict = highest_priority_conflict(h, id, c.time_s, x, DeterminismRule::kSameOutcome)) {
      RC_FAIL(*conflict);
    }
    if (highest_priority_enabled_edges(h, id, c.time_s, x).size() > 1) ++shared_outcomes;
  }
  RC_CLASSIFY(shared_outcomes > 0, "several edges enabled, one outcome");
}

RC_GTEST_PROP(DeterminismProperty, HighestPriorityEdgesAgreeInEveryLocation, ()) {
  const Mission& m = shipped();
  highest_priority_choice_is_deterministic(m.automaton, m.config, m.models);
}

// Why the literal rule is too strict: below the floor both units' floor hazards are enabled.
TEST(DeterminismProperty, SeveralHazardsToTheSameAbortAreOneOutcome) {
  // GIVEN both units below the floor in standby, well aligned
  const Mission& m = shipped();
  RelativePose standby_pose;
  standby_pose.position_m = Eigen::Vector3d(0.6, 0.0, 0.0);
  standby_pose.yaw_rad = -kPi;
  const StateVector x = mission_state_from_relative_pose(m.config, m.models, standby_pose, 0.0, 0.2, 1.0, 1.0);
  const LocationId standby = m.automaton.location_id(loc::kStandby);
  // WHEN the highest-priority enabled edges are collected
  const std::vector<EdgeId> enabled = highest_priority_enabled_edges(m.automaton, standby, 10.0, x);
  // THEN the two floor hazards are enabled; the literal rule calls that a conflict, the outcome rule not
  ASSERT_EQ(enabled.size(), 2u);
  for (EdgeId e : enabled) {
    EXPECT_EQ(m.automaton.edge(e).label, "floor");
    EXPECT_EQ(m.automaton.location(m.automaton.target(e)).name, loc::kAbort);
  }
  const auto literal = highest_priority_conflict(m.automaton, standby, 10.0, x, DeterminismRule::kSingleEdge);
  ASSERT_TRUE(literal.has_value());
  EXPECT_NE(literal->find("2 edges of priority"), std::string::npos) << *literal;
  EXPECT_FALSE(highest_priority_conflict(m.automaton, standby, 10.0, x, DeterminismRule::kSameOutcome).has_value());
  // and at the same pose in the air only "aligned" is enabled
  const StateVector flying = mission_state_from_relative_pose(m.config, m.models, standby_pose, 0.0, 1.0, 1.0, 1.0);
  const std::vector<EdgeId> forward = highest_priority_enabled_edges(m.automaton, standby, 10.0, flying);
  ASSERT_EQ(forward.size(), 1u);
  EXPECT_EQ(m.automaton.edge(forward.front()).label, "aligned");
}

TEST(DeterminismProperty, WrongStateDimensionIsRejected) {
  const Mission& m = shipped();
  EXPECT_THROW((void)highest_priority_enabled_edges(m.automaton, m.automaton.location_id(loc::kAssembled), 0.0,
                                                    StateVector::Zero(MissionLayout::kSeparateSize)),
               std::invalid_argument);
}

TEST(DeterminismPropertyCanFail, SecondEdgeOnAlignmentToAnotherLocation) {
  // GIVEN the mission with a second edge out of standby on #1, of the same priority as "aligned",
  // straight to docking
  const MissionConfig config = MissionConfig::paper_default();
  AutomatonSpec spec = mission_spec(config);
  const auto aligned =
      std::find_if(spec.edges.begin(), spec.edges.end(), [](const EdgeSpec& e) { return e.edge.label == "aligned"; });
  ASSERT_NE(aligned, spec.edges.end());
  EdgeSpec shortcut = *aligned;
  shortcut.target = loc::kDocking;
  shortcut.edge.label = "shortcut";
  spec.edges.push_back(shortcut);
  const Mission broken{config, MissionModels::from(config), HybridAutomaton::from_spec(std::move(spec))};
  // WHEN the determinism property runs on it THEN RapidCheck finds (and shrinks) a counterexample
  const bool passed = rc::check("highest-priority edges agree, with a shortcut standby → docking on #1", [&] {
    highest_priority_choice_is_deterministic(broken.automaton, broken.config, broken.models);
  });
  EXPECT_FALSE(passed);
}

}  // namespace
}  // namespace trady
