// End-to-end runs of the TRADY mission automaton: the full assembly → assembled → disassembly
// sequence, every jump checked against its guard, forced retries, a forced snag, and the two guard
// semantics on the same seed.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "trady/automata/simulation_options.hpp"
#include "trady/automata/simulator.hpp"
#include "trady/controllers/dynamics_models.hpp"
#include "trady/robot/mission.hpp"
#include "trady/robot/mission_report.hpp"

namespace trady {
namespace {

namespace loc = mission_location;

std::vector<std::string> sequence(const MissionSummary& s) {
  std::vector<std::string> names;
  for (const LocationVisit& v : s.visits) names.push_back(v.location);
  return names;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : " → ") + n;
  return out;
}

// Runs shared by several tests (each takes a second or two).
const MissionRun& default_run() {
  static const MissionRun run = run_mission(MissionConfig::paper_default());
  return run;
}

TEST(Mission, DefaultScenarioAssemblesHoldsAndDisassembles) {
  const MissionRun& run = default_run();
  const MissionSummary s = summarize(run);
  ASSERT_EQ(s.status, RunStatus::kCompleted) << s.message;
  EXPECT_EQ(s.outcome, "complete") << joined(sequence(s)) << " seed " << run.config.seed;
  // The nominal path, possibly with retries in between.
  const std::vector<std::string> names = sequence(s);
  const std::vector<std::string> milestones = {loc::kSeparated,   loc::kStandby,   loc::kApproach, loc::kDocking,
                                               loc::kToAssembled, loc::kAssembled, loc::kToUnit,   loc::kUndocking,
                                               loc::kSeparation,  loc::kComplete};
  auto it = names.begin();
  for (const std::string& m : milestones) {
    it = std::find(it, names.end(), m);
    ASSERT_NE(it, names.end()) << "missing " << m << " in " << joined(names);
  }
  ASSERT_TRUE(s.docking_duration_s.has_value());
  EXPECT_GT(*s.docking_duration_s, 1.0);
  ASSERT_EQ(s.switches.size(), 2u);
  EXPECT_TRUE(s.switches[0].to_assembled);
  EXPECT_FALSE(s.switches[1].to_assembled);
  // The docking lock is engaged exactly between capture and the release command.
  const int magnet = run.automaton->discrete_layout().component("magnet_engaged");
  for (const TraceSample& sample : run.result.trace) {
    const std::string& name = run.automaton->location(sample.location).name;
    const bool locked = sample.discrete[magnet] > 0.5;
    if (name == loc::kToAssembled || name == loc::kAssembled || name == loc::kToUnit) {
      EXPECT_TRUE(locked) << name << " at " << sample.time_s;
    }
    if (name == loc::kSeparated || name == loc::kStandby || name == loc::kApproach || name == loc::kSeparation) {
      EXPECT_FALSE(locked) << name << " at " << sample.time_s;
    }
  }
}

// Every jump happened where its guard holds: at the logged pre-jump state the guard holds (within
// the crossing's rounding); for edges that fire on a crossing, it did not hold at the last trace
// sample in that location before the jump (so the jump was not late).
TEST(Mission, EveryJumpHappenedWhereItsGuardHolds) {
  const MissionRun& run = default_run();
  const HybridAutomaton& h = *run.automaton;
  ASSERT_FALSE(run.result.events.empty());
  for (const EventRecord& e : run.result.events) {
    const Edge& edge = h.edge(e.edge);
    EXPECT_TRUE(edge.guard.holds(e.time_s, e.pre_state, e.pre_discrete, 1e-6))
        << edge.label << " at " << e.time_s << ": robustness "
        << edge.guard.robustness(e.time_s, e.pre_state, e.pre_discrete);
    EXPECT_EQ(e.post_state.size(), h.location(e.to).dimension);
    // The last output sample strictly before the jump, in the source location.
    const TraceSample* before = nullptr;
    for (const TraceSample& s : run.result.trace) {
      if (s.time_s >= e.time_s - 1e-9) break;
      if (s.kind == SampleKind::kOutput) before = &s;
    }
    if (before != nullptr && before->location == e.from && !edge.urgent) {
      EXPECT_LT(edge.guard.robustness(before->time_s, before->state, before->discrete), 1e-6)
          << edge.label << " already held at " << before->time_s << " (jump at " << e.time_s << ")";
    }
  }
}

TEST(Mission, CaptureConservesMomentumAndReleaseSplitsAtRest) {
  const MissionRun& run = default_run();
  const MissionModels models = MissionModels::from(run.config);
  for (const EventRecord& e : run.result.events) {
    if (e.label != "captured" && e.label != "released") continue;
    const bool capture = e.label == "captured";
    const StateVector& separate = capture ? e.pre_state : e.post_state;
    const StateVector& docked = capture ? e.post_state : e.pre_state;
    const auto [f, m] = unit_states(models, false, separate);
    const Eigen::Vector3d p_units = models.female_body.mass_kg * f.segment<3>(RigidBodyState::kVelocity) +
                                    models.male_body.mass_kg * m.segment<3>(RigidBodyState::kVelocity);
    const Eigen::Vector3d p_pair = models.pair_body.mass_kg * docked.segment<3>(RigidBodyState::kVelocity);
    EXPECT_LT((p_units - p_pair).norm(), 1e-9 * (1.0 + p_pair.norm())) << e.label << " at " << e.time_s;
  }
}

TEST(Mission, GustDuringApproachForcesStandbyApproachRetriesThatEnd) {
  MissionConfig config = MissionConfig::paper_default();
  // A lateral push on the male during Approach (sec. Approach State: recover through Standby).
  const MissionSummary base = summarize(default_run());
  double approach_start = 0.0;
  for (const LocationVisit& v : base.visits) {
    if (v.location == loc::kApproach) {
      approach_start = v.enter_s;
      break;
    }
  }
  ASSERT_GT(approach_start, 0.0);
  config.disturbances.impulses.push_back(GustImpulse{approach_start + 1.0, 0.3, true, Eigen::Vector3d(0.0, 3.0, 0.0)});
  const MissionRun run = run_mission(config);
  const MissionSummary s = summarize(run);
  ASSERT_EQ(s.status, RunStatus::kCompleted) << s.message;
  EXPECT_GE(s.alignment_retries, 1) << joined(sequence(s));
  EXPECT_TRUE(s.outcome == "complete" || s.outcome == "abort") << s.outcome << ": " << joined(sequence(s));
  EXPECT_EQ(s.outcome, "complete") << joined(sequence(s));
}

TEST(Mission, ForcedSnagEndsInAbortNotInAHang) {
  MissionConfig config = MissionConfig::paper_default();
  // Motion capture reports the male 3 cm to the side of where it is: the FSM believes it aligned,
  // the probe meets the drogue outside its capture radius.
  config.male.position_bias_m = Eigen::Vector3d(0.0, 0.03, 0.0);
  const MissionRun run = run_mission(config);
  const MissionSummary s = summarize(run);
  ASSERT_EQ(s.status, RunStatus::kCompleted) << s.message;
  EXPECT_EQ(s.outcome, loc::kAbort) << joined(sequence(s));
  EXPECT_EQ(s.abort_cause, "snag") << joined(sequence(s));
  EXPECT_LT(s.simulated_s, config.end_time_s) << "the run should end soon after Abort (terminal dwell)";
}

TEST(Mission, SnagAlreadyTrueOnEnteringApproachFiresAtOnce) {
  // GIVEN a standby point inside the drogue's reach and the male waiting there 4 cm off the axis,
  // where motion capture (biased by −4 cm) sees it on the axis.
  // WHEN Approach is entered with the snag's guard already true (no zero crossing ahead)
  // THEN the hazard fires at that instant: hazards are urgent. (Found by `trady falsify --spec
  // no_snag`: a non-urgent snag edge waited for a crossing that never came, and the run hung on in
  // Approach until the assembly timeout.)
  MissionConfig config = MissionConfig::paper_default();
  const double d_dock = config.tolerances.docking.target_position_m.x();
  const double mouth = d_dock + config.mechanism.drogue_depth_m;
  // Standby inside the drogue's reach: the male waits there, 4 cm off the axis.
  config.tolerances.alignment.target_position_m.x() = mouth - 0.01;
  config.timeline.separation_distance_m = mouth - 0.01;
  config.male.start_position_m = config.female.start_position_m + Eigen::Vector3d(mouth - 0.01, 0.04, 0.0);
  config.male.position_bias_m = Eigen::Vector3d(0.0, -0.04, 0.0);
  config.disturbances.interaction.enabled = false;
  for (auto semantics : {GuardSemantics::kContinuous, GuardSemantics::kSampled}) {
    config.semantics = semantics;
    const MissionRun run = run_mission(config);
    const MissionSummary s = summarize(run);
    ASSERT_EQ(s.status, RunStatus::kCompleted) << s.message;
    EXPECT_EQ(s.abort_cause, "snag") << joined(sequence(s));
    double approach_at = -1.0;  // the last entry into Approach before the snag
    double snag_at = -1.0;
    for (const auto& e : run.result.events) {
      if (e.label == "snag") {
        snag_at = e.time_s;
        break;
      }
      if (run.automaton->location(e.to).name == loc::kApproach) approach_at = e.time_s;
    }
    EXPECT_GE(approach_at, config.timeline.assemble_at_s) << joined(sequence(s));
    EXPECT_DOUBLE_EQ(snag_at, approach_at) << joined(sequence(s));
  }
}

TEST(Mission, SampledSemanticsGivesTheSameSequenceWithinOneControlPeriod) {
  const MissionSummary continuous = summarize(default_run());
  MissionConfig config = MissionConfig::paper_default();
  config.semantics = GuardSemantics::kSampled;
  const MissionSummary sampled = summarize(run_mission(config));
  ASSERT_EQ(sequence(continuous), sequence(sampled))
      << "continuous: " << joined(sequence(continuous)) << "\nsampled: " << joined(sequence(sampled));
  // A sampled guard is seen at the first 40 Hz tick at or after its crossing: each jump adds at most
  // one period of delay to the offset it inherits from the jumps before (the trajectories differ
  // by then). Clock guards are quantised to the same grid.
  const double period = config.controllers.position_period_s;
  double previous = 0.0;
  double largest = 0.0;
  for (std::size_t i = 1; i < continuous.visits.size(); ++i) {
    const double dt = sampled.visits[i].enter_s - continuous.visits[i].enter_s;
    EXPECT_LE(std::abs(dt - previous), period + 1e-9) << continuous.visits[i].location;
    EXPECT_LE(std::abs(dt), 2.0 * period) << continuous.visits[i].location;
    largest = std::max(largest, std::abs(dt));
    previous = dt;
  }
  RecordProperty("largest_event_time_difference_s", std::to_string(largest));
}

// A mission driven in segments, as a test harness or an operator console would: run to a time, change
// the inputs, run on.
class SegmentedMission {
 public:
  explicit SegmentedMission(MissionConfig config)
      : config_(std::move(config)),
        automaton_(make_mission(config_)),
        context_(ExecutionContext::initial(automaton_, config_.seed)) {}

