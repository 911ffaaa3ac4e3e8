// Graph analyses of the discrete structure: reachability, deadlocks, SCCs, Zeno-candidate cycles,
// DOT and JSON export.

#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>
#include <nlohmann/json.hpp>

#include "trady/automata/builder.hpp"
#include "trady/automata/graph_analysis.hpp"

namespace trady {
namespace {

/// One edge of a test graph: endpoints by index, and what makes it (not) zero-time.
struct TestEdge {
  int source = 0;
  int target = 0;
  bool urgent = false;
  bool trivial_guard = true;
};

std::string location_name(int i) { return "l" + std::to_string(i); }

/// An automaton with `count` one-dimensional locations l0, l1, … (ẋ = 0) and the given edges.
/// Non-trivial guards are "x ≥ 1".
HybridAutomaton make_graph(int count, const std::vector<TestEdge>& edges, int initial = 0,
                           const std::vector<int>& terminal = {}) {
  AutomatonBuilder b("graph");
  for (int i = 0; i < count; ++i) {
    b.location(location_name(i))
        .states({"x"})
        .flow([](double, ConstStateRef, StateRef xdot) { xdot.setZero(); })
        .terminal(std::find(terminal.begin(), terminal.end(), i) != terminal.end());
  }
  for (std::size_t k = 0; k < edges.size(); ++k) {
    const TestEdge& e = edges[k];
    EdgeBuilder eb = b.edge(location_name(e.source), location_name(e.target));
    eb.on("e" + std::to_string(k)).urgent(e.urgent);
    if (!e.trivial_guard) eb.when(Predicate::component_at_least("x_ge_1", 0, 1.0));
  }
  b.initial(location_name(initial), StateVector::Zero(1));
  return b.build();
}

using Ids = std::vector<std::size_t>;

TEST(GraphAnalysis, FindsUnreachableLocations) {
  // GIVEN l0 → l1 → l2 and l3 → l1, starting in l0
  const auto h = make_graph(4, {{0, 1}, {1, 2}, {3, 1}}, 0, {2, 3});
  // WHEN analysed
  const GraphAnalysis a = analyze_graph(h);
  // THEN l3 cannot be reached
  EXPECT_EQ(a.reachable, (Ids{0, 1, 2}));
  EXPECT_EQ(a.unreachable, (Ids{3}));
}

TEST(GraphAnalysis, ReachabilityStartsAtTheInitialLocation) {
  const auto h = make_graph(3, {{0, 1}, {1, 2}}, 1, {2});
  const GraphAnalysis a = analyze_graph(h);
  EXPECT_EQ(a.reachable, (Ids{1, 2}));
  EXPECT_EQ(a.unreachable, (Ids{0}));
}

TEST(GraphAnalysis, DeadlockIsASinkThatIsNotTerminal) {
  // GIVEN l0 → l1 (a plain sink) and l0 → l2 (a terminal sink)
  const auto h = make_graph(3, {{0, 1}, {0, 2}}, 0, {2});
  const GraphAnalysis a = analyze_graph(h);
  // THEN only l1 is a deadlock
  EXPECT_EQ(a.deadlocks, (Ids{1}));
}

TEST(GraphAnalysis, UnreachableSinksAreStillDeadlocks) {
  const auto h = make_graph(2, {}, 0, {0});
  EXPECT_EQ(analyze_graph(h).deadlocks, (Ids{1}));
}

TEST(GraphAnalysis, StronglyConnectedComponentsOfAKnownGraph) {
  // GIVEN {l0 ⇄ l3}, {l1 ⇄ l2}, {l4 ⇄ l5}, l5 → l6 and l2 → l4, l0 → l1
  const auto h = make_graph(7, {{0, 3}, {3, 0}, {1, 2}, {2, 1}, {4, 5}, {5, 4}, {5, 6}, {2, 4}, {0, 1}}, 0, {6});
  const GraphAnalysis a = analyze_graph(h);
  // THEN components are ascending and ordered by their smallest member
  const std::vector<Ids> expected{{0, 3}, {1, 2}, {4, 5}, {6}};
  EXPECT_EQ(a.strongly_connected_components, expected);
}

TEST(GraphAnalysis, UrgentTwoCycleIsAZenoCandidate) {
  // GIVEN l0 → l1 → l0, both edges urgent with non-trivial guards
  const auto h = make_graph(2, {{0, 1, true, false}, {1, 0, true, false}});
  const GraphAnalysis a = analyze_graph(h);
  // THEN that cycle is reported, as its edges in order
  EXPECT_EQ(a.zeno_candidate_cycles, (std::vector<Ids>{{0, 1}}));
}

TEST(GraphAnalysis, TrivialGuardsMakeACycleAZenoCandidate) {
  const auto h = make_graph(3, {{0, 1}, {1, 2}, {2, 0}});
  EXPECT_EQ(analyze_graph(h).zeno_candidate_cycles, (std::vector<Ids>{{0, 1, 2}}));
}

TEST(GraphAnalysis, CycleWithATimedEdgeIsNotAZenoCandidate) {
  // GIVEN a cycle of non-urgent edges with non-trivial guards, and one mixing a trivial edge with
  // such an edge
  const auto h = make_graph(4, {{0, 1, false, false}, {1, 0, false, false}, {2, 3}, {3, 2, false, false}}, 0, {});
  // THEN neither is reported
  EXPECT_TRUE(analyze_graph(h).zeno_candidate_cycles.empty());
}

TEST(GraphAnalysis, UrgentSelfLoopIsAZenoCandidate) {
  const auto h = make_graph(2, {{0, 1, false, false}, {1, 1, true, false}});
  EXPECT_EQ(analyze_graph(h).zeno_candidate_cycles, (std::vector<Ids>{{1}}));
}

TEST(GraphAnalysis, GuardedSelfLoopLikeABounceIsNotAZenoCandidate) {
  const auto h = make_graph(1, {{0, 0, false, false}});
  EXPECT_TRUE(analyze_graph(h).zeno_candidate_cycles.empty());
}

TEST(GraphAnalysis, ParallelEdgesGiveDistinctCycles) {
  // GIVEN two urgent edges l0 → l1 (e0, e2) and one back (e1), plus a timed parallel edge (e3)
  const auto h = make_graph(2, {{0, 1, true, false}, {1, 0, true, false}, {0, 1, true, false}, {0, 1, false, false}});
  const GraphAnalysis a = analyze_graph(h);
  // THEN each choice of zero-time edges is one cycle; the timed edge is in none
  EXPECT_EQ(a.zeno_candidate_cycles, (std::vector<Ids>{{0, 1}, {2, 1}}));
}

TEST(GraphAnalysis, DotShowsLocationsEdgesAndAnalysis) {
  AutomatonBuilder b("demo \"quoted\"");
  auto flow = [](double, ConstStateRef, StateRef xdot) { xdot.setZero(); };
  b.location("idle").states({"x"}).flow(flow);
  b.location("busy").states({"x", "y"}).flow(flow);
  b.location("done").states({"x"}).flow(flow).terminal();
  b.location("orphan").states({"x"}).flow(flow);
  b.edge("idle", "busy")
      .on("start")
      .when(Predicate::component_at_least("x_ge_1", 0, 1.0))
      .reset([](double, ConstStateRef x) {
        StateVector y(2);
        y << x[0], 0.0;
        return y;
      })
      .priority(2);
  b.edge("busy", "busy").on("say \"hi\"").urgent();
  b.edge("busy", "done").on("finish").reset([](double, ConstStateRef x) { return StateVector(x.head(1)); });
  b.initial("idle", StateVector::Zero(1));
  const HybridAutomaton h = b.build();

  const std::string plain = to_dot(h);
  EXPECT_NE(plain.find("digraph \"demo \\\"quoted\\\"\" {"), std::string::npos) << plain;
  EXPECT_NE(plain.find("L0 [label=\"idle\\n(dim 1)\""), std::string::npos) << plain;
  EXPECT_NE(plain.find("L1 [label=\"busy\\n(dim 2)\""), std::string::npos) << plain;
  EXPECT_NE(plain.find("L2 [label=\"done\\n(dim 1)\", shape=doublecircle"), std::string::npos) << plain;
  EXPECT_NE(plain.find("__initial [shape=point"), std::string::npos) << plain;
  EXPECT_NE(plain.find("__initial -> L0;"), std::string::npos) << plain;
  EXPECT_NE(plain.find("L0 -> L1 [label=\"start [x_ge_1] / reset\\npriority 2\"]"), std::string::npos) << plain;
  EXPECT_NE(plain.find("L1 -> L1 [label=\"say \\\"hi\\\" [true]\\nurgent\"]"), std::string::npos) << plain;
  EXPECT_NE(plain.find("L1 -> L2 [label=\"finish [true] / reset\"]"), std::string::npos) << plain;
  EXPECT_EQ(plain.find("dashed"), std::string::npos) << plain;

  const GraphAnalysis a = analyze_graph(h);
  const std::string styled = to_dot(h, &a);
  // orphan (L3) is unreachable and a deadlock; the urgent self-loop is dashed.
  EXPECT_NE(styled.find("L3 [label=\"orphan\\n(dim 1)\", style=filled, fillcolor=\"lightgrey\""), std::string::npos)
      << styled;
  EXPECT_NE(styled.find("color=\"red\""), std::string::npos) << styled;
  EXPECT_NE(styled.find("L1 -> L1 [label=\"say \\\"hi\\\" [true]\\nurgent\", style=dashed]"), std::string::npos)
      << styled;
  EXPECT_NE(styled.find("L1 -> L2 [label=\"finish [true] / reset\"]"), std::string::npos) << styled;
}

TEST(GraphAnalysis, JsonParsesAndHasTheExpectedFields) {
  const auto h = make_graph(3, {{0, 1, true, false}, {1, 0, false, true}, {0, 2, false, false}}, 0, {});
  const GraphAnalysis a = analyze_graph(h);
  const nlohmann::json j = nlohmann::json::parse(to_json(h, a));

  EXPECT_EQ(j.at("name"), "graph");
  EXPECT_EQ(j.at("initial_location"), "l0");
  ASSERT_EQ(j.at("locations").size(), 3u);
  const auto& l1 = j.at("locations").at(1);
  EXPECT_EQ(l1.at("name"), "l1");
  EXPECT_EQ(l1.at("dimension"), 1);
  EXPECT_EQ(l1.at("states"), nlohmann::json::array({"x"}));
  EXPECT_EQ(l1.at("invariant"), "true");
  EXPECT_EQ(l1.at("terminal"), false);
  EXPECT_TRUE(l1.at("entry_actions").is_array());
  EXPECT_EQ(l1.at("reachable"), true);

  ASSERT_EQ(j.at("edges").size(), 3u);
  const auto& e0 = j.at("edges").at(0);
  EXPECT_EQ(e0.at("id"), 0);
  EXPECT_EQ(e0.at("label"), "e0");
  EXPECT_EQ(e0.at("source"), "l0");
  EXPECT_EQ(e0.at("target"), "l1");
  EXPECT_EQ(e0.at("guard"), "x_ge_1");
  EXPECT_EQ(e0.at("priority"), 0);
  EXPECT_EQ(e0.at("urgent"), true);
  EXPECT_TRUE(e0.at("actions").is_array());

  const auto& analysis = j.at("analysis");
  EXPECT_EQ(analysis.at("reachable"), nlohmann::json::array({"l0", "l1", "l2"}));
  EXPECT_EQ(analysis.at("unreachable"), nlohmann::json::array());
  EXPECT_EQ(analysis.at("deadlocks"), nlohmann::json::array({"l2"}));
  EXPECT_EQ(analysis.at("strongly_connected_components"), nlohmann::json::parse(R"([["l0","l1"],["l2"]])"));
  EXPECT_EQ(analysis.at("zeno_candidate_cycles"), nlohmann::json::parse("[[0,1]]"));
}

// ---- properties on random graphs ----

/// Rotates a cycle so that its smallest edge id comes first (a canonical form for comparison).
Ids canonical(Ids cycle) {
  std::rotate(cycle.begin(), std::min_element(cycle.begin(), cycle.end()), cycle.end());
  return cycle;
}

/// Reference enumeration of the elementary zero-time cycles by plain depth-first search: cycles
/// through `start` whose other locations are all larger than `start`.
void reference_cycles_from(const HybridAutomaton& h, LocationId start, LocationId at, std::vector<bool>& on_path,
                           Ids& path, std::set<Ids>& out) {
  for (EdgeId e = 0; e < h.edge_count(); ++e) {
    if (h.source(e) != at) continue;
    const Edge& edge = h.edge(e);
    if (!edge.urgent && !edge.guard.is_trivial()) continue;
    const LocationId next = h.target(e);
    path.push_back(e);
    if (next == start) {
      out.insert(canonical(path));
    } else if (next > start && !on_path[next]) {
      on_path[next] = true;
      reference_cycles_from(h, start, next, on_path, path, out);
      on_path[next] = false;
    }
    path.pop_back();
  }
}

std::set<Ids> reference_cycles(const HybridAutomaton& h) {
  std::set<Ids> out;
  for (LocationId s = 0; s < h.location_count(); ++s) {
    std::vector<bool> on_path(h.location_count(), false);
    on_path[s] = true;
    Ids path;
    reference_cycles_from(h, s, s, on_path, path, out);
  }
  return out;
}

/// reach[u][v]: v can be reached from u (reflexive), by Floyd–Warshall closure.
std::vector<std::vector<bool>> reachability_matrix(const HybridAutomaton& h) {
  const std::size_t n = h.location_count();
  std::vector<std::vector<bool>> reach(n, std::vector<bool>(n, false));
  for (std::size_t v = 0; v < n; ++v) reach[v][v] = true;
  for (EdgeId e = 0; e < h.edge_count(); ++e) reach[h.source(e)][h.target(e)] = true;
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = 0; j < n; ++j) {
        if (reach[i][k] && reach[k][j]) reach[i][j] = true;
      }
    }
  }
  return reach;
}

