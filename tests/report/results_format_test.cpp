// The two results.csv formats (docs/report.md, "Inputs"): format 1 reads
// without the statistics columns, format 2 requires them, campaign.json must
// name a known format.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "model/error.hpp"
#include "report/results.hpp"

namespace teamtask::report {
namespace {

using ::testing::HasSubstr;

const std::string kV1Header =
    "instance,family,agents,tasks,max_bundle,seed,fuel_model,network,diameter,method,options,"
    "status,objective,bound,reference,reference_kind,gap,runtime_s,rounds,messages,bytes,verified";
const std::string kV1Row = "a,uniform,2,4,2,1,constant,full,1,exact,,optimal,10,10,10,optimum,0,0.5,,,,yes";

TEST(ResultsFormat, Version1ReadsWithoutTheStatisticsColumns) {
  const auto rows = parse_results(kV1Header + "\n" + kV1Row + "\n", "r.csv");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].score, "exponential");
  EXPECT_FALSE(rows[0].lp_bound.has_value());
  EXPECT_FALSE(rows[0].repairs.has_value());
}

TEST(ResultsFormat, Version2RequiresAndReadsTheStatisticsColumns) {
  EXPECT_THROW(parse_results(kV1Header + "\n" + kV1Row + "\n", "r.csv", ResultsFormat::v2),
               InputError);
  const std::string text = kV1Header + ",score,lp_bound,cg_rounds,labels,repairs,stats\n" + kV1Row +
                           ",exponential,10.5,3,538,,root_columns=49\n";
  const auto rows = parse_results(text, "r.csv", ResultsFormat::v2);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_DOUBLE_EQ(*rows[0].lp_bound, 10.5);
  EXPECT_DOUBLE_EQ(*rows[0].cg_rounds, 3.0);
  EXPECT_DOUBLE_EQ(*rows[0].labels, 538.0);
  EXPECT_FALSE(rows[0].repairs.has_value());
  EXPECT_EQ(rows[0].stats, "root_columns=49");
}

TEST(ResultsFormat, Version3RequiresItsFormatOnEveryRow) {
  const std::string v2 = kV1Header + ",score,lp_bound,cg_rounds,labels,repairs,stats";
  const std::string v2_row = kV1Row + ",exponential,10.5,3,538,,root_columns=49";
  // A format-2 file is not format 3: the three columns are missing.
  EXPECT_THROW(parse_results(v2 + "\n" + v2_row + "\n", "r.csv", ResultsFormat::v3), InputError);
  const std::string v3 = v2 + ",reason,format,teamtask_version\n";
  const auto rows = parse_results(v3 + v2_row + ",,teamtask-results/3,0.1.0\n", "r.csv", ResultsFormat::v3);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_DOUBLE_EQ(*rows[0].lp_bound, 10.5);
  // A row naming another format contradicts campaign.json.
  try {
    parse_results(v3 + v2_row + ",,teamtask-results/2,0.1.0\n", "r.csv", ResultsFormat::v3);
    ADD_FAILURE() << "accepted a format-2 row in a format-3 file";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("format"));
  }
}

TEST(ResultsFormat, Version4RequiresAndReadsMovingTasks) {
  const std::string v3 = kV1Header + ",score,lp_bound,cg_rounds,labels,repairs,stats,reason";
  const std::string row = kV1Row + ",exponential,10.5,3,538,,,";
  // A format-3 file is not format 4: moving_tasks is missing.
  EXPECT_THROW(parse_results(v3 + ",format,teamtask_version\n" + row + ",teamtask-results/3,0.1.0\n",
                             "r.csv", ResultsFormat::v4),
               InputError);
  // Format 3 reads as no moving task (its campaigns could not generate any).
  const auto old = parse_results(v3 + ",format,teamtask_version\n" + row + ",teamtask-results/3,0.1.0\n",
                                 "r.csv", ResultsFormat::v3);
  ASSERT_EQ(old.size(), 1u);
  EXPECT_EQ(old[0].moving_tasks, 0);
  const std::string v4 = v3 + ",moving_tasks,format,teamtask_version\n";
  const auto rows = parse_results(v4 + row + ",3,teamtask-results/4,0.1.0\n", "r.csv", ResultsFormat::v4);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].moving_tasks, 3);
  for (const char* bad : {",,teamtask-results/4", ",-1,teamtask-results/4", ",5,teamtask-results/4",
                          ",2,teamtask-results/3"}) {
    try {
      parse_results(v4 + row + bad + ",0.1.0\n", "r.csv", ResultsFormat::v4);
      ADD_FAILURE() << "accepted " << bad;
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr("r.csv:2:")) << bad;
    }
  }
  try {
    parse_results(v4 + row + ",5,teamtask-results/4,0.1.0\n", "r.csv", ResultsFormat::v4);
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("at most the row's 4 tasks, got 5"));
  }
}

TEST(ResultsFormat, CampaignJsonMustNameAKnownFormat) {
  EXPECT_EQ(parse_results_format(R"({"format": "teamtask-results/1"})", "c.json"), ResultsFormat::v1);
  EXPECT_EQ(parse_results_format(R"({"format": "teamtask-results/2", "runs": []})", "c.json"),
            ResultsFormat::v2);
  EXPECT_EQ(parse_results_format(R"({"format": "teamtask-results/3", "runs": []})", "c.json"),
            ResultsFormat::v3);
  EXPECT_EQ(parse_results_format(R"({"format": "teamtask-results/4", "runs": []})", "c.json"),
            ResultsFormat::v4);
  for (const char* bad : {R"({"format": "teamtask-results/5"})", "{}", "[1]", "not json"}) {
    try {
      parse_results_format(bad, "c.json");
      ADD_FAILURE() << "accepted " << bad;
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr("c.json: "));
    }
  }
}

}  // namespace
}  // namespace teamtask::report
