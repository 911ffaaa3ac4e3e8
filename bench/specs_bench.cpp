// Cost of Signal Temporal Logic monitoring (trady::specs) on a trace of the default TRADY mission,
// against the cost of the simulation that produced it. The mission (MissionConfig::paper_default(),
// run_mission as in bench_mission) runs to --end seconds (60) with a trace sample every --period
// seconds (0.005 s) and stays in its terminal location until the end time (terminal_dwell_s is set
// to the end time), so that the trace has more than 10 000 samples. On that one run record:
//   (a) evaluate() of every spec (offline, whole run; it builds run_samples() itself),
//   (b) one OnlineMonitor per past-time spec, fed every sample of run_samples(),
//   (c) run_samples() alone,
// each repeated --monitor-repeat times (median and fastest). A past-time spec P is evaluated offline
// as G(P) (P at every sample, not only at the first), and the online monitor's values are checked
// against robustness_signal(P) at every sample and their minimum against evaluate(G(P)).
//
//   bench_specs [--end S] [--period S] [--repeat N] [--monitor-repeat M] [--spec TEXT]... [--only] [--list]
//     --spec  one more spec (repeatable; a past-time one is also monitored online), timed with the others
//     --only  only the --spec specs, not the built-in list
//     --list  print known_signals() and the location and edge names of the mission automaton, then stop

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <iterator>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench_support.hpp"
#include "trady/robot/mission.hpp"
#include "trady/specs/spec.hpp"

#ifndef TRADY_BENCH_BUILD_TYPE
#define TRADY_BENCH_BUILD_TYPE "unknown"
#endif

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

struct Stats {
  double median = 0.0;
  double fastest = 0.0;
};

Stats stats(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return {v[v.size() / 2], v.front()};
}

// The specs, written against the mission's names (mission.hpp: the separate, docked and discrete
// layouts; the locations; the edge labels). A signal of the other layout is absent in a location,
// so an atom on it is false there (robustness −∞): bounds that hold in both layouts are written as
// "separate form | docked form".
struct SpecText {
  const char* what;
  const char* text;
};

const SpecText kFutureSpecs[] = {
    {"altitude floor (0.3 m), both layouts",
     "G(min(female.position_m.z, male.position_m.z) > 0.3 | pair.position_m.z > 0.3)"},
    {"altitude ceiling (2.5 m), both layouts",
     "G(max(female.position_m.z, male.position_m.z) < 2.5 | pair.position_m.z < 2.5)"},
    {"vertical speed of every body below 0.5 m/s",
     "G(max(abs(female.velocity_mps.z), abs(male.velocity_mps.z)) < 0.5 | abs(pair.velocity_mps.z) < 0.5)"},
    {"docking: the male's vertical speed", "G(in(docking) -> abs(male.velocity_mps.z) <= 0.3)"},
    {"assembled: horizontal speed of the pair",
     "G(in(assembled) -> sqrt(pair.velocity_mps.x * pair.velocity_mps.x + pair.velocity_mps.y * "
     "pair.velocity_mps.y) < 0.2)"},
    {"separation: the units stay 0.35 m apart",
     "G(in(separation) -> sqrt((male.position_m.x - female.position_m.x) * (male.position_m.x - female.position_m.x) "
     "+ (male.position_m.y - female.position_m.y) * (male.position_m.y - female.position_m.y) + (male.position_m.z - "
     "female.position_m.z) * (male.position_m.z - female.position_m.z)) > 0.35)"},
    {"at capture the mechanism is engaged", "G(event(captured) -> magnet_engaged > 0.5 & pegs_engaged > 0.5)"},
    {"dockable is followed by a capture within 5 s", "G(event(dockable) -> F[0, 5] event(captured))"},
    {"on entering approach, approach until docking within 15 s",
     "G(event(aligned) & in(approach) -> (in(approach) U[0, 15] in(docking)))"},
    {"desired thrust above 6 N comes back below 5 N within 5 s",
     "G(max(desired_thrust_n[0], desired_thrust_n[4]) > 6 -> F[0, 5] max(desired_thrust_n[0], desired_thrust_n[4]) "
     "< 5)"},
    {"complete within 40 s", "F[0, 40] in(complete)"},
    {"released between 15 s and 35 s", "F[15, 35] event(released)"},
    {"the assembly clock stays below 60 s until complete (within 40 s)",
     "(assembly_clock_s < 60) U[0, 40] in(complete)"},
    {"complete: both units hold their altitude",
     "G(in(complete) -> abs(female.velocity_mps.z) < 0.1 & abs(male.velocity_mps.z) < 0.1)"},
    {"the first 2.9 s are separated flight", "G[0, 2.9] in(separated)"},
};

