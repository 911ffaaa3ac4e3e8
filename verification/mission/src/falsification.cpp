#include "trady/verification/falsification.hpp"

#include "trady/verification/unit_cube_search.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>

#include "trady/guards/relative_pose.hpp"
#include "trady/robot/mission_report.hpp"

namespace trady {
namespace {

constexpr int kDimension = 9;
constexpr double kPolishStep = 0.1;  // COBYLA's first step after the global search (unit cube)

// A uniform double in [0, 1) from the engine's bits (the same on every standard library).
double unit_draw(std::mt19937_64& engine) { return static_cast<double>(engine() >> 11) * 0x1.0p-53; }

FalsificationPoint point_from(const std::vector<double>& u, const FalsificationSpace& s, const MissionConfig& base) {
  FalsificationPoint p;
  p.push_time_s = s.push_earliest_s + u[0] * (s.push_latest_s - s.push_earliest_s);
  p.push_direction_rad = 2.0 * std::numbers::pi * u[1] - std::numbers::pi;
  p.push_magnitude_n = s.push_max_n * u[2];
  p.offset_y_m = (2.0 * u[3] - 1.0) * s.offset_max_m;
  p.offset_z_m = (2.0 * u[4] - 1.0) * s.offset_max_m;
  p.female_mass_scale = base.female.mass_scale + (2.0 * u[5] - 1.0) * s.mass_scale_spread;
  p.male_mass_scale = base.male.mass_scale + (2.0 * u[6] - 1.0) * s.mass_scale_spread;
  p.gust_sigma_scale = s.gust_sigma_scale.lo + u[7] * (s.gust_sigma_scale.hi - s.gust_sigma_scale.lo);
  p.interaction_gain_scale =
      s.interaction_gain_scale.lo + u[8] * (s.interaction_gain_scale.hi - s.interaction_gain_scale.lo);
  return p;
}

void check(const FalsificationOptions& o) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("falsification: " + what); };
  if (o.evaluations < 2) fail("evaluations must be ≥ 2, got " + std::to_string(o.evaluations));
  if (o.restarts < 1) fail("restarts must be ≥ 1, got " + std::to_string(o.restarts));
  const FalsificationSpace& s = o.space;
  if (!(s.push_earliest_s >= 0.0 && s.push_latest_s > s.push_earliest_s)) {
    fail("the push window must satisfy 0 ≤ push_earliest_s < push_latest_s");
  }
  if (!(s.push_max_n >= 0.0) || s.push_ticks < 1) fail("push_max_n must be ≥ 0 [N] and push_ticks ≥ 1");
  if (!(s.offset_max_m >= 0.0) || !(s.mass_scale_spread >= 0.0)) fail("offset_max_m and mass_scale_spread must be ≥ 0");
  for (const auto& [name, r] :
       {std::pair<const char*, const UniformRange*>{"gust_sigma_scale", &s.gust_sigma_scale},
        std::pair<const char*, const UniformRange*>{"interaction_gain_scale", &s.interaction_gain_scale}}) {
    if (!(std::isfinite(r->lo) && std::isfinite(r->hi) && r->lo >= 0.0 && r->lo <= r->hi)) {
      fail(std::string(name) + " must be a range with 0 ≤ lo ≤ hi, got [" + std::to_string(r->lo) + ", " +
           std::to_string(r->hi) + "]");
    }
  }
  if (!(o.altitude_limit_m > 0.0)) fail("altitude_limit_m must be > 0 [m]");
  if (o.method == FalsificationMethod::kGlobal && !(o.global_share > 0.0 && o.global_share <= 1.0)) {
    fail("global_share must be in (0, 1], got " + std::to_string(o.global_share));
  }
}

bool docked(const HybridAutomaton& h, LocationId location) {
  return h.location(location).layout.find_segment("pair.position_m") != nullptr;
}

// The probe's true relative pose in the female's {C} frame and whether it is at or inside the mouth.
struct ProbeSample {
  double lateral_error_m = 0.0;
  bool at_mouth = false;
};

ProbeSample probe_sample(const MissionConfig& c, const MissionModels& models, const StateVector& x) {
  const UnitFrames f = true_frames(models, false, x);
  const RelativePose p = relative_pose(f.female, f.male);
  const double mouth = c.tolerances.docking.target_position_m.x() + c.mechanism.drogue_depth_m;
  return ProbeSample{p.position_m.tail<2>().norm(), p.position_m.x() <= mouth};
}

}  // namespace

std::string to_string(FalsificationSpec spec) {
  return spec == FalsificationSpec::kAltitudeAfterSwitch ? "altitude" : "no_snag";
}

std::string to_string(FalsificationMethod method) { return method == FalsificationMethod::kLocal ? "local" : "global"; }

