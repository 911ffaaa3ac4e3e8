// CSV and JSON writers.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "trady/automata/builder.hpp"
#include "trady/automata/simulator.hpp"
#include "trady/automata/text_format.hpp"
#include "trady/automata/trace_io.hpp"

namespace trady {
namespace {

HybridAutomaton merging_like() {
  AutomatonBuilder b("merge");
  b.location("two").states({"x1", "x2"}).flow([](double, ConstStateRef, StateRef xdot) { xdot << 1.0, -1.0; });
  b.location("one").states({"x"}).flow([](double, ConstStateRef, StateRef xdot) { xdot << 0.0; }).terminal();
  b.edge("two", "one")
      .on("merge")
      .when(Predicate::at_least_zero("x1 ≥ x2", [](double, ConstStateRef x) { return x[0] - x[1]; }))
      .reset([](double, ConstStateRef x) { return (StateVector(1) << 0.5 * (x[0] + x[1])).finished(); });
  b.initial("two", (StateVector(2) << 0.0, 2.0).finished());
  return b.build();
}

SimulationResult run(const HybridAutomaton& h) {
  SimulationOptions o;
  o.end_time_s = 2.0;
  o.output_period_s = 0.5;
  return Simulator(h, o).run();
}

int count_lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

TEST(TextFormat, NamesMustBePrintableUtf8OfBoundedLength) {
  EXPECT_EQ(printable_name_problem("paper_default"), "");
  EXPECT_EQ(printable_name_problem("Docking — 0.5 m/s, café"), "");  // multi-byte UTF-8 is fine
  EXPECT_NE(printable_name_problem("a\nsystem \"rm\""), "");
  EXPECT_NE(printable_name_problem("tab\there").find("U+0009"), std::string::npos);
  EXPECT_NE(printable_name_problem("del\x7f").find("U+007F"), std::string::npos);
  EXPECT_NE(printable_name_problem("c1\xc2\x85").find("U+0085"), std::string::npos);   // NEL, a C1 line break
  EXPECT_NE(printable_name_problem("caf\xe9").find("byte 3"), std::string::npos);      // Latin-1
  EXPECT_NE(printable_name_problem("\xc0\xaf").find("UTF-8"), std::string::npos);      // overlong '/'
  EXPECT_NE(printable_name_problem("\xed\xa0\x80").find("UTF-8"), std::string::npos);  // a surrogate
  EXPECT_NE(printable_name_problem("\xe2\x82").find("UTF-8"), std::string::npos);      // truncated
  EXPECT_NE(printable_name_problem(std::string(201, 'a')).find("201 bytes"), std::string::npos);
  EXPECT_EQ(printable_name_problem(std::string(200, 'a')), "");
}

TEST(TraceIo, TraceCsvHasOneRowPerSampleAndPadsNarrowLocations) {
  const HybridAutomaton h = merging_like();
  const SimulationResult r = run(h);
  std::ostringstream out;
  write_trace_csv(out, h, r);
  const std::string csv = out.str();
  // Column 0 is x1 in "two" and x in "one": named x0; column 1 exists only in "two": x2.
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "time_s,location,kind,x0,x2");
  EXPECT_EQ(count_lines(csv), 1 + static_cast<int>(r.trace.size()));
  EXPECT_NE(csv.find(",two,pre_jump,"), std::string::npos);
  const auto post = csv.find(",one,post_jump,");
  ASSERT_NE(post, std::string::npos) << csv;
  const std::string row = csv.substr(post, csv.find('\n', post) - post);
  EXPECT_EQ(row.back(), ',') << row;  // the narrow location's missing column is empty
}

TEST(TraceIo, EventsCsvHasTheJump) {
  const HybridAutomaton h = merging_like();
  const SimulationResult r = run(h);
  std::ostringstream out;
  write_events_csv(out, h, r);
  const std::string csv = out.str();
  EXPECT_EQ(count_lines(csv), 2);
  EXPECT_NE(csv.find(",0,two,one,merge,"), std::string::npos) << csv;
}

TEST(TraceIo, JsonCarriesStatusEventsAndStatistics) {
  const HybridAutomaton h = merging_like();
  const SimulationResult r = run(h);
  const std::string json = result_to_json(h, r, true);
  EXPECT_NE(json.find("\"status\": \"completed\""), std::string::npos);
  EXPECT_NE(json.find("\"label\": \"merge\""), std::string::npos);
  EXPECT_NE(json.find("\"solver_rebuilds\": 1"), std::string::npos);
  EXPECT_NE(json.find("\"trace\""), std::string::npos);
  EXPECT_EQ(result_to_json(h, r, false).find("\"trace\""), std::string::npos);
}

TEST(TraceIo, WritesTheThreeFiles) {
  const HybridAutomaton h = merging_like();
  const SimulationResult r = run(h);
  const auto dir = std::filesystem::temp_directory_path() /
                   ("trady_trace_io_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  std::filesystem::remove_all(dir);
  write_result_files((dir / "nested").string(), h, r);
  for (const char* name : {"trace.csv", "events.csv", "result.json"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / "nested" / name)) << name;
    EXPECT_GT(std::filesystem::file_size(dir / "nested" / name), 10u) << name;
  }
  std::filesystem::remove_all(dir);
}

TEST(TraceIo, UnwritableDirectoryIsNamed) {
  const HybridAutomaton h = merging_like();
  const SimulationResult r = run(h);
  // A path below a regular file cannot be created.
  const auto file = std::filesystem::temp_directory_path() / "trady_trace_io_blocker";
  std::ofstream(file) << "x";
  try {
    write_result_files((file / "out").string(), h, r);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("trady_trace_io_blocker"), std::string::npos) << e.what();
  }
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace trady
