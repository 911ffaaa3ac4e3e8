// The program of docs/user-guide.md: a water tank with a fill/drain valve, built with
// AutomatonBuilder, simulated with Simulator, its events read and checked against the closed form,
// its result files written and its discrete structure analysed.
//
// Usage: user_guide_tank [output-directory]   (default: tank_out)

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "trady/automata/builder.hpp"
#include "trady/automata/graph_analysis.hpp"
#include "trady/automata/simulator.hpp"
#include "trady/automata/trace_io.hpp"

namespace {

// --- Step 1: the parameters, with their units -------------------------------------------------
struct TankParameters {
  double area_m2 = 1.5;                  // cross-section A of the tank
  double inflow_m3ps = 0.03;             // q through the open fill valve
  double drain_coefficient_m2ps = 0.01;  // the drain lets out c·h [m³/s]
  double low_level_m = 1.0;              // the valve opens when the level falls to this
  double high_level_m = 2.0;             // the valve closes when the level rises to this
  double rim_level_m = 2.5;              // above this the tank overflows
  double initial_level_m = 0.5;
};

// --- Step 2: the automaton ---------------------------------------------------------------------
// State (level h [m], drained volume V [m³]) in every location.
//   filling:  A ḣ = q − c h,  V̇ = c h   (valve open)
//   draining: A ḣ = −c h,     V̇ = c h   (valve closed)
//   overflow: the level stays at the rim (terminal: the run goes on, nothing leaves it)
trady::HybridAutomaton make_tank(const TankParameters& p) {
  using trady::ConstStateRef;
  using trady::Predicate;
  using trady::StateRef;
  using trady::StateVector;

  trady::AutomatonBuilder b("water_tank");
  b.location("filling")
      .states({"level_m", "drained_m3"})
      .flow([p](double, ConstStateRef x, StateRef xdot) {
        xdot[0] = (p.inflow_m3ps - p.drain_coefficient_m2ps * x[0]) / p.area_m2;
        xdot[1] = p.drain_coefficient_m2ps * x[0];
      })
      .invariant(Predicate::component_at_most("level ≤ high", 0, p.high_level_m))
      .on_entry("valve_open");
  b.location("draining")
      .states({"level_m", "drained_m3"})
      .flow([p](double, ConstStateRef x, StateRef xdot) {
        xdot[0] = -p.drain_coefficient_m2ps * x[0] / p.area_m2;
        xdot[1] = p.drain_coefficient_m2ps * x[0];
      })
      .invariant(Predicate::component_at_least("level ≥ low", 0, p.low_level_m))
      .on_entry("valve_closed");
  b.location("overflow")
      .states({"level_m", "drained_m3"})
      .flow([](double, ConstStateRef, StateRef xdot) { xdot.setZero(); })
      .terminal();

  // Edges: source → target, label, guard, optional reset, priority, actions.
  b.edge("filling", "draining").on("close").when(Predicate::component_at_least("level ≥ high", 0, p.high_level_m));
  b.edge("draining", "filling")
      .on("open")
      .when(Predicate::component_at_most("level ≤ low", 0, p.low_level_m))
      .reset([](double, ConstStateRef x, StateRef discrete) -> StateVector {
        discrete[0] += 1.0;  // count the valve cycles in a discrete variable
        return x;            // the continuous state is unchanged
      });
  // A safety edge: it can only fire if high_level_m were set above the rim.
  b.edge("filling", "overflow")
      .on("spill")
      .when(Predicate::component_at_least("level ≥ rim", 0, p.rim_level_m))
      .priority(1)
      .action("alarm");

  // The actions the automaton may emit (a deployment binds each to a device command).
  b.action("valve_open", "open the inlet valve").action("valve_closed", "close the inlet valve");
  b.action("alarm", "raise the overflow alarm");

  // Discrete variables: the valve-cycle counter and the last level the sensor sampled.
  b.discrete({"valve_cycles", "sampled_level_m"}, StateVector::Zero(2));
  // A time event: the level sensor is read every 30 s (hit exactly with CVODE's stop time).
  b.every("level_sensor", 30.0, [](double, trady::LocationId, StateRef x, StateRef discrete) { discrete[1] = x[0]; });

  b.initial("filling", (StateVector(2) << p.initial_level_m, 0.0).finished());
  return b.build();  // validates; throws trady::InvalidAutomaton listing every problem
}

// --- Step 4: the closed form the simulation is checked against --------------------------------
// h(t) relaxes exponentially with time constant τ = A/c towards q/c (filling) or 0 (draining).
std::vector<double> closed_form_switch_times(const TankParameters& p, int count) {
  const double tau_s = p.area_m2 / p.drain_coefficient_m2ps;
  const double full_m = p.inflow_m3ps / p.drain_coefficient_m2ps;
  const double fill_s = tau_s * std::log((full_m - p.low_level_m) / (full_m - p.high_level_m));
  const double drain_s = tau_s * std::log(p.high_level_m / p.low_level_m);
  std::vector<double> times;
  double t = tau_s * std::log((full_m - p.initial_level_m) / (full_m - p.high_level_m));
  for (int k = 0; k < count; ++k) {
    times.push_back(t);
    t += (k % 2 == 0) ? drain_s : fill_s;
  }
  return times;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string out_dir = argc > 1 ? argv[1] : "tank_out";
  const TankParameters parameters;
  const trady::HybridAutomaton tank = make_tank(parameters);
  std::printf("automaton '%s': %zu locations, %zu edges\n", tank.name().c_str(), tank.location_count(),
              tank.edge_count());

  // --- Step 3: simulate -----------------------------------------------------------------------
  trady::SimulationOptions options;
  options.end_time_s = 600.0;
  options.relative_tolerance = 1e-10;
  options.absolute_tolerance = 1e-12;
  options.output_period_s = 1.0;
  const trady::Simulator simulator(tank, options);
  const trady::SimulationResult result = simulator.run();
  std::printf("status %s at t = %.1f s in '%s'; %ld jumps, %ld time events, %ld RHS evaluations\n",
              std::string(trady::to_string(result.status)).c_str(), result.final_time_s,
              tank.location(result.final_location).name.c_str(), result.statistics.jumps, result.statistics.time_events,
              result.statistics.rhs_evaluations);
  std::printf("valve cycles %.0f, last sampled level %.4f m, drained %.4f m^3\n", result.final_discrete[0],
              result.final_discrete[1], result.final_state[1]);

  // --- Step 4: read the events and compare them with the closed form --------------------------
  const auto exact = closed_form_switch_times(parameters, static_cast<int>(result.events.size()));
  std::printf("%-6s %-20s %14s %14s %10s  %s\n", "label", "from -> to", "t [s]", "closed form", "error [s]", "actions");
  for (std::size_t k = 0; k < result.events.size(); ++k) {
    const trady::EventRecord& e = result.events[k];
    std::string actions;
    for (const auto& a : e.actions) actions += (actions.empty() ? "" : ",") + a;
    const std::string route = tank.location(e.from).name + " -> " + tank.location(e.to).name;
    std::printf("%-6s %-20s %14.9f %14.9f %10.1e  %s\n", e.label.c_str(), route.c_str(), e.time_s, exact[k],
                e.time_s - exact[k], actions.c_str());
  }

  // The same automaton with sampled guards (checked every 1 s, as a controller on hardware would).
  trady::SimulationOptions sampled = options;
  sampled.guard_semantics = trady::GuardSemantics::kSampled;
  sampled.sample_period_s = 1.0;
  const trady::SimulationResult sampled_result = trady::Simulator(tank, sampled).run();
  std::printf("sampled guards (1 s): %zu jumps, first at t = %.3f s (continuous: %.3f s)\n",
              sampled_result.events.size(), sampled_result.events.front().time_s, result.events.front().time_s);

  // A misconfigured tank whose valve would close above the rim: the safety edge fires instead.
  TankParameters misconfigured = parameters;
  misconfigured.high_level_m = 2.8;
  const trady::HybridAutomaton bad_tank = make_tank(misconfigured);
  const trady::SimulationResult spilled = trady::Simulator(bad_tank, options).run();
  const trady::EventRecord& spill = spilled.events.front();
  // Closed form: filling from h0 reaches the rim after τ ln((q/c − h0) / (q/c − rim)).
  const double tau_s = misconfigured.area_m2 / misconfigured.drain_coefficient_m2ps;
  const double full_m = misconfigured.inflow_m3ps / misconfigured.drain_coefficient_m2ps;
  const double spill_s =
      tau_s * std::log((full_m - misconfigured.initial_level_m) / (full_m - misconfigured.rim_level_m));
  std::printf("high level 2.8 m: %zu jump, '%s' at t = %.6f s (closed form %.6f s), action %s, ends in '%s'\n",
              spilled.events.size(), spill.label.c_str(), spill.time_s, spill_s, spill.actions.front().c_str(),
              bad_tank.location(spilled.final_location).name.c_str());

  // --- Step 5: write trace.csv, events.csv and result.json ------------------------------------
  trady::write_result_files(out_dir, tank, result);
  std::printf("wrote %s/trace.csv (%zu samples), %s/events.csv, %s/result.json\n", out_dir.c_str(), result.trace.size(),
              out_dir.c_str(), out_dir.c_str());

  // --- Step 6: analyse the discrete structure -------------------------------------------------
  const trady::GraphAnalysis analysis = trady::analyze_graph(tank);
  auto names = [&](const std::vector<trady::LocationId>& ids) {
    std::string text;
    for (auto id : ids) text += (text.empty() ? "" : ", ") + tank.location(id).name;
    return text.empty() ? std::string("none") : text;
  };
  std::printf("reachable: %s\nunreachable: %s\ndeadlocks: %s\n", names(analysis.reachable).c_str(),
              names(analysis.unreachable).c_str(), names(analysis.deadlocks).c_str());
  for (const auto& component : analysis.strongly_connected_components) {
    std::printf("strongly connected component: {%s}\n", names(component).c_str());
  }
  std::printf("zeno-candidate cycles: %zu\n", analysis.zeno_candidate_cycles.size());
  std::ofstream(out_dir + "/tank.dot") << trady::to_dot(tank, &analysis);
  std::printf("wrote %s/tank.dot\n", out_dir.c_str());

  // --- Step 7: a mistake, caught before anything runs -----------------------------------------
  trady::AutomatonBuilder broken("broken_tank");
  broken.location("filling").states({"level_m"}).flow([](double, trady::ConstStateRef, trady::StateRef xdot) {
    xdot[0] = 0.02;
  });
  broken.edge("filling", "empty").on("drain");
  broken.initial("filling", trady::StateVector::Zero(2));
  try {
    (void)broken.build();
  } catch (const trady::InvalidAutomaton& e) {
    std::printf("%s\n", e.what());
  }
  return result.ok() ? 0 : 1;
}