// Past-time specs: monitored online as written, evaluated offline as G(...).
const SpecText kPastSpecs[] = {
    {"assembled: the pair was level in z for the last 2 s", "in(assembled) -> H[0, 2] abs(pair.velocity_mps.z) < 0.2"},
    {"a capture happens at most 5 s after dockable", "event(captured) -> O[0, 5] event(dockable)"},
    {"docking: no lost_dock since dockable", "in(docking) -> (!event(lost_dock) S event(dockable))"},
    {"to_assembled: the pair stayed above 0.5 m since the capture (within 5 s)",
     "in(to_assembled) -> (pair.position_m.z > 0.5) S[0, 5] event(captured)"},
    {"rotor 0's command stayed below 6.9 N over the last 0.5 s", "H[0, 0.5] rotor_command_n[0] < 6.9"},
    {"some gust below 5 N within the last second",
     "O[0, 1] max(abs(female.gust_force_n.x), abs(male.gust_force_n.x)) < 5"},
};

struct BoundSpec {
  std::string what;
  trady::specs::Spec offline;        ///< evaluated with evaluate()
  const trady::specs::Spec* online;  ///< the past-time form for an OnlineMonitor, or null
};

void usage() {
  std::fprintf(stderr,
               "usage: bench_specs [--end S] [--period S] [--repeat N] [--monitor-repeat M] [--spec TEXT]... "
               "[--only] [--list]\n");
}

}  // namespace

