#include "trady/verification/determinism_properties.hpp"

#include <algorithm>
#include <numbers>
#include <ostream>
#include <vector>

#include <rapidcheck.h>

#include "grid_generators.hpp"
#include "trady/verification/fsm_properties.hpp"

namespace trady {
namespace {

using property_support::around;
using property_support::up_from;
constexpr double kPi = std::numbers::pi;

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

Eigen::Quaterniond from_roll_pitch_yaw(const Eigen::Vector3d& rpy) {
  return Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX());
}

}  // namespace

void deterministic_choice_case(const MissionUnderTest& m) {
  const HybridAutomaton& h = m.automaton;
  const MissionCase c = *gen_case(m.config);
  const StateVector separate = mission_state_from_relative_pose(m.config, m.models, c.male_in_female, c.female_yaw_rad,
                                                                c.altitude_m, c.clock_s, c.assembly_clock_s);
  const StateVector docked =
      mission_docked_state(m.models, Eigen::Vector3d(0.0, 0.0, c.altitude_m),
                           from_roll_pitch_yaw(c.pair_roll_pitch_yaw_rad), c.clock_s, c.assembly_clock_s);
  int shared_outcomes = 0;
  for (LocationId id = 0; id < h.location_count(); ++id) {
    const StateVector& x = h.location(id).dimension == separate.size() ? separate : docked;
    if (const auto conflict =
            highest_priority_conflict(h, id, c.time_s, x, h.initial_discrete(), DeterminismRule::kSameOutcome)) {
      RC_FAIL(*conflict);
    }
    if (highest_priority_enabled_edges(h, id, c.time_s, x, h.initial_discrete()).size() > 1) ++shared_outcomes;
  }
  RC_CLASSIFY(shared_outcomes > 0, "several edges enabled, one outcome");
}

}  // namespace trady
