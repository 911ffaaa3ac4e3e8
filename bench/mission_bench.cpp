// Real-time factor of the TRADY mission (the default scenario, one core) and where the time goes:
// right-hand sides, root functions (guard conjuncts), the controller tick, and the rest (CVODE
// itself, resets, trace output). Each automaton function is wrapped with a timer, so the shares are
// measured, not estimated; the wrapping costs about two clock reads per call, reported separately.
//
//   bench_mission [--end S] [--repeat N] [--sampled] [--method NAME] [--rtol R] [--atol A]

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>

#include "bench_support.hpp"
#include "trady/automata/simulator.hpp"
#include "trady/robot/mission.hpp"

#ifndef TRADY_BENCH_BUILD_TYPE
#define TRADY_BENCH_BUILD_TYPE "unknown"
#endif

namespace {

using Clock = std::chrono::steady_clock;

struct Account {
  double seconds = 0.0;
  long calls = 0;
};

struct Accounts {
  Account flow, roots, control;
};

class Timer {
 public:
  explicit Timer(Account& account) : account_(account), start_(Clock::now()) {}
  ~Timer() {
    account_.seconds += std::chrono::duration<double>(Clock::now() - start_).count();
    ++account_.calls;
  }
  Timer(const Timer&) = delete;
  Timer& operator=(const Timer&) = delete;

 private:
  Account& account_;
  Clock::time_point start_;
};

// The mission with every flow, guard conjunct, invariant conjunct and time event timed.
trady::HybridAutomaton instrumented(const trady::MissionConfig& config, const std::shared_ptr<Accounts>& a) {
  trady::AutomatonSpec spec = trady::mission_spec(config);
  for (trady::Location& l : spec.locations) {
    l.flow = [f = l.flow, a](double t, trady::ConstStateRef x, trady::ConstStateRef d, trady::StateRef xdot) {
      Timer timer(a->flow);
      f(t, x, d, xdot);
    };
  }
  auto wrap = [&a](const trady::Predicate& p) {
    trady::Predicate q;
    for (const trady::Conjunct& c : p.conjuncts()) {
      q.require(
          c.name,
          [g = c.function, a](double t, trady::ConstStateRef x, trady::ConstStateRef d) {
            Timer timer(a->roots);
            return g(t, x, d);
          },
          c.direction);
    }
    return p.arity() ? q.with_arity(*p.arity()) : q;
  };
  for (trady::EdgeSpec& e : spec.edges) e.edge.guard = wrap(e.edge.guard);
  for (trady::TimeEvent& te : spec.time_events) {
    te.action = [f = te.action, a](trady::Tick& tick) {
      Timer timer(a->control);
      f(tick);
    };
  }
  return trady::HybridAutomaton::from_spec(std::move(spec));
}

double clock_read_cost_s() {
  Account sink;
  const int n = 1'000'000;
  const auto start = Clock::now();
  for (int i = 0; i < n; ++i) Timer timer(sink);
  return std::chrono::duration<double>(Clock::now() - start).count() / n;
}

}  // namespace