  void run_until(double t_s) {
    SimulationOptions o = mission_simulation_options(config_);
    o.end_time_s = t_s;
    const SimulationResult r = Simulator(automaton_, o).run(context_);
    ASSERT_EQ(r.status, RunStatus::kCompleted) << r.message;
    events_.insert(events_.end(), r.events.begin(), r.events.end());
  }
  MissionInputs& inputs() { return mission_inputs(context_); }
  [[nodiscard]] std::string location() const { return automaton_.location(context_.location).name; }
  [[nodiscard]] std::vector<std::string> labels() const {
    std::vector<std::string> l;
    for (const EventRecord& e : events_) l.push_back(e.label);
    return l;
  }
  [[nodiscard]] const ExecutionContext& context() const { return context_; }
  [[nodiscard]] const std::vector<EventRecord>& events() const { return events_; }

 private:
  MissionConfig config_;
  HybridAutomaton automaton_;
  ExecutionContext context_;
  std::vector<EventRecord> events_;
};

bool contains(const std::vector<std::string>& v, const std::string& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

TEST(MissionInputs, OperatorAssembleStartsEarlyAndAbortEndsInAbort) {
  MissionConfig config = MissionConfig::paper_default();
  config.timeline.assemble_at_s = 1000.0;  // only the operator starts it
  SegmentedMission m(config);
  m.run_until(1.0);
  EXPECT_EQ(m.location(), loc::kSeparated);
  m.inputs().assemble = true;
  m.run_until(1.5);
  ASSERT_TRUE(contains(m.labels(), "operator_assemble")) << joined(m.labels());
  // The command takes effect at the next control tick (5 ms).
  EXPECT_NEAR(m.events().front().time_s, 1.0, config.controllers.control_period_s + 1e-9);
  m.run_until(6.0);
  m.inputs().abort = true;
  m.run_until(6.1);
  EXPECT_EQ(m.location(), loc::kAbort) << joined(m.labels());
  EXPECT_EQ(m.events().back().label, "operator_abort");
  EXPECT_EQ(m.context().discrete[mission_discrete_layout().component("request.abort")], 0.0)
      << "the request is consumed by the jump";
}

TEST(MissionInputs, OperatorAbortWhileDockedKeepsThePairLocked) {
  SegmentedMission m(MissionConfig::paper_default());
  m.run_until(18.0);
  ASSERT_EQ(m.location(), loc::kAssembled) << joined(m.labels());
  m.inputs().abort = true;
  m.run_until(20.0);
  EXPECT_EQ(m.location(), loc::kAbortDocked) << joined(m.labels());
  EXPECT_GT(m.context().discrete[mission_discrete_layout().component("magnet_engaged")], 0.5);
  EXPECT_GT(m.context().discrete[mission_discrete_layout().component("pegs_engaged")], 0.5);
}

TEST(MissionInputs, ServoFaultInDockingEndsByTimeout) {
  SegmentedMission m(MissionConfig::paper_default());
  m.inputs().servo_fault = true;
  m.run_until(30.0);
  EXPECT_FALSE(contains(m.labels(), "captured")) << joined(m.labels());
  EXPECT_EQ(m.location(), loc::kAbort) << joined(m.labels());
  EXPECT_EQ(m.events().back().label, "timeout") << joined(m.labels());
}

TEST(MissionInputs, ServoFaultInUndockingEndsLockedInAbortDocked) {
  SegmentedMission m(MissionConfig::paper_default());
  m.run_until(25.0);
  ASSERT_EQ(m.location(), loc::kToUnit) << joined(m.labels());
  m.inputs().servo_fault = true;
  m.run_until(35.0);
  EXPECT_FALSE(contains(m.labels(), "released")) << joined(m.labels());
  EXPECT_EQ(m.location(), loc::kAbortDocked) << joined(m.labels());
}

TEST(MissionInputs, OperatorDisassembleAndSensorDropout) {
  MissionConfig config = MissionConfig::paper_default();
  config.timeline.hold_s = 1000.0;  // only the operator ends the hold
  SegmentedMission m(config);
  m.run_until(17.0);
  ASSERT_EQ(m.location(), loc::kAssembled) << joined(m.labels());
  m.inputs().sensor_dropout_ticks = 20;  // 0.1 s without new measurements
  m.run_until(18.0);
  EXPECT_EQ(m.location(), loc::kAssembled);
  EXPECT_EQ(m.inputs().sensor_dropout_ticks, 0);
  m.inputs().disassemble = true;
  m.run_until(40.0);
  EXPECT_TRUE(contains(m.labels(), "operator_disassemble")) << joined(m.labels());
  EXPECT_EQ(m.location(), loc::kComplete) << joined(m.labels());
}

// The thrust jump of the paper's sec. Stability of System Switching, as the makers' code explains it:
// with the as-flown unit z allocation (Σλ_z = f_z) each unit's z integral holds g/η instead of g,
// η = m g / Σλ_s the vertical efficiency of its tilted rotors, and the assembled pseudo-inverse,
// which accounts for the tilt, turns that surplus into a jump; equation:lambda_z has none.
TEST(MissionSwitch, AsFlownAllocationCarriesTheTiltSurplusIntoAThrustJump) {
  const UnderActuatedModel unit = under_actuated_model(MissionConfig::paper_default().female.model);
  const double eta = unit.mass_kg * unit.gravity_mps2 / unit.static_thrust_n.sum();
  ASSERT_LT(eta, 0.97);  // the tilt matters
  struct Case {
    UnitZAllocation allocation;
    bool transition;
    SwitchRecord docking;
  };
  std::vector<Case> cases{{UnitZAllocation::kEquation, false, {}},
                          {UnitZAllocation::kAsFlown, false, {}},
                          {UnitZAllocation::kAsFlown, true, {}}};
  for (Case& k : cases) {
    MissionConfig c = MissionConfig::paper_default();
    c.controllers.unit.z_allocation = k.allocation;
    c.controllers.transition.enabled = k.transition;
    c.end_time_s = 16.0;  // past the docking switch
    const MissionRun run = run_mission(c);
    ASSERT_FALSE(run.log.switches.empty()) << to_string(k.allocation) << ": no switch by 16 s, seed " << c.seed;
    k.docking = run.log.switches.front();
    ASSERT_TRUE(k.docking.to_assembled);
  }
  const SwitchRecord& equation = cases[0].docking;
  const SwitchRecord& as_flown = cases[1].docking;
  // Each unit's z integral before the switch: its ratio between the allocations is 1/η (both
  // settled after 13 s of flight; gusts and noise move each by well under 1 %).
  for (int u = 0; u < 2; ++u) {
    EXPECT_NEAR(as_flown.position_integral_before_mps2[u].z() / equation.position_integral_before_mps2[u].z(),
                1.0 / eta, 0.01 / eta)
        << "unit " << u << ", η = " << eta;
  }
  // The jump: small with equation:lambda_z, several newtons as flown — at least half the surplus
  // the carried acceleration implies for the pair's weight, m_pair g (1/η − 1).
  const double pair_weight_n = 2.0 * unit.mass_kg * unit.gravity_mps2;
  const double surplus_n = pair_weight_n * (1.0 / eta - 1.0);
  EXPECT_LT(std::abs(equation.total_new_applied_n - equation.total_before_n), 0.1 * surplus_n);
  EXPECT_GT(as_flown.total_new_applied_n - as_flown.total_before_n, 0.5 * surplus_n)
      << "before " << as_flown.total_before_n << " N, after " << as_flown.total_new_applied_n << " N";
  // W(t) starts the assembled command at S_unit: no jump at the switch itself.
  const SwitchRecord& smoothed = cases[2].docking;
  EXPECT_GT(smoothed.total_new_raw_n - smoothed.total_before_n, 0.5 * surplus_n);
  EXPECT_NEAR(smoothed.total_new_applied_n, smoothed.total_before_n, 1e-9);
}

// Docked under unit control (to_unit, undocking) each unit holds its {C} at the tilt a level pair
// gives it (UnderActuatedTarget::level_roll_pitch_rad), so the two attitude loops no longer push
// against each other through the rigid coupling (0.047 rad each before). The pair still drifts while
// two position loops tuned for one unit fly it, and the male sags after the release until its z
// integral re-adapts to its own weight; both are bounded here (calm air, measured 0.25 m and 0.10 m).
TEST(MissionSwitch, DockedUnderUnitControlTheExcursionIsBounded) {
  MissionConfig c = MissionConfig::paper_default();
  c.disturbances.gust.enabled = false;
  c.disturbances.noise.enabled = false;
  const MissionRun run = run_mission(c);
  const MissionSummary s = summarize(run);
  ASSERT_EQ(s.outcome, "complete") << s.message;
  ASSERT_TRUE(s.release_time_s.has_value());
  const MissionTable table = mission_table(run);
  const std::size_t t = table.column("time_s"), fx = table.column("female_x"), fy = table.column("female_y"),
                    mz = table.column("male_z");
  std::optional<Eigen::Vector2d> start;
  double drift_m = 0.0, male_sag_m = 0.0;
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    const std::vector<double>& row = table.rows[i];
    const std::string& where = table.locations[i];
    if (where == loc::kToUnit || where == loc::kUndocking) {
      const Eigen::Vector2d p(row[fx], row[fy]);
      if (!start) start = p;
      drift_m = std::max(drift_m, (p - *start).norm());
    }
    if (row[t] > *s.release_time_s && row[t] < *s.release_time_s + 3.0) {
      male_sag_m = std::max(male_sag_m, c.male.start_position_m.z() - row[mz]);
    }
  }
  ASSERT_TRUE(start.has_value());
  EXPECT_LT(drift_m, 0.3);
  EXPECT_LT(male_sag_m, 0.15);
}

}  // namespace
}  // namespace trady

