#include "trady/verification/falsification.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>

#include <nlopt.hpp>

#include "trady/guards/relative_pose.hpp"
#include "trady/robot/mission_report.hpp"

namespace trady {
namespace {

constexpr int kDimension = 7;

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
  if (!(o.altitude_limit_m > 0.0)) fail("altitude_limit_m must be > 0 [m]");
}

}  // namespace

std::string to_string(FalsificationSpec spec) {
  return spec == FalsificationSpec::kAltitudeAfterSwitch ? "altitude" : "no_snag";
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
  const MissionConfig& c = run.config;
  const MissionModels models = MissionModels::from(c);
  const double mouth = c.tolerances.docking.target_position_m.x() + c.mechanism.drogue_depth_m;
  double r = c.mechanism.capture_radius_m;
  auto visit = [&](const StateVector& x) {
    const UnitFrames f = true_frames(models, false, x);
    const RelativePose p = relative_pose(f.female, f.male);
    if (p.position_m.x() <= mouth) r = std::min(r, c.mechanism.capture_radius_m - p.position_m.tail<2>().norm());
  };
  const HybridAutomaton& h = *run.automaton;
  for (const TraceSample& s : run.result.trace) {
    const std::string& name = h.location(s.location).name;
    if (name == mission_location::kApproach || name == mission_location::kDocking) visit(s.state);
  }
  // The snag itself is located exactly by the FSM; its pre-jump state is the decisive sample.
  for (const EventRecord& e : run.result.events) {
    if (e.label == "snag") visit(e.pre_state);
  }
  return r;
}

MissionConfig apply_falsification_point(const MissionConfig& base, const FalsificationSpace& space,
                                        const FalsificationPoint& p) {
  MissionConfig c = base;
  c.male.start_position_m += Eigen::Vector3d(0.0, p.offset_y_m, p.offset_z_m);
  c.female.mass_scale = p.female_mass_scale;
  c.male.mass_scale = p.male_mass_scale;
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

FalsificationResult falsify(const MissionConfig& base, const FalsificationOptions& options) {
  check(options);
  base.validate();
  FalsificationResult result;
  result.nominal_robustness = specification_robustness(options.spec, run_mission(base), options.altitude_limit_m);
  result.best_robustness = std::numeric_limits<double>::infinity();

  auto evaluate = [&](const std::vector<double>& u) {
    const FalsificationPoint p = point_from(u, options.space, base);
    const double r = specification_robustness(
        options.spec, run_mission(apply_falsification_point(base, options.space, p)), options.altitude_limit_m);
    result.history.push_back(r);
    ++result.evaluations;
    if (r < result.best_robustness) {
      result.best_robustness = r;
      result.best = p;
    }
    return r;
  };

  // COBYLA (derivative-free, bounded, works from n + 1 evaluations) from seeded starting points.
  std::mt19937_64 engine(options.seed);
  const int budget = options.evaluations;
  for (int k = 0; k < options.restarts && result.evaluations < budget; ++k) {
    std::vector<double> u(kDimension, 0.5);
    if (k > 0) {
      for (double& v : u) v = unit_draw(engine);
    }
    const int remaining = budget - result.evaluations;
    const int share = k + 1 == options.restarts ? remaining : std::max(2, remaining / (options.restarts - k));
    nlopt::opt opt(nlopt::LN_COBYLA, kDimension);
    opt.set_lower_bounds(std::vector<double>(kDimension, 0.0));
    opt.set_upper_bounds(std::vector<double>(kDimension, 1.0));
    opt.set_initial_step(0.25);
    opt.set_maxeval(share);
    opt.set_stopval(-std::numeric_limits<double>::infinity());
    opt.set_min_objective([](const std::vector<double>& x, std::vector<double>&,
                             void* data) { return (*static_cast<decltype(evaluate)*>(data))(x); },
                          &evaluate);
    double value = 0.0;
    try {
      (void)opt.optimize(u, value);
    } catch (const nlopt::roundoff_limited&) {
      // the local search stalled; keep what it found
    } catch (const nlopt::forced_stop&) {
    }
  }
  result.worst_case = apply_falsification_point(base, options.space, result.best);
  return result;
}

}  // namespace trady
