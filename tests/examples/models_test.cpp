// Every shipped example as a model: its declared parameters, their ranges, and that any value in
// them builds and runs.

#include <gtest/gtest.h>

#include "trady/automata/simulator.hpp"
#include "trady/examples/registry.hpp"

namespace trady::examples {
namespace {

TEST(ExampleModels, EveryExampleIsAModelWithItsDeclaredParameters) {
  ModelRegistry registry;
  register_examples(registry);
  EXPECT_EQ(registry.names(), example_names());
  for (const auto& name : registry.names()) {
    const Model& m = registry.get(name);
    const HybridAutomaton nominal = m.build(m.defaults());
    EXPECT_EQ(nominal.declarations().parameters.size(), m.parameters.size()) << name;
    EXPECT_FALSE(m.parameters.empty()) << name;
    // The corners of the declared box build, run, and declare the values they were built with.
    for (int corner = 0; corner < 2; ++corner) {
      ParameterValues v;
      for (const auto& p : m.parameters) v.push_back(corner == 0 ? p.min : p.max);
      const HybridAutomaton a = m.build(v);
      for (std::size_t i = 0; i < v.size(); ++i) {
        EXPECT_EQ(a.declarations().parameters[i].default_value, v[i]) << name << " " << m.parameters[i].name;
      }
      SimulationOptions o = m.options(v);
      o.end_time_s = std::min(o.end_time_s, 2.0);
      const SimulationResult r = Simulator(a, o).run();
      EXPECT_TRUE(r.status == RunStatus::kCompleted || r.status == RunStatus::kZeno) << name << ": " << r.message;
    }
  }
}

TEST(ExampleModels, ValuesOutsideTheRangesAreRefusedWithTheRange) {
  ModelRegistry registry;
  register_examples(registry);
  const Model& ball = registry.get("bouncing_ball");
  try {
    (void)ball.with({{"restitution", 1.5}});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'restitution' = 1.5 lies outside its range [0.05, 0.95]"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW((void)registry.get("bouncing_bal"), std::invalid_argument);
}

}  // namespace
}  // namespace trady::examples