namespace trady {
namespace {

// The explicit Runge–Kutta integrator against a tight reference: the default mission with
// Dormand–Prince 5(4) at the scenario's tolerances (rtol 1e-6, atol 1e-8) takes the jumps of CVODE
// BDF at rtol 1e-10, atol 1e-12 — the same locations, every jump within 1e-6 s in continuous
// semantics and at the same ticks in sampled semantics — and ends within 1e-4 of its state.
MissionRun mission_with(GuardSemantics semantics, Integrator integrator, double rtol, double atol) {
  MissionConfig c = MissionConfig::paper_default();
  c.semantics = semantics;
  c.integrator = integrator;
  c.relative_tolerance = rtol;
  c.absolute_tolerance = atol;
  return run_mission(c);
}

MissionRun reference_run(GuardSemantics semantics) { return mission_with(semantics, Integrator::kBdf, 1e-10, 1e-12); }

MissionRun erk_run(GuardSemantics semantics) {
  return mission_with(semantics, Integrator::kErkDormandPrince, 1e-6, 1e-8);
}

void expect_same_jumps(const MissionRun& got, const MissionRun& want, double tolerance_s) {
  ASSERT_EQ(got.result.status, RunStatus::kCompleted) << got.result.message;
  ASSERT_EQ(got.result.events.size(), want.result.events.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < got.result.events.size(); ++i) {
    EXPECT_EQ(got.result.events[i].label, want.result.events[i].label) << i;
    EXPECT_EQ(got.result.events[i].to, want.result.events[i].to) << i;
    worst = std::max(worst, std::abs(got.result.events[i].time_s - want.result.events[i].time_s));
  }
  EXPECT_LE(worst, tolerance_s);
  const StateVector& a = got.result.final_state;
  const StateVector& b = want.result.final_state;
  ASSERT_EQ(a.size(), b.size());
  EXPECT_LE((a - b).cwiseAbs().maxCoeff(), 1e-4) << "final state";
}

TEST(MissionIntegrators, DormandPrinceTakesTheJumpsOfATightBdfReference) {
  expect_same_jumps(erk_run(GuardSemantics::kContinuous), reference_run(GuardSemantics::kContinuous), 1e-6);
}

TEST(MissionIntegrators, DormandPrinceTakesTheSameTicksInSampledSemantics) {
  expect_same_jumps(erk_run(GuardSemantics::kSampled), reference_run(GuardSemantics::kSampled), 0.0);
}

}  // namespace
}  // namespace trady
