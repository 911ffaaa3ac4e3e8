// The text form of campaign records round-trips exactly (it carries shards between MPI ranks).

#include <gtest/gtest.h>

#include "trady/verification/run_record_codec.hpp"

namespace trady {
namespace {

TEST(RunRecordCodec, RoundTripsACampaignExactly) {
  CampaignOptions o;
  o.runs = 3;
  o.seed = 5;
  o.jobs = 1;
  const CampaignResult r = run_campaign(MissionConfig::paper_default(), o);
  const std::string text = encode_records(r.records);
  const std::vector<RunRecord> back = decode_records(text);
  ASSERT_EQ(back.size(), r.records.size());
  EXPECT_EQ(encode_records(back), text);
  for (std::size_t i = 0; i < back.size(); ++i) {
    EXPECT_EQ(back[i].index, r.records[i].index);
    EXPECT_EQ(back[i].seed, r.records[i].seed);
    EXPECT_EQ(back[i].outcome, r.records[i].outcome);
    EXPECT_EQ(back[i].docking_duration_s, r.records[i].docking_duration_s);
    EXPECT_EQ(back[i].parameters.male_efficiency, r.records[i].parameters.male_efficiency);
  }
}

TEST(RunRecordCodec, RejectsMalformedLinesNamingThem) {
  try {
    (void)decode_records("1\t2\tthree\n");
    FAIL() << "a malformed line must be rejected";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("line 1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace trady
