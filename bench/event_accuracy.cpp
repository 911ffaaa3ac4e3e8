// Event-time accuracy against cost: trady's Simulator (CVODE rootfinding) versus a fixed-step
// classical RK4 that finds guard crossings by a sign change between consecutive samples.
//
// Models: the bouncing ball (first 10 bounces) and the thermostat (first 20 switches) with the
// default parameters of trady::examples; errors are measured against the closed forms
// bouncing_ball_bounce_times / thermostat_switch_times.
//
// Usage: bench_event_accuracy [--quick]
//   --quick  3 repetitions of one run each (a smoke test); the default is 15 repetitions of at
//            least 20 ms each. Wall times are medians over the repetitions (std::chrono::steady_clock).

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "bench_support.hpp"
#include "trady/automata/simulator.hpp"
#include "trady/examples/bouncing_ball.hpp"
#include "trady/examples/thermostat.hpp"

#ifndef TRADY_BENCH_BUILD_TYPE
#define TRADY_BENCH_BUILD_TYPE "unknown"
#endif

namespace trady::bench {
namespace {

// ---------------------------------------------------------------------------------------------
// Timing

struct TimingPlan {
  int repetitions = 21;
  double min_sample_s = 0.01;  // a sample repeats the run until it lasts at least this long
};

// ---------------------------------------------------------------------------------------------
// One row of the table

struct Row {
  std::string method;
  std::string setting;
  bool example_default = false;      // the example's own options
  int compared = 0;                  // events compared with the closed form
  double max_error_s = 0.0;          // max_k |t_k − t_k*|
  double max_interval_error_s = 0;   // max_k |(t_k − t_{k−1}) − (t_k* − t_{k−1}*)|, t_{−1} = 0
  double us_per_event = 0.0;         // median wall time of a run / events in the run [µs]
  double us_per_event_min = 0.0;     // the same with the fastest repetition [µs]
  long rhs_evaluations = 0;          // every call of the flow, per run
  long steps = 0;                    // integrator steps, per run
  long root_calls = 0;               // calls of the guard/root function vector, per run
  std::string status;                // run status (trady) or "ok"
  std::function<std::size_t()> run;  // one timed run; returns the number of events it simulated
  std::size_t events_in_run = 0;
};

// Times every row's run: each repetition takes one sample of every row in turn (so a change of
// load on the machine during the benchmark affects all rows alike), a sample repeating the run
// until it lasts min_sample_s. Sets us_per_event (median) and us_per_event_min.
void time_rows(const std::vector<Row*>& rows, const TimingPlan& plan) {
  using Clock = std::chrono::steady_clock;
  auto seconds_of = [](Clock::duration d) { return std::chrono::duration<double>(d).count(); };
  std::vector<long> calls;
  for (Row* row : rows) {
    const auto t0 = Clock::now();
    (void)row->run();  // warm-up, and a first estimate of the cost of one run
    const double once = std::max(seconds_of(Clock::now() - t0), 1e-9);
    calls.push_back(std::max(1L, static_cast<long>(std::ceil(plan.min_sample_s / once))));
  }
  std::vector<std::vector<double>> samples(rows.size());
  for (int r = 0; r < plan.repetitions; ++r) {
    for (std::size_t i = 0; i < rows.size(); ++i) {
      bool same_events = true;
      const auto start = Clock::now();
      for (long c = 0; c < calls[i]; ++c) same_events = (rows[i]->run() == rows[i]->events_in_run) && same_events;
      samples[i].push_back(seconds_of(Clock::now() - start) / static_cast<double>(calls[i]));
      if (!same_events && rows[i]->status.find("differ") == std::string::npos)
        rows[i]->status += " (timed runs differ)";
    }
  }
  for (std::size_t i = 0; i < rows.size(); ++i) {
    std::vector<double>& s = samples[i];
    std::sort(s.begin(), s.end());
    const std::size_t n = s.size();
    const double median = n % 2 == 1 ? s[n / 2] : 0.5 * (s[n / 2 - 1] + s[n / 2]);
    const double events = static_cast<double>(std::max<std::size_t>(rows[i]->events_in_run, 1));
    rows[i]->us_per_event = 1e6 * median / events;
    rows[i]->us_per_event_min = 1e6 * s.front() / events;
  }
}

void compare_with_closed_form(const std::vector<double>& simulated, const std::vector<double>& exact, Row& row) {
  row.compared = static_cast<int>(std::min(simulated.size(), exact.size()));
  row.max_error_s = 0.0;
  row.max_interval_error_s = 0.0;
  for (int k = 0; k < row.compared; ++k) {
    const auto i = static_cast<std::size_t>(k);
    row.max_error_s = std::max(row.max_error_s, std::abs(simulated[i] - exact[i]));
    const double sim_interval = simulated[i] - (i == 0 ? 0.0 : simulated[i - 1]);
    const double exact_interval = exact[i] - (i == 0 ? 0.0 : exact[i - 1]);
    row.max_interval_error_s = std::max(row.max_interval_error_s, std::abs(sim_interval - exact_interval));
  }
}

// ---------------------------------------------------------------------------------------------
// trady's Simulator

// A copy of `automaton` whose flows count their calls in *counter (CVODE's own nfe leaves out the
// calls made for the difference-quotient Jacobian; this counts every call).
HybridAutomaton with_counted_flows(const HybridAutomaton& automaton, std::shared_ptr<long> counter) {
  AutomatonSpec spec = automaton.to_spec();
  for (Location& location : spec.locations) {
    location.flow = [flow = location.flow, counter](double t, ConstStateRef x, ConstStateRef d, StateRef xdot) {
      ++*counter;
      flow(t, x, d, xdot);
    };
  }
  return HybridAutomaton::from_spec(std::move(spec));
}

std::vector<double> event_times(const SimulationResult& result) {
  std::vector<double> times;
  for (const auto& e : result.events) times.push_back(e.time_s);
  return times;
}

std::string tolerance_label(double rtol) {
  char text[32];
  std::snprintf(text, sizeof text, "rtol %.0e", rtol);
  return text;
}

// `automaton` must outlive the rows (their run closures refer to it).
std::vector<Row> trady_rows(const HybridAutomaton& automaton, const SimulationOptions& base,
                            const std::vector<double>& exact) {
  auto counter = std::make_shared<long>(0);
  const HybridAutomaton counted = with_counted_flows(automaton, counter);
  std::vector<Row> rows;
  for (Integrator method : {Integrator::kBdf, Integrator::kAdams}) {
    for (double rtol : {1e-6, 1e-8, 1e-10, 1e-12}) {
      SimulationOptions options = base;
      options.integrator = method;
      options.relative_tolerance = rtol;
      Row row;
      row.method = method == Integrator::kBdf ? "trady CVODE BDF" : "trady CVODE Adams";
      row.setting = tolerance_label(rtol);
      row.example_default = method == base.integrator && rtol == base.relative_tolerance;

      *counter = 0;
      const SimulationResult result = Simulator(counted, options).run();
      row.rhs_evaluations = *counter;
      row.steps = result.statistics.steps;
      row.root_calls = result.statistics.root_evaluations;
      row.status = std::string(to_string(result.status));
      compare_with_closed_form(event_times(result), exact, row);

      row.events_in_run = result.events.size();
      row.run = [&automaton, options] { return Simulator(automaton, options).run().events.size(); };
      rows.push_back(row);
    }
  }
  return rows;
}

// ---------------------------------------------------------------------------------------------
// Fixed-step classical RK4 with sign-change event detection

template <int N>
using Vec = std::array<double, N>;

template <int N>
Vec<N> axpy(const Vec<N>& x, double a, const Vec<N>& y) {  // x + a·y
  Vec<N> out;
  for (int i = 0; i < N; ++i) out[i] = x[i] + a * y[i];
  return out;
}

// Bouncing ball: ḣ = v, v̇ = −g; guard h ≤ 0 ∧ v ≤ 0; reset h' = 0, v' = −e v.
struct BallModel {
  static constexpr int kDim = 2;
  double gravity_mps2;
  double restitution;
  void flow(int, const Vec<2>& x, Vec<2>& xdot) const {
    xdot[0] = x[1];
    xdot[1] = -gravity_mps2;
  }
  double guard(int, const Vec<2>& x) const { return -x[0]; }  // "h ≤ 0" as g ≥ 0, rising
  bool side_condition(int, const Vec<2>& x) const { return x[1] <= 0.0; }
  Vec<2> reset(int&, const Vec<2>& x) const { return {0.0, -restitution * x[1]}; }
};

// Thermostat: mode 0 "off" ẋ = −a x, mode 1 "on" ẋ = h − a x; off → on at x ≤ low, on → off at x ≥ high.
struct ThermostatModel {
  static constexpr int kDim = 1;
  double decay_rate_per_s;
  double heating_rate;
  double low_threshold;
  double high_threshold;
  void flow(int mode, const Vec<1>& x, Vec<1>& xdot) const {
    xdot[0] = (mode == 1 ? heating_rate : 0.0) - decay_rate_per_s * x[0];
  }
  double guard(int mode, const Vec<1>& x) const { return mode == 0 ? low_threshold - x[0] : x[0] - high_threshold; }
  bool side_condition(int, const Vec<1>&) const { return true; }
  Vec<1> reset(int& mode, const Vec<1>& x) const {
    mode = 1 - mode;
    return x;
  }
};

enum class Crossing {
  kSampleAfter,          // the event is reported at the first sample past the sign change
  kLinearInterpolation,  // the crossing is interpolated linearly between the two samples
};

struct Rk4Outcome {
  std::vector<double> event_times;
  long rhs_evaluations = 0;
  long steps = 0;
  long guard_calls = 0;
};

// Integrates from t = 0 until t ≥ end_time_s and at least min_events events have happened. After
// an event the integration restarts at the reported event time from the reset state.
template <typename Model>
Rk4Outcome run_rk4(const Model& model, const Vec<Model::kDim>& x0, int mode0, double dt, double end_time_s,
                   int min_events, Crossing crossing) {
  constexpr int n = Model::kDim;
  Rk4Outcome out;
  // Counters are locals, copied into `out` at the end, so the loop keeps them in registers.
  long rhs_evaluations = 0;
  long steps = 0;
  long guard_calls = 0;
  int mode = mode0;
  auto f = [&](const Vec<n>& x) {
    Vec<n> xdot;
    model.flow(mode, x, xdot);
    ++rhs_evaluations;
    return xdot;
  };
  Vec<n> x = x0;
  double t = 0.0;
  double segment_start = 0.0;  // t = segment_start + k·dt within a segment (no drift from summing dt)
  long k = 0;
  double g_old = model.guard(mode, x);
  ++guard_calls;
  const long step_cap = static_cast<long>(std::ceil(4.0 * end_time_s / dt)) + 1000;
  while ((t < end_time_s || static_cast<int>(out.event_times.size()) < min_events) && steps < step_cap) {
    const Vec<n> k1 = f(x);
    const Vec<n> k2 = f(axpy<n>(x, 0.5 * dt, k1));
    const Vec<n> k3 = f(axpy<n>(x, 0.5 * dt, k2));
    const Vec<n> k4 = f(axpy<n>(x, dt, k3));
    Vec<n> x_new;
    for (int i = 0; i < n; ++i) x_new[i] = x[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    ++steps;
    ++k;
    const double t_new = segment_start + static_cast<double>(k) * dt;
    const double g_new = model.guard(mode, x_new);
    ++guard_calls;
    if (g_old < 0.0 && g_new >= 0.0 && model.side_condition(mode, x_new)) {
      double t_event = t_new;
      Vec<n> x_event = x_new;
      if (crossing == Crossing::kLinearInterpolation) {
        const double theta = g_old / (g_old - g_new);  // in (0, 1]
        t_event = t + theta * (t_new - t);
        for (int i = 0; i < n; ++i) x_event[i] = x[i] + theta * (x_new[i] - x[i]);
      }
      out.event_times.push_back(t_event);
      x = model.reset(mode, x_event);
      t = t_event;
      segment_start = t_event;
      k = 0;
      g_old = model.guard(mode, x);
      ++guard_calls;
    } else {
      x = x_new;
      t = t_new;
      g_old = g_new;
    }
  }
  out.rhs_evaluations = rhs_evaluations;
  out.steps = steps;
  out.guard_calls = guard_calls;
  return out;
}

std::string step_label(double dt) {
  char text[32];
  std::snprintf(text, sizeof text, "dt %.0e s", dt);
  return text;
}

template <typename Model>
std::vector<Row> rk4_rows(const Model& model, const Vec<Model::kDim>& x0, int mode0, double end_time_s,
                          const std::vector<double>& exact) {
  std::vector<Row> rows;
  for (Crossing crossing : {Crossing::kSampleAfter, Crossing::kLinearInterpolation}) {
    for (double dt : {1e-1, 1e-2, 1e-3, 1e-4}) {
      const int min_events = static_cast<int>(exact.size());
      const Rk4Outcome outcome = run_rk4(model, x0, mode0, dt, end_time_s, min_events, crossing);
      Row row;
      row.method = crossing == Crossing::kSampleAfter ? "RK4 sample-after" : "RK4 linear-interp";
      row.setting = step_label(dt);
      row.rhs_evaluations = outcome.rhs_evaluations;
      row.steps = outcome.steps;
      row.root_calls = outcome.guard_calls;
      row.status = "ok";
      compare_with_closed_form(outcome.event_times, exact, row);
      row.events_in_run = outcome.event_times.size();
      row.run = [model, x0, mode0, dt, end_time_s, min_events, crossing] {
        return run_rk4(model, x0, mode0, dt, end_time_s, min_events, crossing).event_times.size();
      };
      rows.push_back(row);
    }
  }
  return rows;
}

// ---------------------------------------------------------------------------------------------
// Printing

void print_rows(const std::vector<Row>& rows, int wanted) {
  std::printf("%-19s %-11s %6s %12s %12s %10s %10s %9s %9s %9s  %s\n", "method", "setting", "events", "max|dt_ev| s",
              "max|dI| s", "us/ev med", "us/ev min", "RHS evals", "steps", "g calls", "status");
  for (const Row& r : rows) {
    std::printf("%-19s %-10s%s %3d/%-2d %12.3e %12.3e %10.2f %10.2f %9ld %9ld %9ld  %s\n", r.method.c_str(),
                r.setting.c_str(), r.example_default ? "*" : " ", r.compared, wanted, r.max_error_s,
                r.max_interval_error_s, r.us_per_event, r.us_per_event_min, r.rhs_evaluations, r.steps, r.root_calls,
                r.status.c_str());
  }
}

// For each trady row: the cheapest row of each RK4 variant whose max event-time error is at most
// trady's; when none is, the finest RK4 row for scale.
void print_ratios(const std::vector<Row>& trady, const std::vector<Row>& rk4, int wanted) {
  std::printf("\nRK4 needed for a comparable error (cheapest RK4 row with max|dt_ev| <= trady's, per variant):\n");
  for (const Row& t : trady) {
    std::printf("  %-17s %-10s err %.2e s, %.3f us/event, %ld RHS\n", t.method.c_str(), t.setting.c_str(),
                t.max_error_s, t.us_per_event, t.rhs_evaluations);
    for (std::string_view variant : {"RK4 sample-after", "RK4 linear-interp"}) {
      const Row* best = nullptr;
      const Row* finest = nullptr;
      for (const Row& r : rk4) {
        if (r.method != variant || r.compared != wanted) continue;
        finest = &r;  // rows are in decreasing dt
        if (r.max_error_s <= t.max_error_s && (best == nullptr || r.us_per_event < best->us_per_event)) best = &r;
      }
      if (best != nullptr) {
        std::printf("      %-17s %-10s reaches it: err %.2e s; time %.2fx, RHS %.2fx trady's\n", best->method.c_str(),
                    best->setting.c_str(), best->max_error_s, best->us_per_event / t.us_per_event,
                    static_cast<double>(best->rhs_evaluations) / static_cast<double>(t.rhs_evaluations));
      } else if (finest != nullptr) {
        std::printf("      %-17s not reached; finest %-10s err %.2e s = %.3gx trady's; time %.2fx, RHS %.2fx\n",
                    finest->method.c_str(), finest->setting.c_str(), finest->max_error_s,
                    finest->max_error_s / t.max_error_s, finest->us_per_event / t.us_per_event,
                    static_cast<double>(finest->rhs_evaluations) / static_cast<double>(t.rhs_evaluations));
      }
    }
  }
}

void print_header(const TimingPlan& plan, bool quick) {
  std::printf("trady bench_event_accuracy%s\n", quick ? " --quick" : "");
  std::printf("date:      %s\n", utc_date().c_str());
  std::printf("machine:   %s\n", machine_description(/*include_version=*/true).c_str());
  std::printf("cpu:       %s\n", cpu_model().c_str());
  std::printf("compiler:  %s, build type %s\n", __VERSION__, TRADY_BENCH_BUILD_TYPE);
  std::printf(
      "timing:    %d repetitions; a repetition takes one sample of every row in turn, a sample repeats the run\n"
      "           for >= %.0f ms (steady_clock); us/ev med = median sample, us/ev min = fastest sample\n",
      plan.repetitions, 1e3 * plan.min_sample_s);
  std::printf(
      "columns:   max|dt_ev| = max over the compared events of |t_event - closed form|; max|dI| = max over the\n"
      "           intervals between consecutive events (the first from t = 0) of |interval - closed form|;\n"
      "           us/ev = wall time of one run / events in the run; RHS evals = calls of the flow per run\n"
      "           (trady: counted in a wrapper, so CVODE's difference-quotient Jacobian calls are included);\n"
      "           g calls = evaluations of the guard/root vector; * = the example's own options.\n"
      "trady:     the example's options with the integrator and rtol changed, output_period_s = 0 (events only),\n"
      "           end time halfway between the last compared event and the next one.\n"
      "RK4:       classical RK4 at fixed dt, same flows re-implemented here; a crossing is a sign change of the\n"
      "           guard between consecutive samples; sample-after reports the event at the sample after the sign\n"
      "           change, linear-interp at the linear interpolation of the guard between the two samples; the\n"
      "           reset is applied there and the integration restarts at the reported event time.\n");
}

// Whether every trady run completed and produced every compared event (a sanity check on the
// setup, not on timing): the program exits with 1 otherwise.
bool trady_rows_sound(const std::vector<Row>& rows, int wanted) {
  bool sound = true;
  for (const Row& r : rows) {
    if (r.status != "completed" || r.compared != wanted) {
      std::printf("!! %s %s: status %s, %d of %d events\n", r.method.c_str(), r.setting.c_str(), r.status.c_str(),
                  r.compared, wanted);
      sound = false;
    }
  }
  return sound;
}

// One model's comparison: its title, the number of events compared, the trady and the RK4 rows.
struct Comparison {
  std::string title;
  int wanted = 0;
  std::vector<Row> trady;
  std::vector<Row> rk4;
};

int run_benchmarks(bool quick) {
  TimingPlan plan;
  if (quick) {
    plan.repetitions = 3;
    plan.min_sample_s = 0.0;
  }
  print_header(plan, quick);
  std::printf("load avg:  %s (1, 5, 15 min) before the runs\n", load_average().c_str());

  char title[256];
  std::vector<Comparison> comparisons;

  constexpr int kBounces = 10;
  const examples::BouncingBallParameters ball;
  const HybridAutomaton ball_automaton = examples::make_bouncing_ball(ball);
  {
    const auto exact = examples::bouncing_ball_bounce_times(ball, kBounces + 1);
    const std::vector<double> compared(exact.begin(), exact.begin() + kBounces);
    SimulationOptions base = examples::bouncing_ball_options(ball);
    base.output_period_s = 0.0;
    base.end_time_s = 0.5 * (exact[kBounces - 1] + exact[kBounces]);
    std::snprintf(title, sizeof title,
                  "bouncing ball: h0 = %g m, g = %g m/s^2, e = %g; first %d bounces (t_%d* = %.6f s), end %.6f s",
                  ball.initial_height_m, ball.gravity_mps2, ball.restitution, kBounces, kBounces, exact[kBounces - 1],
                  base.end_time_s);
    const BallModel model{ball.gravity_mps2, ball.restitution};
    comparisons.push_back({title, kBounces, trady_rows(ball_automaton, base, compared),
                           rk4_rows(model, Vec<2>{ball.initial_height_m, 0.0}, 0, base.end_time_s, compared)});
  }

  constexpr int kSwitches = 20;
  const examples::ThermostatParameters thermostat;
  const HybridAutomaton thermostat_automaton = examples::make_thermostat(thermostat);
  {
    const auto exact = examples::thermostat_switch_times(thermostat, kSwitches + 1);
    const std::vector<double> compared(exact.begin(), exact.begin() + kSwitches);
    SimulationOptions base = examples::thermostat_options(thermostat);
    base.output_period_s = 0.0;
    base.end_time_s = 0.5 * (exact[kSwitches - 1] + exact[kSwitches]);
    std::snprintf(title, sizeof title,
                  "thermostat: x0 = %g, low %g, high %g, a = %g 1/s, h = %g; first %d switches (t_%d* = %.6f s), "
                  "end %.6f s",
                  thermostat.initial_temperature, thermostat.low_threshold, thermostat.high_threshold,
                  thermostat.decay_rate_per_s, thermostat.heating_rate, kSwitches, kSwitches, exact[kSwitches - 1],
                  base.end_time_s);
    const ThermostatModel model{thermostat.decay_rate_per_s, thermostat.heating_rate, thermostat.low_threshold,
                                thermostat.high_threshold};
    comparisons.push_back({title, kSwitches, trady_rows(thermostat_automaton, base, compared),
                           rk4_rows(model, Vec<1>{thermostat.initial_temperature}, 0, base.end_time_s, compared)});
  }

  std::vector<Row*> timed;
  for (Comparison& c : comparisons) {
    for (Row& r : c.trady) timed.push_back(&r);
    for (Row& r : c.rk4) timed.push_back(&r);
  }
  time_rows(timed, plan);
  std::printf("load avg:  %s (1, 5, 15 min) after the runs\n", load_average().c_str());

  bool sound = true;
  for (const Comparison& c : comparisons) {
    std::printf("\n== %s\n", c.title.c_str());
    std::vector<Row> all = c.trady;
    all.insert(all.end(), c.rk4.begin(), c.rk4.end());
    print_rows(all, c.wanted);
    print_ratios(c.trady, c.rk4, c.wanted);
    sound = trady_rows_sound(c.trady, c.wanted) && sound;
  }
  return sound ? 0 : 1;
}

}  // namespace
}  // namespace trady::bench

int main(int argc, char** argv) {
  bool quick = false;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg == "--quick") {
      quick = true;
    } else {
      std::fprintf(stderr, "bench_event_accuracy: unknown argument '%s'; usage: bench_event_accuracy [--quick]\n",
                   argv[i]);
      return 2;
    }
  }
  try {
    return trady::bench::run_benchmarks(quick);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_event_accuracy: %s\n", e.what());
    return 1;
  }
}
