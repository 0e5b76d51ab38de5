// results.csv as the campaign writes it (cli/campaign/results.hpp) and the
// summary it prints (cli/campaign/summary.hpp): unverified rows have no gap
// and count in no statistic, a negative worst gap is shown as it is, and the
// statistics columns carry the solvers' stats.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>

#include "cli/campaign/results.hpp"
#include "cli/campaign/summary.hpp"
#include "teamtask/version.hpp"

namespace teamtask::cli::campaign {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

Row make(std::size_t job, const std::string& instance, const std::string& method,
         double objective, bool verified = true) {
  return Row{.job = job,
             .instance = instance,
             .family = "uniform",
             .score = "exponential",
             .fuel_model = "constant",
             .network = "full",
             .method = method,
             .status = method == "exact" ? "optimal" : "converged",
             .agents = 2,
             .tasks = 4,
             .max_bundle = 2,
             .diameter = 1,
             .seed = 1,
             .objective = objective,
             .runtime_s = 0.25,
             .verified = verified};
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

/// The field `column` of data line `k` (1-based, after the header).
std::string field(const std::string& csv, std::size_t k, const std::string& column) {
  const std::vector<std::string> all = lines(csv);
  auto split = [](const std::string& line) {
    std::vector<std::string> f;
    std::string cell;
    std::istringstream in(line);
    while (std::getline(in, cell, ',')) f.push_back(cell);
    if (!line.empty() && line.back() == ',') f.emplace_back();
    return f;
  };
  const std::vector<std::string> header = split(all.at(0));
  const std::vector<std::string> row = split(all.at(k));
  EXPECT_EQ(row.size(), header.size());
  for (std::size_t c = 0; c < header.size(); ++c) {
    if (header[c] == column) return row.at(c);
  }
  ADD_FAILURE() << "no column " << column;
  return "";
}

TEST(CampaignResults, UnverifiedRowHasNoGapAndIsNoReference) {
  const std::string csv = results_csv({make(0, "a", "exact", 10.0, /*verified=*/false),
                                       make(1, "a", "sga", 9.0), make(2, "a", "cbba", 12.0, false)});
  EXPECT_EQ(field(csv, 1, "reference_kind"), "none");  // the unverified optimum proves nothing
  EXPECT_EQ(field(csv, 2, "gap"), "");
  EXPECT_EQ(field(csv, 3, "verified"), "no");
  EXPECT_EQ(field(csv, 3, "gap"), "");
}

TEST(CampaignResults, StatisticsColumnsCarryTheSolversStats) {
  Row exact = make(0, "a", "exact", 10.0);
  exact.extra = {{"lp_bound", 10.5}, {"cg_rounds", 3}, {"labels", 538},
                 {"root_columns", 49}, {"time_root_s", 0.125}};
  Row cbba = make(1, "a", "cbba", 9.0);
  cbba.extra = {{"repairs", 2}, {"decisions", 17}};
  const std::string csv = results_csv({exact, cbba});
  EXPECT_EQ(lines(csv).at(0).substr(lines(csv).at(0).find(",score")),
            ",score,lp_bound,cg_rounds,labels,repairs,stats,reason,moving_tasks,format,teamtask_version");
  EXPECT_EQ(field(csv, 1, "lp_bound"), "10.5");
  EXPECT_EQ(field(csv, 1, "cg_rounds"), "3");
  EXPECT_EQ(field(csv, 1, "labels"), "538");
  EXPECT_EQ(field(csv, 1, "repairs"), "");
  // Wall-clock entries (*_s) stay out: results.csv differs between runs in runtime_s only.
  EXPECT_EQ(field(csv, 1, "stats"), "root_columns=49");
  EXPECT_EQ(field(csv, 2, "repairs"), "2");
  EXPECT_EQ(field(csv, 2, "lp_bound"), "");
  EXPECT_EQ(field(csv, 2, "stats"), "decisions=17");
}

TEST(CampaignResults, EveryRowNamesTheFormatAndTheVersion) {
  // docs/campaign.md: a results.csv without its campaign.json still says what it is.
  const std::string csv = results_csv({make(0, "a", "exact", 10.0), make(1, "a", "sga", 9.0)});
  for (const std::size_t row : {1u, 2u}) {
    EXPECT_EQ(field(csv, row, "format"), "teamtask-results/4");
    EXPECT_EQ(field(csv, row, "teamtask_version"), kVersion);
  }
}

TEST(CampaignResults, MovingTasksColumnCountsTheInstancesMovingTasks) {
  Row moving = make(1, "a-mv0.5", "sga", 9.0);
  moving.moving_tasks = 2;
  const std::string csv = results_csv({make(0, "a", "sga", 10.0), moving});
  EXPECT_EQ(field(csv, 1, "moving_tasks"), "0");
  EXPECT_EQ(field(csv, 2, "moving_tasks"), "2");
}

TEST(CampaignSummary, UnverifiedRowsEnterNoMean) {
  const std::string csv = results_csv({make(0, "a", "exact", 10.0), make(1, "a", "sga", 9.0),
                                       make(2, "b", "exact", 10.0), make(3, "b", "sga", 5.0, false)});
  const std::string table = summary_table(csv, "results.csv");
  // sga: one gap, 10%; the unverified 50% row is left out.
  EXPECT_THAT(table, HasSubstr("10.00%     10.00%"));
  EXPECT_THAT(table, Not(HasSubstr("30.00%")));
  EXPECT_THAT(table, HasSubstr("1/2"));  // verified
  const std::vector<report::Finding> findings = audit_findings(csv, "results.csv");
  ASSERT_EQ(findings.size(), 1u);
  EXPECT_EQ(findings[0].instance, "b");
  EXPECT_EQ(findings[0].kind, report::FindingKind::unverified);
}

TEST(CampaignSummary, WorstGapOfNegativeGapsIsTheLargestOfThem) {
  // Written by hand: results_csv would never give these, a stale or edited file may.
  const std::string header = results_header();
  std::string csv = header + "\n";
  for (const char* gap : {"-0.2", "-0.1"}) {
    csv += std::string("a,uniform,2,4,2,1,constant,full,1,sga,,converged,11,,10,optimum,") + gap +
           ",0.25,,,,yes,exponential,,,,,,,0,teamtask-results/4,0.1.0\n";
  }
  const std::string table = summary_table(csv, "results.csv");
  EXPECT_THAT(table, HasSubstr("-15.00%    -10.00%"));
}

TEST(CampaignSummary, NoGapsShowDashes) {
  const std::string csv = results_csv({make(0, "a", "sga", 9.0)});  // no reference at all
  const std::vector<std::string> table = lines(summary_table(csv, "results.csv"));
  ASSERT_EQ(table.size(), 2u);
  EXPECT_THAT(table[1], HasSubstr("sga"));
  EXPECT_THAT(table[1], HasSubstr("          -          -"));
}

TEST(CampaignSummary, ObjectiveAboveTheOptimumIsAFinding) {
  const std::string csv = results_csv({make(0, "a", "exact", 1.0), make(1, "a", "sga", 1.000005)});
  const std::vector<report::Finding> findings = audit_findings(csv, "results.csv");
  ASSERT_EQ(findings.size(), 1u);
  EXPECT_EQ(findings[0].kind, report::FindingKind::above_optimum);
  EXPECT_THAT(findings[0].message, HasSubstr("1.000005"));
  EXPECT_THAT(findings[0].message, HasSubstr("optimum 1 proved by exact"));
}

}  // namespace
}  // namespace teamtask::cli::campaign