FalsificationMethod falsification_method_from_string(const std::string& name) {
  if (name == "local") return FalsificationMethod::kLocal;
  if (name == "global") return FalsificationMethod::kGlobal;
  throw std::invalid_argument("unknown search method '" + name +
                              "'; known: local (COBYLA restarts), global (CRS2 global search, then COBYLA)");
}

FalsificationSpec falsification_spec_from_string(const std::string& name) {
  if (name == "altitude") return FalsificationSpec::kAltitudeAfterSwitch;
  if (name == "no_snag") return FalsificationSpec::kNoSnag;
  throw std::invalid_argument("unknown specification '" + name +
                              "'; known: altitude (|z error| after each switch ≤ limit), no_snag");
}

double specification_robustness(FalsificationSpec spec, const MissionRun& run, double altitude_limit_m) {
  if (spec == FalsificationSpec::kAltitudeAfterSwitch) {
    const MissionSummary s = summarize(run);
    if (s.switches.empty()) return -altitude_limit_m;
    double worst = 0.0;
    for (const SwitchSummary& w : s.switches) worst = std::max(worst, w.altitude_excursion_m);
    return altitude_limit_m - worst;
  }
  // kNoSnag: capture radius − ρ wherever the probe is at or inside the drogue's mouth.
  return specification_trace(spec, run, altitude_limit_m).robustness;
}

SpecificationTrace specification_trace(FalsificationSpec spec, const MissionRun& run, double altitude_limit_m) {
  const MissionConfig& c = run.config;
  const MissionModels models = MissionModels::from(c);
  const HybridAutomaton& h = *run.automaton;
  SpecificationTrace t;
  t.spec = spec;
  for (const SwitchRecord& s : run.log.switches) t.switch_times_s.push_back(s.time_s);
  auto add = [&](double time_s, LocationId location, const StateVector& x, double signal, bool checked) {
    const UnitFrames f = true_frames(models, docked(h, location), x);
    t.time_s.push_back(time_s);
    t.locations.push_back(h.location(location).name);
    t.signal.push_back(signal);
    t.checked.push_back(checked);
    t.female_z_error_m.push_back(f.female.position_m.z() - c.female.start_position_m.z());
    t.male_z_error_m.push_back(f.male.position_m.z() - c.male.start_position_m.z());
  };

  if (spec == FalsificationSpec::kAltitudeAfterSwitch) {
    t.limit = altitude_limit_m;
    // The windows of summarize(): [switch, switch + 5 s], cut at the next switch.
    for (std::size_t k = 0; k < t.switch_times_s.size(); ++k) {
      const double end = k + 1 < t.switch_times_s.size()
                             ? std::min(t.switch_times_s[k] + kSwitchWindow_s, t.switch_times_s[k + 1])
                             : t.switch_times_s[k] + kSwitchWindow_s;
      t.windows_s.emplace_back(t.switch_times_s[k], end);
    }
    const double target_z = c.female.start_position_m.z();
    double worst = 0.0;
    for (const TraceSample& sample : run.result.trace) {
      if (sample.kind != SampleKind::kOutput) continue;
      const auto [female, male] = unit_states(models, docked(h, sample.location), sample.state);
      const double error =
          0.5 * (female[RigidBodyState::kPosition + 2] + male[RigidBodyState::kPosition + 2]) - target_z;
      const bool checked = std::any_of(t.windows_s.begin(), t.windows_s.end(), [&](const auto& w) {
        return sample.time_s >= w.first && sample.time_s <= w.second;
      });
      if (checked) worst = std::max(worst, std::abs(error));
      add(sample.time_s, sample.location, sample.state, error, checked);
    }
    t.robustness = t.windows_s.empty() ? -altitude_limit_m : altitude_limit_m - worst;
    return t;
  }

  t.limit = c.mechanism.capture_radius_m;
  t.robustness = c.mechanism.capture_radius_m;
  auto visit = [&](double time_s, LocationId location, const StateVector& x) {
    const std::string& name = h.location(location).name;
    if (name != mission_location::kApproach && name != mission_location::kDocking) {
      add(time_s, location, x, std::numeric_limits<double>::quiet_NaN(), false);
      return;
    }
    const ProbeSample p = probe_sample(c, models, x);
    if (p.at_mouth) t.robustness = std::min(t.robustness, c.mechanism.capture_radius_m - p.lateral_error_m);
    add(time_s, location, x, p.lateral_error_m, p.at_mouth);
  };
  // The snag itself is located exactly by the FSM; its pre-jump state is the decisive sample.
  auto snag = run.result.events.begin();
  auto next_snag = [&] {
    while (snag != run.result.events.end() && snag->label != "snag") ++snag;
  };
  next_snag();
  for (const TraceSample& s : run.result.trace) {
    for (; snag != run.result.events.end() && snag->time_s <= s.time_s; ++snag, next_snag()) {
      visit(snag->time_s, snag->from, snag->pre_state);
    }
    visit(s.time_s, s.location, s.state);
  }
  for (; snag != run.result.events.end(); ++snag, next_snag()) visit(snag->time_s, snag->from, snag->pre_state);
  return t;
}

