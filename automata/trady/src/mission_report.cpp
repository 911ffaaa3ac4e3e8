#include "trady/robot/mission_report.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "trady/controllers/attitude.hpp"
#include "trady/guards/docking_guards.hpp"

namespace trady {
namespace {

using L = MissionLayout;
namespace loc = mission_location;

bool docked_layout(const HybridAutomaton& automaton, LocationId id) {
  return automaton.location(id).dimension == L::kDockedSize;
}

// Mean altitude of the two units' CoGs (the pair's CoG while docked, for equal masses).
double mean_altitude(const MissionModels& models, bool docked, const StateVector& x) {
  const auto [f, m] = unit_states(models, docked, x);
  return 0.5 * (f[RigidBodyState::kPosition + 2] + m[RigidBodyState::kPosition + 2]);
}

}  // namespace

std::size_t MissionTable::column(const std::string& name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  if (it == columns.end()) throw std::out_of_range("mission table: no column '" + name + "'");
  return static_cast<std::size_t>(it - columns.begin());
}

MissionSummary summarize(const MissionRun& run) {
  const HybridAutomaton& automaton = *run.automaton;
  const SimulationResult& result = run.result;
  const MissionConfig& c = run.config;
  const MissionModels models = MissionModels::from(c);

  MissionSummary s;
  s.name = c.name;
  s.status = result.status;
  s.message = result.message;
  s.semantics = std::string(to_string(c.semantics));
  s.seed = c.seed;
  s.statistics = result.statistics;
  s.simulated_s = result.final_time_s;
  s.wall_time_s = run.wall_time_s;
  s.real_time_factor = run.wall_time_s > 0.0 ? result.final_time_s / run.wall_time_s : 0.0;
  s.max_thrust_n = c.max_thrust_n;
  s.peak_desired_thrust_n = run.log.peak_desired_thrust_n;
  s.peak_desired_time_s = run.log.peak_desired_time_s;
  s.saturated_ticks = run.log.saturated_ticks;
  s.control_ticks = run.log.control_ticks;

  // Location sequence.
  const double start = result.trace.empty() ? 0.0 : result.trace.front().time_s;
  LocationVisit current{automaton.location(automaton.initial_location()).name, start, start, ""};
  std::optional<double> assemble_time;
  for (const EventRecord& e : result.events) {
    current.leave_s = e.time_s;
    current.left_by = e.label;
    s.visits.push_back(current);
    current = LocationVisit{automaton.location(e.to).name, e.time_s, e.time_s, ""};
    const std::string& from = automaton.location(e.from).name;
    const std::string& to = automaton.location(e.to).name;
    if (from == loc::kSeparated && to == loc::kStandby && !assemble_time) assemble_time = e.time_s;
    if (from == loc::kApproach && to == loc::kStandby) ++s.alignment_retries;
    if (from == loc::kDocking && to == loc::kApproach) ++s.docking_retries;
    if (e.label == "captured" && !s.capture_time_s) s.capture_time_s = e.time_s;
    if (e.label == "released" && !s.release_time_s) s.release_time_s = e.time_s;
    if (to == loc::kAbort || to == loc::kAbortDocked) s.abort_cause = e.label;
  }
  current.leave_s = result.final_time_s;
  s.visits.push_back(current);
  if (assemble_time && s.capture_time_s) s.docking_duration_s = *s.capture_time_s - *assemble_time;

  const std::string& last = automaton.location(result.final_location).name;
  if (result.status != RunStatus::kCompleted) {
    s.outcome = "incomplete";
  } else if (last == loc::kComplete) {
    s.outcome = "complete";
  } else if (last == loc::kAbort || last == loc::kAbortDocked) {
    s.outcome = last;
  } else {
    s.outcome = "incomplete";
  }

  // Switches: thrust totals from the controllers' log, excursions from the trace.
  const double target_z = c.female.start_position_m.z();
  for (std::size_t k = 0; k < run.log.switches.size(); ++k) {
    const SwitchRecord& r = run.log.switches[k];
    SwitchSummary w;
    w.time_s = r.time_s;
    w.to_assembled = r.to_assembled;
    w.total_before_n = r.total_before_n;
    w.total_new_raw_n = r.total_new_raw_n;
    w.total_new_applied_n = r.total_new_applied_n;
    w.total_jump_n = r.total_new_applied_n - r.total_before_n;
    const double after_end = k + 1 < run.log.switches.size()
                                 ? std::min(r.time_s + kSwitchWindow_s, run.log.switches[k + 1].time_s)
                                 : r.time_s + kSwitchWindow_s;
    w.max_rise_m = -std::numeric_limits<double>::infinity();
    for (const TraceSample& sample : result.trace) {
      if (sample.kind != SampleKind::kOutput) continue;
      const double error = mean_altitude(models, docked_layout(automaton, sample.location), sample.state) - target_z;
      if (sample.time_s >= r.time_s && sample.time_s <= after_end) {
        w.max_rise_m = std::max(w.max_rise_m, error);
        w.altitude_excursion_m = std::max(w.altitude_excursion_m, std::abs(error));
        const auto desired = sample.discrete.segment<L::kRotors>(L::kDesired);
        w.peak_desired_thrust_n = std::max(w.peak_desired_thrust_n, desired.maxCoeff());
        if (desired.maxCoeff() > c.max_thrust_n || desired.minCoeff() < 0.0) ++w.clipped_samples;
      } else if (sample.time_s >= r.time_s - kSwitchWindow_s && sample.time_s < r.time_s) {
        w.altitude_excursion_before_m = std::max(w.altitude_excursion_before_m, std::abs(error));
      }
    }
    if (!std::isfinite(w.max_rise_m)) w.max_rise_m = 0.0;
    s.switches.push_back(w);
  }
  return s;
}

MissionTable mission_table(const MissionRun& run) {
  const HybridAutomaton& automaton = *run.automaton;
  const MissionConfig& c = run.config;
  const MissionModels models = MissionModels::from(c);
  MissionTable table;
  for (const char* unit : {"female", "male"}) {
    for (const char* q : {"x", "y", "z", "roll", "pitch", "yaw"}) table.columns.push_back(std::string(unit) + "_" + q);
  }
  for (int i = 1; i <= L::kRotors; ++i) table.columns.push_back("thrust" + std::to_string(i));
  for (int i = 1; i <= L::kRotors; ++i) table.columns.push_back("desired" + std::to_string(i));
  for (const char* n : {"weight_female", "weight_male", "robustness_1", "robustness_2", "magnet", "pegs",
                        "female_z_error", "male_z_error", "total_desired"}) {
    table.columns.emplace_back(n);
  }
  for (const TraceSample& sample : run.result.trace) {
    if (sample.kind == SampleKind::kFinal && !table.rows.empty()) continue;
    const bool docked = docked_layout(automaton, sample.location);
    std::vector<double> row;
    row.reserve(table.columns.size() + 1);
    row.push_back(sample.time_s);
    const UnitFrames frames = true_frames(models, docked, sample.state);
    for (const FramePose* f : {&frames.female, &frames.male}) {
      for (int k = 0; k < 3; ++k) row.push_back(f->position_m[k]);
      const Eigen::Vector3d rpy = roll_pitch_yaw(f->orientation.toRotationMatrix());
      for (int k = 0; k < 3; ++k) row.push_back(rpy[k]);
    }
    const int thrusts = docked ? L::kDockedThrusts : L::kSeparateThrusts;
    for (int i = 0; i < L::kRotors; ++i) row.push_back(sample.state[thrusts + i]);
    for (int i = 0; i < L::kRotors; ++i) row.push_back(sample.discrete[L::kDesired + i]);
    row.push_back(sample.discrete[L::kWeightFemale]);
    row.push_back(sample.discrete[L::kWeightMale]);
    const UnitFrames measured = measured_frames(c, models, docked, sample.state);
    const RelativePose pose = relative_pose(measured.female, measured.male);
    row.push_back(robustness(c.tolerances.alignment, pose));
    row.push_back(robustness(c.tolerances.docking, pose));
    row.push_back(sample.discrete[L::kMagnet]);
    row.push_back(sample.discrete[L::kPegs]);
    row.push_back(frames.female.position_m.z() - c.female.start_position_m.z());
    row.push_back(frames.male.position_m.z() - c.male.start_position_m.z());
    row.push_back(sample.discrete.segment<L::kRotors>(L::kDesired).sum());
    table.rows.push_back(std::move(row));
    table.locations.push_back(automaton.location(sample.location).name);
  }
  table.columns.insert(table.columns.begin(), "time_s");
  return table;
}

}  // namespace trady