int main(int argc, char** argv) {
  double end_s = 0.0;
  int repeat = 3;
  bool sampled = false;
  std::string method;
  double rtol = 0.0;
  double atol = 0.0;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--end") == 0 && i + 1 < argc) {
      end_s = std::atof(argv[++i]);
    } else if (std::strcmp(argv[i], "--repeat") == 0 && i + 1 < argc) {
      repeat = std::atoi(argv[++i]);
    } else if (std::strcmp(argv[i], "--sampled") == 0) {
      sampled = true;
    } else if (std::strcmp(argv[i], "--method") == 0 && i + 1 < argc) {
      method = argv[++i];
    } else if (std::strcmp(argv[i], "--rtol") == 0 && i + 1 < argc) {
      rtol = std::atof(argv[++i]);
    } else if (std::strcmp(argv[i], "--atol") == 0 && i + 1 < argc) {
      atol = std::atof(argv[++i]);
    } else {
      std::fprintf(stderr,
                   "usage: bench_mission [--end S] [--repeat N] [--sampled] [--method NAME] [--rtol R] [--atol A]\n");
      return 2;
    }
  }
  trady::MissionConfig config = trady::MissionConfig::paper_default();
  if (end_s > 0.0) config.end_time_s = end_s;
  if (sampled) config.semantics = trady::GuardSemantics::kSampled;
  if (!method.empty()) {
    const auto integrator = trady::parse_integrator(method);
    if (!integrator) {
      std::fprintf(stderr, "bench_mission: unknown --method '%s'; one of %s\n", method.c_str(),
                   trady::integrator_names().c_str());
      return 2;
    }
    config.integrator = *integrator;
  }
  if (rtol > 0.0) config.relative_tolerance = rtol;
  if (atol > 0.0) config.absolute_tolerance = atol;

  std::printf("bench_mission: the default TRADY mission, %s semantics, %s (%s build)\n",
              std::string(trady::to_string(config.semantics)).c_str(),
              std::string(trady::to_string(config.integrator)).c_str(), TRADY_BENCH_BUILD_TYPE);
  std::printf("%s\n\n", trady::bench::machine_description().c_str());

  // Plain runs: the real-time factor.
  double best_wall = 1e300;
  double simulated = 0.0;
  for (int r = 0; r < repeat; ++r) {
    const trady::MissionRun run = trady::run_mission(config);
    best_wall = std::min(best_wall, run.wall_time_s);
    simulated = run.result.final_time_s;
    if (r == 0) {
      std::printf(
          "run: status %s, final location %s, %.3f simulated s, %ld steps, %ld rhs, %ld root evaluations, "
          "%ld ticks, %ld jumps\n",
          std::string(trady::to_string(run.result.status)).c_str(),
          run.automaton->location(run.result.final_location).name.c_str(), simulated, run.result.statistics.steps,
          run.result.statistics.rhs_evaluations, run.result.statistics.root_evaluations,
          run.result.statistics.time_events, run.result.statistics.jumps);
    }
  }
  std::printf("real-time factor: %.1f simulated s per wall s (best of %d: %.3f s wall for %.3f s)\n\n",
              simulated / best_wall, repeat, best_wall, simulated);

  // Instrumented run: shares.
  auto accounts = std::make_shared<Accounts>();
  const trady::HybridAutomaton h = instrumented(config, accounts);
  trady::ExecutionContext context = trady::ExecutionContext::initial(h, config.seed);
  const auto start = Clock::now();
  const trady::SimulationResult result = trady::Simulator(h, trady::mission_simulation_options(config))
                                             .run(context, trady::mission_input_timeline(config));
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  const double overhead = clock_read_cost_s();
  auto net = [overhead](const Account& a) {
    return std::max(0.0, a.seconds - overhead * static_cast<double>(a.calls));
  };
  const double flow = net(accounts->flow);
  const double roots = net(accounts->roots);
  const double control = net(accounts->control);
  const double timers =
      overhead * static_cast<double>(accounts->flow.calls + accounts->roots.calls + accounts->control.calls);
  const double rest = std::max(0.0, wall - flow - roots - control - timers);
  std::printf("instrumented run: %.3f s wall (status %s)\n", wall,
              std::string(trady::to_string(result.status)).c_str());
  std::printf("  %-28s %10s %12s %8s\n", "part", "calls", "s", "share");
  auto line = [wall](const char* name, long calls, double s) {
    std::printf("  %-28s %10ld %12.4f %7.1f%%\n", name, calls, s, 100.0 * s / wall);
  };
  line("right-hand sides", accounts->flow.calls, flow);
  line("root functions (conjuncts)", accounts->roots.calls, roots);
  line("controller ticks", accounts->control.calls, control);
  line("timer overhead", accounts->flow.calls + accounts->roots.calls + accounts->control.calls, timers);
  line("CVODE, resets, trace, rest", 0, rest);
  std::printf("  per call: rhs %.2f us, conjunct %.3f us, tick %.2f us\n",
              1e6 * flow / static_cast<double>(std::max(1L, accounts->flow.calls)),
              1e6 * roots / static_cast<double>(std::max(1L, accounts->roots.calls)),
              1e6 * control / static_cast<double>(std::max(1L, accounts->control.calls)));
  return result.status == trady::RunStatus::kCompleted ? 0 : 1;
}