int main(int argc, char** argv) {
  using namespace trady;
  double end_s = 60.0;
  double period_s = 0.005;
  int repeat = 3;
  int monitor_repeat = 21;
  bool list = false;
  bool only = false;
  std::vector<std::string> extra;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--end") == 0 && i + 1 < argc) {
      end_s = std::atof(argv[++i]);
    } else if (std::strcmp(argv[i], "--period") == 0 && i + 1 < argc) {
      period_s = std::atof(argv[++i]);
    } else if (std::strcmp(argv[i], "--repeat") == 0 && i + 1 < argc) {
      repeat = std::atoi(argv[++i]);
    } else if (std::strcmp(argv[i], "--monitor-repeat") == 0 && i + 1 < argc) {
      monitor_repeat = std::atoi(argv[++i]);
    } else if (std::strcmp(argv[i], "--spec") == 0 && i + 1 < argc) {
      extra.emplace_back(argv[++i]);
    } else if (std::strcmp(argv[i], "--only") == 0) {
      only = true;
    } else if (std::strcmp(argv[i], "--list") == 0) {
      list = true;
    } else {
      usage();
      return 2;
    }
  }
  if (end_s <= 0.0 || period_s <= 0.0 || repeat < 1 || monitor_repeat < 1) {
    usage();
    return 2;
  }

  MissionConfig config = MissionConfig::paper_default();
  config.end_time_s = end_s;
  config.output_period_s = period_s;
  config.terminal_dwell_s = end_s;  // keep simulating in complete (or abort) up to the end time

  if (list) {
    const HybridAutomaton h = make_mission(config);
    std::printf("signals (known_signals):\n");
    for (const std::string& s : specs::known_signals(h)) std::printf("  %s\n", s.c_str());
    std::printf("locations:\n");
    for (LocationId l = 0; l < h.location_count(); ++l) std::printf("  %s\n", h.location(l).name.c_str());
    std::set<std::string> labels;
    for (EdgeId e = 0; e < h.edge_count(); ++e) labels.insert(h.edge(e).label);
    std::printf("edge labels:\n");
    for (const std::string& l : labels) std::printf("  %s\n", l.c_str());
    return 0;
  }

  std::printf("trady bench_specs: STL monitoring on the default TRADY mission (%s build)\n", TRADY_BENCH_BUILD_TYPE);
  std::printf("date:      %s\nmachine:   %s\ncpu:       %s\nload avg:  %s (1, 5, 15 min) before the runs\n",
              bench::utc_date().c_str(), bench::machine_description().c_str(), bench::cpu_model().c_str(),
              bench::load_average().c_str());
  std::printf("mission:   paper_default, %s semantics, %s, end %.3g s, trace period %.3g s, terminal dwell %.3g s\n\n",
              std::string(to_string(config.semantics)).c_str(), std::string(to_string(config.integrator)).c_str(),
              config.end_time_s, config.output_period_s, config.terminal_dwell_s);

  // The simulation, timed (run_mission's own wall time: the Simulator run, not building the automaton).
  std::vector<double> sim_wall;
  MissionRun run;
  for (int r = 0; r < repeat; ++r) {
    run = run_mission(config);
    sim_wall.push_back(run.wall_time_s);
  }
  const SimulationResult& result = run.result;
  const HybridAutomaton& automaton = *run.automaton;
  const Stats sim = stats(sim_wall);
  const double t0 = result.trace.empty() ? 0.0 : result.trace.front().time_s;
  const double covered_s = result.final_time_s - t0;
  std::printf("run: status %s, final location %s, trace %zu samples, %zu jumps, %.3f simulated s (%.3f to %.3f)\n",
              std::string(to_string(result.status)).c_str(), automaton.location(result.final_location).name.c_str(),
              result.trace.size(), result.events.size(), covered_s, t0, result.final_time_s);
  std::printf("jumps:");
  for (const EventRecord& e : result.events) {
    std::printf(" %s@%.3f", automaton.edge(e.edge).label.c_str(), e.time_s);
  }
  std::printf("\nsimulation wall time: median %.4f s, fastest %.4f s (of %d runs); real-time factor %.1f\n\n",
              sim.median, sim.fastest, repeat, covered_s / sim.median);

  // Bind every spec (any failure aborts with the library's message).
  std::vector<specs::Spec> past;
  past.reserve(std::size(kPastSpecs) + extra.size());  // `all` points into it
  std::vector<std::string> past_what;
  std::vector<BoundSpec> all;
  try {
    for (const SpecText& s : kFutureSpecs) {
      if (!only) all.push_back({s.what, specs::Spec::parse(s.text, automaton), nullptr});
    }
    for (const SpecText& s : kPastSpecs) {
      if (only) continue;
      past.push_back(specs::Spec::parse(s.text, automaton));
      past_what.emplace_back(s.what);
      if (!past.back().past_time()) throw std::logic_error(std::string("not past-time: ") + s.text);
    }
    for (const std::string& text : extra) {
      specs::Spec spec = specs::Spec::parse(text, automaton);
      if (spec.past_time()) {
        past.push_back(std::move(spec));
        past_what.emplace_back("(--spec)");
      } else {
        all.push_back({"(--spec)", std::move(spec), nullptr});
      }
    }
    for (std::size_t k = 0; k < past.size(); ++k) {
      all.push_back({past_what[k], specs::Spec::parse("G(" + past[k].text() + ")", automaton), &past[k]});
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_specs: a spec does not bind on the mission:\n%s\n", e.what());
    return 1;
  }

  if (all.empty()) {
    std::fprintf(stderr, "bench_specs: no specs (--only needs at least one --spec)\n");
    return 2;
  }

  // One untimed pass: every spec evaluates, and the online monitors agree with the offline signal.
  const std::vector<specs::SpecSample> samples = specs::run_samples(result);
  const std::size_t n = samples.size();
  std::vector<specs::SpecEvaluation> verdicts;
  std::vector<double> online_min(all.size(), specs::kUnbounded);
  std::vector<std::size_t> mismatches(all.size(), 0);
  try {
    for (std::size_t k = 0; k < all.size(); ++k) {
      verdicts.push_back(specs::evaluate(all[k].offline, result));
      if (all[k].online == nullptr) continue;
      const std::vector<double> offline = specs::robustness_signal(*all[k].online, samples);
      specs::OnlineMonitor monitor(*all[k].online);
      for (std::size_t i = 0; i < n; ++i) {
        const double v = monitor.update(samples[i]);
        online_min[k] = std::min(online_min[k], v);
        if (!(v == offline[i])) ++mismatches[k];
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_specs: evaluation failed: %s\n", e.what());
    return 1;
  }

  std::printf(
      "%zu specs (%zu past-time, monitored online and evaluated offline as G(...)); %zu samples from "
      "run_samples()\n",
      all.size(), past.size(), n);
  std::printf("  %-3s %-12s %-9s %-10s %s\n", "#", "robustness", "verdict", "witness s", "spec");
  for (std::size_t k = 0; k < all.size(); ++k) {
    std::printf("  %-3zu %-12.5g %-9s %-10.3f %s\n", k + 1, verdicts[k].robustness,
                verdicts[k].satisfied ? "holds" : "VIOLATED", verdicts[k].witness_time_s,
                all[k].offline.text().c_str());
    std::printf("      %s", all[k].what.c_str());
    if (all[k].online != nullptr) {
      const bool same = online_min[k] == verdicts[k].robustness;
      if (!same) ++mismatches[k];
      std::printf("; online: min %.5g over %zu samples (%s evaluate), %zu differ from robustness_signal", online_min[k],
                  n, same ? "=" : "DIFFERS FROM", mismatches[k] - (same ? 0 : 1));
    }
    std::printf("\n");
  }
  std::printf("\n");

  // Timing. Each repetition times every part once; medians over the repetitions.
  std::vector<double> t_eval, t_online, t_samples;
  std::vector<std::vector<double>> t_eval_spec(all.size()), t_signal_spec(all.size()), t_online_spec(all.size());
  std::vector<specs::OnlineMonitor> monitors;
  for (const BoundSpec& b : all) {
    if (b.online != nullptr) monitors.emplace_back(*b.online);
  }
  double sink = 0.0;
  for (int r = 0; r < monitor_repeat; ++r) {
    auto start = Clock::now();
    const std::vector<specs::SpecSample> s = specs::run_samples(result);
    t_samples.push_back(seconds_since(start));
    sink += static_cast<double>(s.size());

    double total = 0.0;
    for (std::size_t k = 0; k < all.size(); ++k) {
      start = Clock::now();
      sink += specs::evaluate(all[k].offline, result).robustness;
      const double dt = seconds_since(start);
      t_eval_spec[k].push_back(dt);
      total += dt;
    }
    t_eval.push_back(total);

    for (std::size_t k = 0; k < all.size(); ++k) {
      start = Clock::now();
      sink += specs::robustness_signal(all[k].offline, samples).front();
      t_signal_spec[k].push_back(seconds_since(start));
    }

    total = 0.0;
    std::size_t m = 0;
    for (std::size_t k = 0; k < all.size(); ++k) {
      if (all[k].online == nullptr) continue;
      specs::OnlineMonitor& monitor = monitors[m++];
      monitor.reset();
      start = Clock::now();
      double worst = specs::kUnbounded;
      for (const specs::SpecSample& sample : samples) worst = std::min(worst, monitor.update(sample));
      const double dt = seconds_since(start);
      sink += worst;
      t_online_spec[k].push_back(dt);
      total += dt;
    }
    t_online.push_back(total);
  }

  const Stats eval = stats(t_eval);
  const Stats online = stats(t_online);
  const Stats rs = stats(t_samples);
  const double ns_eval = 1e9 * eval.median / static_cast<double>(n * all.size());
  const double ns_online = past.empty() ? 0.0 : 1e9 * online.median / static_cast<double>(n * past.size());
  std::printf("timing: median (fastest) of %d repetitions; simulation: median of %d runs\n", monitor_repeat, repeat);
  std::printf("  %-46s %12s %12s %10s %12s\n", "part", "median ms", "fastest ms", "ns/sample", "of sim");
  std::printf("  %-46s %12.3f %12.3f %10s %11.1f%%\n", "simulation (run_mission)", 1e3 * sim.median, 1e3 * sim.fastest,
              "", 100.0);
  const auto row = [&](const char* name, const Stats& s, double per_sample) {
    std::printf("  %-46s %12.3f %12.3f %10.2f %11.3f%%\n", name, 1e3 * s.median, 1e3 * s.fastest, per_sample,
                100.0 * s.median / sim.median);
  };
  char label[96];
  std::snprintf(label, sizeof label, "(a) evaluate(), all %zu specs", all.size());
  row(label, eval, ns_eval);
  std::snprintf(label, sizeof label, "(b) OnlineMonitor::update, %zu past-time specs", past.size());
  row(label, online, ns_online);
  row("(c) run_samples()", rs, 1e9 * rs.median / static_cast<double>(n));
  std::printf("  ns/sample: per sample and per spec for (a) and (b); per sample for (c)\n\n");

  std::printf("per spec: evaluate() (includes its own run_samples()), robustness_signal() on given samples, online\n");
  std::printf("  %-3s %14s %14s %14s  %s\n", "#", "evaluate ns/s", "signal ns/s", "online ns/s", "spec");
  for (std::size_t k = 0; k < all.size(); ++k) {
    const double per = 1e9 / static_cast<double>(n);
    char on[32] = "-";
    if (all[k].online != nullptr) std::snprintf(on, sizeof on, "%.1f", per * stats(t_online_spec[k]).median);
    std::printf("  %-3zu %14.1f %14.1f %14s  %s\n", k + 1, per * stats(t_eval_spec[k]).median,
                per * stats(t_signal_spec[k]).median, on, all[k].offline.text().c_str());
  }
  std::printf("\nload avg:  %s (1, 5, 15 min) after the runs\n", bench::load_average().c_str());
  if (sink == 12345.678) std::printf("%g\n", sink);  // keeps the timed calls
  std::size_t bad = 0;
  for (std::size_t m : mismatches) bad += m;
  return bad == 0 ? 0 : 1;
}