namespace teamtask::cli::campaign {
namespace {

TEST(CampaignResults, AFailedJobIsAnErrorRowWithItsReason) {
  Row failed = make(1, "a", "my-method", 0.0, false);
  failed.status = kErrorStatus;
  failed.reason = "external command 'prog, v2': exited with status 3; its stderr ends: bad\nworse";
  failed.options = "command=prog {instance},{out}";
  const std::string csv = results_csv({make(0, "a", "exact", 10.0), failed});
  EXPECT_EQ(field(csv, 2, "status"), "error");
  EXPECT_EQ(field(csv, 2, "objective"), "");  // no solution, no objective
  EXPECT_EQ(field(csv, 2, "gap"), "");
  EXPECT_EQ(field(csv, 2, "verified"), "no");
  // No quoting in results.csv: commas and line breaks cannot break the row.
  EXPECT_EQ(field(csv, 2, "reason"),
            "external command 'prog; v2': exited with status 3; its stderr ends: bad | worse");
  EXPECT_EQ(field(csv, 2, "options"), "command=prog {instance};{out}");
  EXPECT_EQ(field(csv, 1, "reason"), "");
  // The audit reads it back: the failure, with its reason, left out of every statistic.
  const std::vector<report::Finding> findings = audit_findings(csv, "results.csv");
  ASSERT_EQ(findings.size(), 1u);
  EXPECT_EQ(findings[0].kind, report::FindingKind::unverified);
  EXPECT_THAT(findings[0].message, HasSubstr("a: my-method[command=prog {instance};{out}] (line 3): the job failed (external command 'prog; v2'"));
  const std::string table = summary_table(csv, "results.csv");
  EXPECT_THAT(table, HasSubstr("my-method"));
}

}  // namespace
}  // namespace teamtask::cli::campaign
