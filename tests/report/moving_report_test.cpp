// The report's "Moving targets" section (docs/report.md) on a synthetic
// teamtask-results/4 folder: the per-method gaps with and without moving
// targets as computed here, the failed moving rows counted as left out, the
// plot, and no section when no row has moving targets.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "report/moving.hpp"
#include "report/report.hpp"

namespace teamtask::report {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

const MethodOrder kOrder = {"exact", "lp-bound", "assignment", "sga", "cbba", "cnp"};

std::string slurp(const fs::path& file) {
  std::ifstream in(file);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

std::string percent(double gap) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f%%", gap * 100.0);
  return buffer;
}

struct Gaps {
  std::vector<double> still, moving;
  std::map<int, double> still_by_seed, moving_by_seed;
  int moving_errors = 0;
};

class MovingReportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (std::system("gnuplot --version > /dev/null 2>&1") != 0) GTEST_SKIP() << "gnuplot not on PATH";
    std::string pattern = (fs::temp_directory_path() / "teamtask-moving-report-XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }

  /// Static and moving instances (12 tasks, 0 or 6 moving); exact proves
  /// every optimum; cnp fails on the moving ones when `cnp_fails_moving`.
  void write(bool with_moving, bool cnp_fails_moving) {
    std::ofstream(dir_ / "campaign.json") << R"({"format": "teamtask-results/4", "runs": []})";
    std::ofstream out(dir_ / "results.csv");
    out << "instance,family,agents,tasks,max_bundle,seed,fuel_model,network,diameter,method,options,"
           "status,objective,bound,reference,reference_kind,gap,runtime_s,rounds,messages,bytes,"
           "verified,score,lp_bound,cg_rounds,labels,repairs,stats,reason,moving_tasks,format,"
           "teamtask_version\n";
    int k = 0;
    for (const int moving : {0, 6}) {
      if (moving > 0 && !with_moving) continue;
      for (const int seed : {1, 2, 3}) {
        const std::string instance = "uniform-a4-t12-s" + std::to_string(seed) + (moving ? "-mv0.5" : "");
        const double reference = 100.0 + seed;
        for (const std::string method : {"exact", "sga", "cnp"}) {
          const bool exact = method == "exact";
          const bool fails = method == "cnp" && moving > 0 && cnp_fails_moving;
          // Moving instances get larger gaps, so that the two sides differ.
          const double gap = exact ? 0.0 : 0.01 * ((k++ % 5) + 1) * (moving ? 3.0 : 1.0);
          char line[640];
          if (fails) {
            ++gaps_[method].moving_errors;
            std::snprintf(line, sizeof line,
                          "%s,uniform,4,12,3,%d,constant,full,1,%s,,error,,,%.12g,optimum,,0.01,,,,no,"
                          "exponential,,,,,,%s refuses moving targets,%d,teamtask-results/4,0.1.0\n",
                          instance.c_str(), seed, method.c_str(), reference, method.c_str(), moving);
          } else {
            (moving ? gaps_[method].moving : gaps_[method].still).push_back(gap);
            (moving ? gaps_[method].moving_by_seed : gaps_[method].still_by_seed)[seed] = gap;
            std::snprintf(line, sizeof line,
                          "%s,uniform,4,12,3,%d,constant,full,1,%s,,%s,%.12g,%s,%.12g,optimum,%.12g,"
                          "0.01,,,,yes,exponential,,,,,,,%d,teamtask-results/4,0.1.0\n",
                          instance.c_str(), seed, method.c_str(), exact ? "optimal" : "converged",
                          reference * (1.0 - gap), exact ? std::to_string(reference).c_str() : "",
                          reference, gap, moving);
          }
          out << line;
        }
      }
    }
  }

  fs::path dir_;
  std::map<std::string, Gaps> gaps_;
};

double mean_of(const std::vector<double>& v) {
  double sum = 0.0;
  for (const double x : v) sum += x;
  return sum / static_cast<double>(v.size());
}

double worst_of(const std::vector<double>& v) {
  double w = v.front();
  for (const double x : v) w = std::max(w, x);
  return w;
}

TEST_F(MovingReportTest, SectionShowsEachMethodsGapsWithAndWithoutMovingTargets) {
  write(true, true);
  const ReportFiles files = write_report({.dir = dir_.string(), .title = "", .method_order = kOrder});
  const std::string md = slurp(files.markdown);
  EXPECT_THAT(md, HasSubstr("## Moving targets"));
  for (const std::string method : {"exact", "sga", "cnp"}) {
    const Gaps& g = gaps_[method];
    std::string row = "| " + method + " | " + std::to_string(g.still.size()) + " (" +
                      std::to_string(g.still.size()) + " / 0) | " + percent(mean_of(g.still)) + " | " +
                      percent(worst_of(g.still)) + " | ";
    if (g.moving.empty()) {
      row += "0 (0 / 0) | – | – | 0 | – | ";
    } else {
      std::vector<double> changes;
      for (const auto& [seed, gap] : g.moving_by_seed) changes.push_back(gap - g.still_by_seed.at(seed));
      row += std::to_string(g.moving.size()) + " (" + std::to_string(g.moving.size()) + " / 0) | " +
             percent(mean_of(g.moving)) + " | " + percent(worst_of(g.moving)) + " | " +
             std::to_string(changes.size()) + " | " + percent(mean_of(changes)) + " | ";
    }
    row += std::to_string(g.moving_errors) + " |";
    EXPECT_THAT(md, HasSubstr(row)) << method;
  }
  EXPECT_EQ(gaps_["cnp"].moving_errors, 3);
  EXPECT_THAT(md, HasSubstr("(report_plots/gap_moving.svg)"));
  EXPECT_TRUE(fs::is_regular_file(dir_ / "report_plots" / "gap_moving.svg"));
  const std::string html = slurp(files.html);
  EXPECT_THAT(html, HasSubstr("Moving targets"));
  // Gap distribution, gap vs size, runtime (no CBBA rounds, no messages) and the moving one.
  EXPECT_EQ(files.plots, 4u);
}

TEST_F(MovingReportTest, NoSectionWithoutMovingTargets) {
  write(false, false);
  const ReportFiles files = write_report({.dir = dir_.string(), .title = "", .method_order = kOrder});
  const std::string md = slurp(files.markdown);
  EXPECT_THAT(md, Not(HasSubstr("Moving targets")));
  EXPECT_THAT(md, Not(HasSubstr("gap_moving")));
  EXPECT_EQ(files.plots, 3u);
  EXPECT_FALSE(fs::exists(dir_ / "report_plots" / "gap_moving.svg"));
}

TEST(MovingTable, StaticTwinIsTheNameWithoutTheMovingPart) {
  EXPECT_EQ(static_twin_name("uniform-a4-t12-s1-mv0.5-L3-constant-full"), "uniform-a4-t12-s1-L3-constant-full");
  EXPECT_EQ(static_twin_name("uniform-a4-t12-s1-mv1-ts1.5-4-L3-path-range_3000"),
            "uniform-a4-t12-s1-L3-path-range_3000");
  EXPECT_EQ(static_twin_name("uniform-a4-t12-s1-mit-linear-mv0.25"), "uniform-a4-t12-s1-mit-linear");
  EXPECT_EQ(static_twin_name("uniform-a4-t12-s1-L3-constant-full"), "uniform-a4-t12-s1-L3-constant-full");
}

TEST(MovingTable, NulloptWithoutMovingRows) {
  ResultRow row;
  row.key = {.method = "sga", .options = ""};
  row.verified = true;
  row.gap = 0.1;
  row.reference = 1.0;
  row.reference_kind = ReferenceKind::optimum;
  const std::vector<ResultRow> rows = {row};
  EXPECT_FALSE(has_moving_rows(rows));
  EXPECT_FALSE(moving_table(rows, summarise(rows, kOrder)).has_value());
  std::vector<ResultRow> with = rows;
  with.push_back(row);
  with.back().moving_tasks = 2;
  with.back().gap = 0.3;
  const auto table = moving_table(with, summarise(with, kOrder));
  ASSERT_TRUE(table.has_value());
  ASSERT_EQ(table->rows.size(), 1u);
  EXPECT_EQ(table->rows[0][1], "1 (1 / 0)");
  EXPECT_EQ(table->rows[0][2], "10.00%");
  EXPECT_EQ(table->rows[0][5], "30.00%");
}

}  // namespace
}  // namespace teamtask::report
