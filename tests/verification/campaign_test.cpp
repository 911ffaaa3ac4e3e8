// Monte Carlo campaigns over the mission: records independent of the number of threads and of
// sharding, drawn parameters inside their ranges, failures counted with their cause, the report
// and its files. Few runs (each ≈ 0.25 s of one core).

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "trady/verification/campaign.hpp"
#include "trady/verification/campaign_report.hpp"

namespace trady {
namespace {

constexpr long kRuns = 8;
constexpr std::uint64_t kSeed = 20240611;

CampaignOptions options_with(int jobs, long runs = kRuns) {
  CampaignOptions o;
  o.runs = runs;
  o.seed = kSeed;
  o.jobs = jobs;
  return o;
}

void expect_same_optional(const std::optional<double>& a, const std::optional<double>& b, const char* what,
                          long index) {
  ASSERT_EQ(a.has_value(), b.has_value()) << what << " of run " << index;
  if (a) {
    EXPECT_EQ(*a, *b) << what << " of run " << index;
  }
}

// Field by field, exactly (the runs are deterministic; only wall_time_s may differ).
void expect_same_record(const RunRecord& a, const RunRecord& b) {
  EXPECT_EQ(a.index, b.index);
  EXPECT_EQ(a.seed, b.seed) << "run " << a.index;
  const DrawnParameters& p = a.parameters;
  const DrawnParameters& q = b.parameters;
  EXPECT_EQ(p.male_offset_m, q.male_offset_m) << "run " << a.index;
  EXPECT_EQ(p.gust_sigma_scale, q.gust_sigma_scale);
  EXPECT_EQ(p.noise_scale, q.noise_scale);
  EXPECT_EQ(p.female_mass_scale, q.female_mass_scale);
  EXPECT_EQ(p.male_mass_scale, q.male_mass_scale);
  EXPECT_EQ(p.female_inertia_scale, q.female_inertia_scale);
  EXPECT_EQ(p.male_inertia_scale, q.male_inertia_scale);
  EXPECT_EQ(p.female_efficiency, q.female_efficiency);
  EXPECT_EQ(p.male_efficiency, q.male_efficiency);
  EXPECT_EQ(p.interaction_gain_scale, q.interaction_gain_scale);
  EXPECT_EQ(a.outcome, b.outcome) << "run " << a.index;
  EXPECT_EQ(a.abort_cause, b.abort_cause);
  EXPECT_EQ(a.abort_from, b.abort_from);
  EXPECT_EQ(a.last_location, b.last_location);
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.assembled, b.assembled);
  EXPECT_EQ(a.disassembled, b.disassembled);
  expect_same_optional(a.docking_duration_s, b.docking_duration_s, "docking_duration_s", a.index);
  EXPECT_EQ(a.alignment_retries, b.alignment_retries);
  EXPECT_EQ(a.docking_retries, b.docking_retries);
  expect_same_optional(a.docking_switch_excursion_m, b.docking_switch_excursion_m, "docking excursion", a.index);
  expect_same_optional(a.undocking_switch_excursion_m, b.undocking_switch_excursion_m, "undocking excursion", a.index);
  EXPECT_EQ(a.simulated_s, b.simulated_s);
}

// What every record of a campaign must satisfy.
void check_records(const CampaignResult& r, long runs) {
  ASSERT_EQ(r.records.size(), static_cast<std::size_t>(runs));
  EXPECT_EQ(r.runs, runs);
  EXPECT_EQ(r.first, 0);
  for (long i = 0; i < runs; ++i) {
    const RunRecord& rec = r.records[static_cast<std::size_t>(i)];
    EXPECT_EQ(rec.index, i);
    EXPECT_FALSE(rec.outcome.empty());
    EXPECT_GT(rec.simulated_s, 0.0);
    EXPECT_GT(rec.wall_time_s, 0.0);
    EXPECT_EQ(rec.disassembled, rec.assembled && rec.outcome == "complete");
    if (rec.assembled) {
      ASSERT_TRUE(rec.docking_duration_s.has_value()) << "run " << i;
      EXPECT_GT(*rec.docking_duration_s, 0.0);
      ASSERT_TRUE(rec.docking_switch_excursion_m.has_value());
      EXPECT_GE(*rec.docking_switch_excursion_m, 0.0);
      EXPECT_LT(*rec.docking_switch_excursion_m, 0.5);
    }
    if (rec.outcome == "complete") {
      EXPECT_TRUE(rec.failure_cause().empty());
      EXPECT_TRUE(rec.undocking_switch_excursion_m.has_value());
    } else {
      EXPECT_FALSE(rec.failure_cause().empty());
    }
  }
  // Different runs draw different seeds.
  if (runs > 1) {
    EXPECT_NE(r.records[0].seed, r.records[1].seed);
  }
  EXPECT_GT(r.runs_per_second(), 0.0);
}

// One test, so that the expensive reference campaign runs once (CTest runs each test in its own
// process).
TEST(Campaign, RecordsAreTheSameForAnyThreadCountAndShard) {
  const MissionConfig base = MissionConfig::paper_default();
  const CampaignResult serial = run_campaign(base, options_with(1));
  EXPECT_EQ(serial.jobs, 1);
  check_records(serial, kRuns);

  const CampaignResult parallel = run_campaign(base, options_with(2));
  EXPECT_EQ(parallel.jobs, 2);
  ASSERT_EQ(parallel.records.size(), serial.records.size());
  for (std::size_t i = 0; i < parallel.records.size(); ++i) expect_same_record(serial.records[i], parallel.records[i]);
  // report.md holds no timing: identical for any number of threads.
  EXPECT_EQ(report_markdown(make_report(serial), "cmd"), report_markdown(make_report(parallel), "cmd"));

  const CampaignResult shard = run_campaign_shard(base, options_with(2), 4, 4);
  EXPECT_EQ(shard.first, 4);
  EXPECT_EQ(shard.runs, kRuns);
  ASSERT_EQ(shard.records.size(), 4U);
  for (std::size_t i = 0; i < 4; ++i) expect_same_record(serial.records[4 + i], shard.records[i]);

  // Merging the halves gives the full campaign back.
  CampaignResult first_half = serial;
  first_half.records.resize(4);
  const CampaignResult merged = merge_shards({shard, first_half});
  ASSERT_EQ(merged.records.size(), static_cast<std::size_t>(kRuns));
  EXPECT_EQ(merged.first, 0);
  EXPECT_EQ(merged.jobs, 3);
  for (std::size_t i = 0; i < merged.records.size(); ++i) expect_same_record(serial.records[i], merged.records[i]);
  EXPECT_THROW(merge_shards({shard, shard}), std::invalid_argument);
  CampaignResult other = shard;
  other.seed += 1;
  EXPECT_THROW(merge_shards({first_half, other}), std::invalid_argument);
  EXPECT_THROW(merge_shards({}), std::invalid_argument);
}

TEST(Campaign, ReportCountsTheRecords) {
  const CampaignResult result = run_campaign(MissionConfig::paper_default(), options_with(2, 4));
  check_records(result, 4);
  const CampaignReport report = make_report(result);
  long assembled = 0;
  long complete = 0;
  for (const RunRecord& r : result.records) {
    assembled += r.assembled ? 1 : 0;
    complete += r.outcome == "complete" ? 1 : 0;
  }
  EXPECT_EQ(report.runs, 4);
  EXPECT_EQ(report.assembly.successes, assembled);
  EXPECT_EQ(report.assembly.trials, 4);
  EXPECT_EQ(report.disassembly.trials, assembled);
  EXPECT_EQ(report.mission.successes, complete);
  EXPECT_EQ(report.docking_time_s.count, assembled);
  EXPECT_TRUE(report.assembly.clopper_pearson.contains(report.assembly.rate()));
  EXPECT_EQ(report.paper_assembly.paper_successes, 13);
  EXPECT_EQ(report.paper_disassembly.paper_successes, 15);
  EXPECT_DOUBLE_EQ(report.sprt.p0, 0.80);
  EXPECT_DOUBLE_EQ(report.sprt.p1, 0.90);
  EXPECT_LE(report.sprt.runs_used, 4);
  long failed = 0;
  for (const FailureGroup& g : report.failures) failed += g.count;
  EXPECT_EQ(failed, 4 - complete);

  const nlohmann::json j = nlohmann::json::parse(report_json(report));
  EXPECT_EQ(j.at("runs").get<long>(), 4);
  EXPECT_EQ(j.at("assembly").at("successes").get<long>(), assembled);
  EXPECT_TRUE(j.at("timing").contains("runs_per_second"));
  EXPECT_FALSE(j.at("scenario_yaml").get<std::string>().empty());

  const std::string md = report_markdown(report, "trady verify --runs 4");
  EXPECT_NE(md.find("trady verify --runs 4"), std::string::npos);
  EXPECT_NE(md.find("Clopper–Pearson"), std::string::npos);
  EXPECT_EQ(md.find("runs per second"), std::string::npos);

  const std::string csv = runs_csv(result);
  std::istringstream lines(csv);
  std::string header;
  std::getline(lines, header);
  const auto columns = std::count(header.begin(), header.end(), ',') + 1;
  long rows = 0;
  for (std::string line; std::getline(lines, line); ++rows) {
    EXPECT_EQ(std::count(line.begin(), line.end(), ',') + 1, columns) << line;
  }
  EXPECT_EQ(rows, 4);
}

// Hand-made records with known downwash scales and outcomes (no simulation).
CampaignResult hand_made_result(const std::vector<std::pair<double, bool>>& scale_and_captured) {
  CampaignResult result;
  result.runs = static_cast<long>(scale_and_captured.size());
  result.ranges.interaction_gain_scale = {0.5, 1.5};
  long index = 0;
  for (const auto& [scale, captured] : scale_and_captured) {
    RunRecord r;
    r.index = index++;
    r.parameters.interaction_gain_scale = scale;
    r.parameters.gust_sigma_scale = 1.0;
    r.parameters.noise_scale = 1.0;
    r.assembled = captured;
    r.outcome = captured ? "complete" : "abort";
    result.records.push_back(r);
  }
  return result;
}

TEST(CampaignBins, RunsFallIntoEqualWidthBinsWithTheTopEdgeInTheLastBin) {
  // GIVEN runs at 0.5 (lower edge), 0.6, 0.99, 1.0 (inner edge), 1.49 and 1.5 (upper edge)
  const CampaignResult result =
      hand_made_result({{0.5, true}, {0.6, true}, {0.99, false}, {1.0, true}, {1.49, false}, {1.5, false}});
  // WHEN they are binned by the downwash scale in two bins over [0.5, 1.5]
  const RatesByParameter rates = assembly_rate_by_parameter(result, CampaignParameter::kInteractionGainScale, 2);
  // THEN [0.5, 1.0) holds 0.5, 0.6, 0.99 (2 captured) and [1.0, 1.5] holds 1.0, 1.49, 1.5 (1 captured)
  ASSERT_EQ(rates.bins.size(), 2u);
  EXPECT_DOUBLE_EQ(rates.bins[0].lo, 0.5);
  EXPECT_DOUBLE_EQ(rates.bins[0].hi, 1.0);
  EXPECT_DOUBLE_EQ(rates.bins[1].lo, 1.0);
  EXPECT_EQ(rates.bins[1].hi, 1.5);
  EXPECT_EQ(rates.bins[0].assembly.trials, 3);
  EXPECT_EQ(rates.bins[0].assembly.successes, 2);
  EXPECT_EQ(rates.bins[1].assembly.trials, 3);
  EXPECT_EQ(rates.bins[1].assembly.successes, 1);
  // AND each bin's interval is the Wilson interval of its own counts (2/3: centre (2 + z²/2)/(3 + z²))
  const double z = 1.959963984540054;
  const double centre = (2.0 + z * z / 2.0) / (3.0 + z * z);
  const double half = z / (3.0 + z * z) * std::sqrt(2.0 * 1.0 / 3.0 + z * z / 4.0);
  EXPECT_NEAR(rates.bins[0].assembly.wilson.lower, centre - half, 1e-12);
  EXPECT_NEAR(rates.bins[0].assembly.wilson.upper, centre + half, 1e-12);
  // AND a zero-width range is one bin; no bins is an error
  CampaignResult constant = result;
  constant.ranges.interaction_gain_scale = {1.0, 1.0};
  EXPECT_EQ(assembly_rate_by_parameter(constant, CampaignParameter::kInteractionGainScale, 4).bins.size(), 1u);
  EXPECT_THROW((void)assembly_rate_by_parameter(result, CampaignParameter::kInteractionGainScale, 0),
               std::invalid_argument);
}

TEST(CampaignBins, TheReportAndItsTablesCarryTheBins) {
  // GIVEN 40 hand-made runs: every run below the downwash scale 1 captured, none above
  std::vector<std::pair<double, bool>> runs;
  for (int i = 0; i < 40; ++i) runs.emplace_back(0.5 + (i + 0.5) / 40.0, i < 20);
  CampaignResult result = hand_made_result(runs);
  result.base = MissionConfig::paper_default();
  const CampaignReport report = make_report(result);
  // THEN the report has 40 / 20 = 2 bins per parameter, the downwash ones 20/20 and 0/20
  EXPECT_EQ(report_bin_count(40), 2);
  EXPECT_EQ(report_bin_count(5), 1);
  EXPECT_EQ(report_bin_count(1000), 5);
  ASSERT_EQ(report.assembly_by_parameter.size(), 3u);
  const RatesByParameter& downwash = report.assembly_by_parameter[2];
  EXPECT_EQ(downwash.parameter, CampaignParameter::kInteractionGainScale);
  ASSERT_EQ(downwash.bins.size(), 2u);
  EXPECT_EQ(downwash.bins[0].assembly.successes, 20);
  EXPECT_EQ(downwash.bins[1].assembly.successes, 0);
  // AND the CSV has a row per bin; report.md a table and the figures it is given
  const std::string csv = rates_by_parameter_csv(downwash);
  EXPECT_NE(csv.find("0.5,1,0.75,20,20,1,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("1,1.5,1.25,20,0,0,"), std::string::npos) << csv;
  const std::string md = report_markdown(report, "", {{"success_vs_downwash.png", "success by downwash"}});
  EXPECT_NE(md.find("| [0.50, 1.00) | 20/20 | 100.0 % |"), std::string::npos);
  EXPECT_NE(md.find("| [1.00, 1.50] | 0/20 | 0.0 % |"), std::string::npos);
  EXPECT_NE(md.find("![success by downwash](success_vs_downwash.png)"), std::string::npos);
  EXPECT_EQ(report_markdown(report).find("## Figures"), std::string::npos);
  const nlohmann::json j = nlohmann::json::parse(report_json(report));
  EXPECT_EQ(j.at("assembly_by_parameter").at(2).at("parameter").get<std::string>(), "interaction_gain_scale");
  // An empty bin writes nan for its rate.
  const RatesByParameter sparse =
      assembly_rate_by_parameter(hand_made_result({{0.5, true}}), CampaignParameter::kInteractionGainScale, 2);
  EXPECT_NE(rates_by_parameter_csv(sparse).find("1,1.5,1.25,0,0,nan,nan,nan,nan,nan"), std::string::npos);
}

TEST(Campaign, DrawnParametersStayWithinTheRanges) {
  const MissionConfig base = MissionConfig::paper_default();
  CampaignOptions o = options_with(1, 1000);
  o.ranges.gust_sigma_scale = {0.2, 0.4};
  const CampaignRanges& r = o.ranges;
  double min_offset_x = 1.0;
  double max_offset_x = -1.0;
  for (long i = 0; i < 300; ++i) {
    DrawnParameters d;
    const MissionConfig c = campaign_run_config(base, o, i, &d);
    for (int k = 0; k < 3; ++k) {
      EXPECT_LE(std::abs(d.male_offset_m[k]), r.male_offset_half_width_m[k]);
      EXPECT_NEAR(c.male.start_position_m[k], base.male.start_position_m[k] + d.male_offset_m[k], 1e-15);
    }
    min_offset_x = std::min(min_offset_x, d.male_offset_m.x());
    max_offset_x = std::max(max_offset_x, d.male_offset_m.x());
    EXPECT_GE(d.gust_sigma_scale, 0.2);
    EXPECT_LE(d.gust_sigma_scale, 0.4);
    EXPECT_GE(d.noise_scale, r.noise_scale.lo);
    EXPECT_LE(d.noise_scale, r.noise_scale.hi);
    EXPECT_GE(d.interaction_gain_scale, r.interaction_gain_scale.lo);
    EXPECT_LE(d.interaction_gain_scale, r.interaction_gain_scale.hi);
    EXPECT_LE(std::abs(d.female_mass_scale - base.female.mass_scale), r.mass_scale_half_width);
    EXPECT_LE(std::abs(d.male_mass_scale - base.male.mass_scale), r.mass_scale_half_width);
    EXPECT_LE(std::abs(d.female_inertia_scale - base.female.inertia_scale), r.inertia_scale_half_width);
    EXPECT_LE(std::abs(d.male_inertia_scale - base.male.inertia_scale), r.inertia_scale_half_width);
    EXPECT_LE((d.female_efficiency - base.female.efficiency).cwiseAbs().maxCoeff(), r.efficiency_half_width);
    EXPECT_LE((d.male_efficiency - base.male.efficiency).cwiseAbs().maxCoeff(), r.efficiency_half_width);
    // The configuration is what was drawn.
    EXPECT_EQ(c.male.mass_scale, d.male_mass_scale);
    EXPECT_EQ(c.female.efficiency, d.female_efficiency);
    EXPECT_EQ(c.disturbances.gust.sigma_n, base.disturbances.gust.sigma_n * d.gust_sigma_scale);
    EXPECT_EQ(c.disturbances.noise.scale, base.disturbances.noise.scale * d.noise_scale);
    EXPECT_EQ(c.disturbances.interaction.gain_n, base.disturbances.interaction.gain_n * d.interaction_gain_scale);
    EXPECT_EQ(c.output_period_s, o.output_period_s);
  }
  // The draws fill their range (not stuck at one end).
  EXPECT_LT(min_offset_x, -0.08);
  EXPECT_GT(max_offset_x, 0.08);
  // The same (seed, index) draws the same configuration; another campaign seed draws another.
  EXPECT_EQ(campaign_run_config(base, o, 17).seed, campaign_run_config(base, o, 17).seed);
  CampaignOptions other = o;
  other.seed += 1;
  EXPECT_NE(campaign_run_config(base, o, 17).seed, campaign_run_config(base, other, 17).seed);
}

TEST(Campaign, ZeroWidthRangesReproduceTheBaseScenario) {
  const MissionConfig base = MissionConfig::paper_default();
  CampaignOptions o = options_with(1);
  o.ranges.male_offset_half_width_m.setZero();
  o.ranges.gust_sigma_scale = {1.0, 1.0};
  o.ranges.noise_scale = {1.0, 1.0};
  o.ranges.mass_scale_half_width = 0.0;
  o.ranges.inertia_scale_half_width = 0.0;
  o.ranges.efficiency_half_width = 0.0;
  o.ranges.interaction_gain_scale = {1.0, 1.0};
  const MissionConfig c = campaign_run_config(base, o, 3);
  EXPECT_EQ(c.male.start_position_m, base.male.start_position_m);
  EXPECT_EQ(c.male.mass_scale, base.male.mass_scale);
  EXPECT_EQ(c.female.efficiency, base.female.efficiency);
  EXPECT_EQ(c.disturbances.gust.sigma_n, base.disturbances.gust.sigma_n);
}

TEST(Campaign, ImpossibleDockingCountsAsSnagFailures) {
  // A drogue that absorbs only 1 mm of lateral error: #2 lets the probe arrive up to 1 cm off the
  // axis, so it meets the drogue outside the capture radius and snags. (A motion-capture bias, as in
  // scenarios/forced_snag.yaml, is not deterministic enough here: with some draws the male keeps
  // failing #1 until the end time and the run ends incomplete in standby.)
  MissionConfig base = MissionConfig::paper_default();
  base.name = "tiny_drogue";
  base.mechanism.capture_radius_m = 0.001;
  const CampaignOptions o = options_with(2, 3);
  const CampaignResult result = run_campaign(base, o);
  ASSERT_EQ(result.records.size(), 3U);
  for (const RunRecord& r : result.records) {
    EXPECT_FALSE(r.assembled) << "run " << r.index;
    EXPECT_FALSE(r.disassembled);
    EXPECT_FALSE(r.docking_duration_s.has_value());
    EXPECT_EQ(r.outcome, "abort") << "run " << r.index;
    EXPECT_EQ(r.abort_cause, "snag") << "run " << r.index;
    EXPECT_EQ(r.failure_cause(), "snag");
    EXPECT_TRUE(r.abort_from == "approach" || r.abort_from == "docking") << r.abort_from;
  }
  const CampaignReport report = make_report(result);
  EXPECT_EQ(report.assembly.successes, 0);
  EXPECT_EQ(report.disassembly.trials, 0);
  EXPECT_EQ(report.disassembly.clopper_pearson.lower, 0.0);
  EXPECT_EQ(report.disassembly.clopper_pearson.upper, 1.0);
  ASSERT_EQ(report.failures.size(), 1U);
  EXPECT_EQ(report.failures[0].phase, "assembly");
  EXPECT_EQ(report.failures[0].cause, "snag");
  EXPECT_EQ(report.failures[0].count, 3);
  EXPECT_EQ(report.failures[0].runs, (std::vector<long>{0, 1, 2}));
  EXPECT_EQ(report.docking_time_s.count, 0);
  EXPECT_NE(report_markdown(report).find("| assembly | snag | 3 |"), std::string::npos);
}

TEST(Campaign, IncompleteRunsNameWhereTheyEnded) {
  RunRecord r;
  r.outcome = "incomplete";
  r.last_location = "approach";
  r.status = "completed";
  EXPECT_EQ(r.failure_cause(), "incomplete: approach");
  r.status = "zeno";
  EXPECT_EQ(r.failure_cause(), "incomplete: approach (zeno)");
  r.outcome = "abort_docked";
  r.abort_cause = "floor";
  EXPECT_EQ(r.failure_cause(), "floor");
}

TEST(Campaign, ReportsProgressOncePerRun) {
  MissionConfig base = MissionConfig::paper_default();
  base.end_time_s = 2.0;  // short runs: only the progress calls matter here
  CampaignOptions o = options_with(2, 5);
  std::vector<long> calls;
  o.progress = [&](long done, long total) {
    EXPECT_EQ(total, 5);
    calls.push_back(done);
  };
  const CampaignResult r = run_campaign(base, o);
  EXPECT_EQ(calls, (std::vector<long>{1, 2, 3, 4, 5}));
  for (const RunRecord& rec : r.records) EXPECT_EQ(rec.failure_cause(), "incomplete: separated");
}

TEST(Campaign, AStopRequestEndsItWithTheFinishedRunsInIndexOrder) {
  MissionConfig base = MissionConfig::paper_default();
  base.end_time_s = 2.0;
  CampaignOptions o = options_with(1, 10);
  int asked = 0;
  o.stop_requested = [&] { return ++asked > 3; };  // one thread: runs 0, 1 and 2 start
  const CampaignResult r = run_campaign(base, o);
  EXPECT_TRUE(r.interrupted);
  ASSERT_EQ(r.records.size(), 3u);
  for (long i = 0; i < 3; ++i) EXPECT_EQ(r.records[static_cast<std::size_t>(i)].index, i);
  EXPECT_EQ(make_report(r).runs, 3);
  // and without a request nothing is cut
  o.stop_requested = [] { return false; };
  o.runs = 2;
  const CampaignResult whole = run_campaign(base, o);
  EXPECT_FALSE(whole.interrupted);
  EXPECT_EQ(whole.records.size(), 2u);
}

TEST(Campaign, RejectsBadOptionsWithAMessage) {
  const MissionConfig base = MissionConfig::paper_default();
  auto message_of = [&](const CampaignOptions& o) -> std::string {
    try {
      run_campaign(base, o);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "no exception";
  };
  EXPECT_NE(message_of(options_with(1, 0)).find("runs must be ≥ 1"), std::string::npos);
  EXPECT_NE(message_of(options_with(-1)).find("jobs"), std::string::npos);
  CampaignOptions o = options_with(1);
  o.ranges.noise_scale = {1.5, 0.5};
  EXPECT_NE(message_of(o).find("noise_scale"), std::string::npos);
  o = options_with(1);
  o.ranges.efficiency_half_width = 1.5;
  EXPECT_NE(message_of(o).find("efficiency_half_width"), std::string::npos);
  o = options_with(1);
  o.ranges.male_offset_half_width_m.y() = -0.1;
  EXPECT_NE(message_of(o).find("male_offset_half_width_m[1]"), std::string::npos);
  o = options_with(1);
  o.output_period_s = 0.0;
  EXPECT_NE(message_of(o).find("output_period_s"), std::string::npos);
  EXPECT_THROW(run_campaign_shard(base, options_with(1), 6, 4), std::invalid_argument);
  EXPECT_THROW(run_campaign_shard(base, options_with(1), -1, 2), std::invalid_argument);
  EXPECT_THROW(run_campaign_shard(base, options_with(1), 0, 0), std::invalid_argument);
  MissionConfig bad = base;
  bad.end_time_s = -1.0;
  EXPECT_THROW(run_campaign(bad, options_with(1)), std::invalid_argument);
  EXPECT_THROW(make_report(CampaignResult{}), std::invalid_argument);
}

TEST(CampaignFiles, WritersReplaceTheFileAtomically) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("trady_campaign_test_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  CampaignResult result;
  result.base = MissionConfig::paper_default();
  result.runs = 1;
  RunRecord r;
  r.outcome = "abort";
  r.abort_cause = "snag, badly";  // a comma: quoted in the CSV
  r.status = "completed";
  result.records.push_back(r);
  const CampaignReport report = make_report(result);
  write_report_markdown(report, dir / "sub" / "report.md", "cmd");
  write_report_json(report, dir / "sub" / "report.json");
  write_runs_csv(result, dir / "sub" / "runs.csv");
  for (const char* name : {"report.md", "report.json", "runs.csv"}) {
    EXPECT_TRUE(fs::is_regular_file(dir / "sub" / name)) << name;
  }
  for (const auto& entry : fs::directory_iterator(dir / "sub")) {
    EXPECT_NE(entry.path().filename().string().front(), '.') << "a temporary was left: " << entry.path();
  }
  std::ifstream csv(dir / "sub" / "runs.csv");
  std::stringstream text;
  text << csv.rdbuf();
  EXPECT_NE(text.str().find("\"snag, badly\""), std::string::npos);
  EXPECT_THROW(write_report_json(report, "/dev/null/report.json"), std::runtime_error);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace trady