MissionConfig apply_falsification_point(const MissionConfig& base, const FalsificationSpace& space,
                                        const FalsificationPoint& p) {
  MissionConfig c = base;
  c.male.start_position_m += Eigen::Vector3d(0.0, p.offset_y_m, p.offset_z_m);
  c.female.mass_scale = p.female_mass_scale;
  c.male.mass_scale = p.male_mass_scale;
  c.disturbances.gust.sigma_n *= p.gust_sigma_scale;
  c.disturbances.interaction.gain_n *= p.interaction_gain_scale;
  if (p.push_magnitude_n > 0.0) {
    TimedInput push;
    push.time_s = p.push_time_s;
    push.command = MissionCommand::kPush;
    push.ticks = space.push_ticks;
    push.on_male = true;
    push.force_n =
        p.push_magnitude_n * Eigen::Vector3d(std::sin(p.push_direction_rad), std::cos(p.push_direction_rad), 0.0);
    c.inputs.push_back(push);
  }
  c.name = base.name + "_worst_case";
  return c;
}

FalsificationResult falsify(const MissionConfig& scenario, const FalsificationOptions& options) {
  check(options);
  scenario.validate();
  // The scenario as given: its YAML reads back bit for bit (tests/scenarios), so worst_case.yaml
  // replays to best_robustness exactly.
  const MissionConfig& base = scenario;
  FalsificationResult result;
  result.nominal_robustness = specification_robustness(options.spec, run_mission(base), options.altitude_limit_m);
  result.best_robustness = std::numeric_limits<double>::infinity();

  std::vector<double> u_of_best(kDimension, 0.5);
  // NLopt's CRS2 can overshoot its maxeval by a few (its local mutation evaluates extra points), so
  // each phase also stops itself here, at exactly `stop_at` evaluations.
  int stop_at = options.evaluations;
  auto evaluate = [&](const std::vector<double>& u) {
    if (result.evaluations >= stop_at) throw nlopt::forced_stop();
    const FalsificationPoint p = point_from(u, options.space, base);
    const double r = specification_robustness(
        options.spec, run_mission(apply_falsification_point(base, options.space, p)), options.altitude_limit_m);
    result.history.push_back(r);
    ++result.evaluations;
    if (r < result.best_robustness) {
      result.best_robustness = r;
      result.best = p;
      u_of_best = u;
    }
    return r;
  };

  const int budget = options.evaluations;
  if (options.method == FalsificationMethod::kGlobal) {
    // CRS2-LM keeps a population of at least n + 1 points (NLopt's default is 10 (n + 1)): a
    // population of half the global budget leaves as many evaluations for its reflections.
    const int global_budget = std::clamp(static_cast<int>(std::lround(options.global_share * budget)),
                                         std::min(budget, kDimension + 1), budget);
    const auto population = static_cast<unsigned>(std::clamp(global_budget / 2, kDimension + 1, 10 * (kDimension + 1)));
    std::vector<double> u(kDimension, 0.5);
    nlopt::srand(options.seed);
    stop_at = global_budget;
    minimise_on_unit_cube(nlopt::GN_CRS2_LM, u, global_budget, 0.0, evaluate, population);
    result.global_evaluations = result.evaluations;
    stop_at = budget;
    if (result.evaluations < budget) {
      std::vector<double> best = u_of_best;
      minimise_on_unit_cube(nlopt::LN_COBYLA, best, budget - result.evaluations, kPolishStep, evaluate);
    }
  } else {
    // COBYLA (derivative-free, bounded, works from n + 1 evaluations) from seeded starting points.
    std::mt19937_64 engine(options.seed);
    for (int k = 0; k < options.restarts && result.evaluations < budget; ++k) {
      std::vector<double> u(kDimension, 0.5);
      if (k > 0) {
        for (double& v : u) v = unit_draw(engine);
      }
      const int remaining = budget - result.evaluations;
      const int share = k + 1 == options.restarts ? remaining : std::max(2, remaining / (options.restarts - k));
      minimise_on_unit_cube(nlopt::LN_COBYLA, u, share, 0.25, evaluate);
    }
  }
  result.worst_case = apply_falsification_point(base, options.space, result.best);
  return result;
}

}  // namespace trady