RC_GTEST_PROP(GraphAnalysisProperty, AnalysesAreConsistentOnRandomGraphs, ()) {
  const int n = *rc::gen::inRange(1, 9);
  const int edge_count = *rc::gen::inRange(0, 17);
  std::vector<TestEdge> edges;
  for (int k = 0; k < edge_count; ++k) {
    edges.push_back(
        {*rc::gen::inRange(0, n), *rc::gen::inRange(0, n), *rc::gen::arbitrary<bool>(), *rc::gen::arbitrary<bool>()});
  }
  const int initial = *rc::gen::inRange(0, n);
  const auto terminal = *rc::gen::container<std::vector<int>>(rc::gen::inRange(0, n));
  const HybridAutomaton h = make_graph(n, edges, initial, terminal);
  const GraphAnalysis a = analyze_graph(h);
  const auto reach = reachability_matrix(h);
  const auto count = static_cast<std::size_t>(n);
  RC_CLASSIFY(!a.zeno_candidate_cycles.empty(), "has Zeno candidates");
  RC_CLASSIFY(!a.unreachable.empty(), "has unreachable locations");

  // Reachable and unreachable partition the locations, and agree with the closure.
  std::vector<int> seen(count, 0);
  for (LocationId v : a.reachable) ++seen.at(v);
  for (LocationId v : a.unreachable) ++seen.at(v);
  RC_ASSERT(std::all_of(seen.begin(), seen.end(), [](int s) { return s == 1; }));
  RC_ASSERT(std::is_sorted(a.reachable.begin(), a.reachable.end()));
  RC_ASSERT(std::is_sorted(a.unreachable.begin(), a.unreachable.end()));
  for (LocationId v : a.reachable) RC_ASSERT(reach[h.initial_location()][v]);
  for (LocationId v : a.unreachable) RC_ASSERT(!reach[h.initial_location()][v]);

  // Deadlocks: exactly the sinks that are not terminal.
  Ids deadlocks;
  for (LocationId v = 0; v < count; ++v) {
    if (h.out_edges(v).empty() && !h.location(v).terminal) deadlocks.push_back(v);
  }
  RC_ASSERT(a.deadlocks == deadlocks);

  // Every location lies in exactly one SCC; same SCC iff mutually reachable.
  std::vector<int> component(count, -1);
  for (std::size_t c = 0; c < a.strongly_connected_components.size(); ++c) {
    const Ids& members = a.strongly_connected_components[c];
    RC_ASSERT(!members.empty());
    RC_ASSERT(std::is_sorted(members.begin(), members.end()));
    if (c > 0) RC_ASSERT(a.strongly_connected_components[c - 1].front() < members.front());
    for (LocationId v : members) {
      RC_ASSERT(component.at(v) == -1);
      component[v] = static_cast<int>(c);
    }
  }
  for (LocationId u = 0; u < count; ++u) {
    RC_ASSERT(component[u] != -1);
    for (LocationId v = 0; v < count; ++v) {
      RC_ASSERT((component[u] == component[v]) == (reach[u][v] && reach[v][u]));
    }
  }

  // Every Zeno candidate is an elementary closed walk of zero-time edges; the set matches a
  // reference enumeration, without duplicates.
  std::set<Ids> found;
  for (const Ids& cycle : a.zeno_candidate_cycles) {
    RC_ASSERT(!cycle.empty());
    std::set<LocationId> sources;
    for (std::size_t k = 0; k < cycle.size(); ++k) {
      const EdgeId e = cycle[k];
      RC_ASSERT(e < h.edge_count());
      RC_ASSERT(h.edge(e).urgent || h.edge(e).guard.is_trivial());
      RC_ASSERT(h.target(e) == h.source(cycle[(k + 1) % cycle.size()]));
      sources.insert(h.source(e));
    }
    RC_ASSERT(sources.size() == cycle.size());
    found.insert(canonical(cycle));
  }
  RC_ASSERT(found.size() == a.zeno_candidate_cycles.size());
  RC_ASSERT(found == reference_cycles(h));

  // The exports stay well formed.
  RC_ASSERT(nlohmann::json::parse(to_json(h, a)).at("locations").size() == count);
  RC_ASSERT(to_dot(h, &a).rfind("digraph", 0) == 0u);
}

}  // namespace
}  // namespace trady
