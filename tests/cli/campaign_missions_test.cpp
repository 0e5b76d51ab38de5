// Mission jobs of a campaign (docs/campaign.md "Missions"): the `missions`
// preset covers every scenario family and planner, a reduced campaign's rows
// never beat their clairvoyant bound, each run's reward curve ends at its
// credited reward, a rerun keeps every finished row, a reward above a bound
// is a finding, and the report draws the "Missions" section.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "cli/campaign/config.hpp"
#include "cli/campaign/missions.hpp"
#include "cli/campaign/runner.hpp"
#include "instances/scenarios.hpp"
#include "io/json_io.hpp"
#include "mission/simulator.hpp"
#include "model/error.hpp"
#include "report/missions.hpp"
#include "report/report.hpp"

namespace teamtask::cli::campaign {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

/// Three families at a size whose bounds are proved in well under a second.
constexpr const char* kReduced = R"({
  "format": "teamtask-campaign/1",
  "name": "missions-reduced",
  "missions": [
    {"family": ["search-rescue", "attrition"], "agents": 4, "tasks": 10, "seeds": [1],
     "bound_time_limit": 10},
    {"family": "tethered", "agents": 5, "seeds": [2], "bound_time_limit": 10}
  ]
})";
constexpr std::size_t kReducedScenarios = 3;

class TempDir {
 public:
  TempDir() {
    char pattern[] = "/tmp/teamtask-missions-XXXXXX";
    path_ = ::mkdtemp(pattern);
  }
  ~TempDir() { fs::remove_all(path_); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

std::vector<report::MissionRow> run(const std::string& dir, Outcome* outcome = nullptr) {
  const Config config = parse_config(kReduced, "reduced");
  const Outcome o =
      run_campaign(config, {.out_dir = dir, .jobs = 2, .quiet = true, .config_json = kReduced});
  if (outcome) *outcome = o;
  return report::read_missions(dir);
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

TEST(MissionsPreset, EveryFamilyTimesEveryPlannerWithOneBoundPerScenario) {
  const Config config = preset("missions");
  const std::vector<MissionScenario> scenarios = expand_mission_scenarios(config, "unused");
  const std::vector<MissionJob> jobs = expand_mission_jobs(scenarios, "unused");
  std::set<std::string> families;
  for (const MissionScenario& s : scenarios) families.insert(s.family);
  const std::vector<std::string> all = instances::scenario_family_names();
  EXPECT_EQ(families, std::set<std::string>(all.begin(), all.end()));
  std::size_t bounds = 0, runs = 0;
  for (const MissionJob& j : jobs) (j.is_bound() ? bounds : runs) += 1;
  EXPECT_EQ(bounds, scenarios.size());
  EXPECT_EQ(runs, scenarios.size() * mission::planner_names().size());
  for (const MissionScenario& s : scenarios) {
    SCOPED_TRACE(s.scenario.name());
    EXPECT_EQ(s.planners, mission::planner_names());
    EXPECT_GT(s.bound_time_limit, 0.0);
    const Problem& p = s.scenario.instance();
    if (s.family == "tethered") {
      EXPECT_EQ(p.num_agents(), 7);
      EXPECT_EQ(p.num_tasks(), 7);
    } else {
      EXPECT_EQ(p.num_agents(), 8);
      EXPECT_EQ(p.num_tasks(), 30);
    }
  }
}

// The whole preset (docs/campaign.md "Missions"): every run finishes, every
// bound is proved optimal well within its 30 s (so missions.csv does not
// depend on the machine beyond the runtime columns), and no reward beats it.
TEST(MissionsPreset, RunsWithEveryBoundProvedAndNeverBeaten) {
  TempDir dir;
  const Config config = preset("missions");
  const Outcome outcome = run_campaign(config, {.out_dir = dir.path(),
                                                .jobs = 2,
                                                .quiet = true,
                                                .preset = "missions",
                                                .config_json = preset_text("missions")});
  EXPECT_EQ(outcome.failed, 0);
  EXPECT_TRUE(outcome.mission_findings.empty());
  const std::vector<report::MissionRow> rows = report::read_missions(dir.path());
  EXPECT_EQ(rows.size(),
            instances::scenario_family_names().size() * 2 * mission::planner_names().size());
  for (const report::MissionRow& r : rows) {
    SCOPED_TRACE(r.scenario + " " + r.planner);
    ASSERT_EQ(r.status, "ok");
    EXPECT_EQ(r.bound_status, "optimal");
    ASSERT_TRUE(r.bound && r.reward);
    EXPECT_LE(*r.reward, *r.bound + 1e-6 * std::max(1.0, std::abs(*r.bound)));
  }
}

TEST(MissionsConfig, BadBlocksNameTheirJsonPath) {
  auto error_of = [](const std::string& block) {
    try {
      parse_config(R"({"format": "teamtask-campaign/1", "missions": [)" + block + "]}", "c.json");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(error_of(R"({"family": "nowhere", "agents": 4, "tasks": 8, "seeds": [1]})"),
              HasSubstr("c.json: missions[0].family: expected a scenario family"));
  EXPECT_THAT(
      error_of(
          R"({"family": "pop-up", "agents": 4, "tasks": 8, "seeds": [1], "planners": ["psychic"]})"),
      HasSubstr("missions[0].planners[0]: expected one of static"));
  EXPECT_THAT(
      error_of(
          R"({"family": "pop-up", "agents": 4, "tasks": 8, "seeds": [1], "bound_time_limit": -1})"),
      HasSubstr("missions[0].bound_time_limit: expected seconds in [0, 1e9]"));
  EXPECT_THAT(error_of(R"({"family": "pop-up", "agents": 4, "seeds": [1]})"),
              HasSubstr("missions[0].tasks"));
  EXPECT_THAT(error_of(R"({"family": "pop-up", "agents": 4, "tasks": 8, "seeds": [1], "fuel": 1})"),
              HasSubstr("missions[0].fuel: expected one of"));
  EXPECT_THAT(
      error_of(R"({"family": "tethered", "agents": 4, "tasks": 9, "seeds": [1]})"),
      HasSubstr("c.json: missions[0]: expected a scenario the generator accepts (tethered, 4 "
                "UAVs, 9 targets)"));
}

TEST(MissionsCampaign, RowsNeverBeatTheBoundAndCurvesEndAtTheCreditedReward) {
  TempDir dir;
  Outcome outcome;
  const std::vector<report::MissionRow> rows = run(dir.path(), &outcome);
  EXPECT_EQ(outcome.failed, 0);
  EXPECT_TRUE(outcome.mission_findings.empty());
  EXPECT_FALSE(fs::exists(fs::path(dir.path()) / "results.csv"))
      << "a missions-only campaign has no instance rows";
  ASSERT_EQ(rows.size(), kReducedScenarios * mission::planner_names().size());
  std::size_t bounded = 0;
  for (const report::MissionRow& r : rows) {
    SCOPED_TRACE(r.scenario + " " + r.planner);
    ASSERT_EQ(r.status, "ok");
    ASSERT_TRUE(r.reward && r.service_reward && r.curve);
    if (r.bound) {
      ++bounded;
      // docs/scenario.md "The clairvoyant bound": no planner beats it.
      EXPECT_LE(*r.reward, *r.bound + 1e-6 * std::max(1.0, std::abs(*r.bound)));
      ASSERT_TRUE(r.gap);
      EXPECT_DOUBLE_EQ(*r.gap, *r.bound - *r.reward);
    }
    const double last = r.curve->reward.empty() ? 0.0 : r.curve->reward.back();
    EXPECT_NEAR(last, *r.service_reward, 1e-9 * std::max(1.0, std::abs(last)));
    EXPECT_TRUE(std::is_sorted(r.curve->reward.begin(), r.curve->reward.end()))
        << "rewards are non-negative";
  }
  EXPECT_EQ(bounded, rows.size()) << "every scenario of this size has a proved bound";
}

TEST(MissionsCampaign, RerunKeepsFinishedRowsAndRunsOnlyTheMissingJob) {
  TempDir dir;
  run(dir.path());
  const fs::path csv = fs::path(dir.path()) / "missions.csv";
  const std::vector<std::string> before = lines_of(io::read_file(csv.string()));
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(fs::path(dir.path()) / "missions"))
    files.push_back(e.path());
  std::sort(files.begin(), files.end());
  ASSERT_EQ(files.size(), kReducedScenarios * (1 + mission::planner_names().size()));
  std::map<fs::path, std::string> contents;
  for (const fs::path& f : files) contents[f] = io::read_file(f.string());
  // Remove one run's file: only that job runs again; its bound and every other file stay.
  const auto removed = std::find_if(files.begin(), files.end(), [](const fs::path& f) {
    return f.filename().string().find(".bound.") == std::string::npos;
  });
  ASSERT_NE(removed, files.end());
  fs::remove(*removed);
  // A half-written or foreign record is not a finished job either: run again.
  const auto corrupt = std::find_if(files.begin(), files.end(), [](const fs::path& f) {
    return f.filename().string().find(".bound.") != std::string::npos;
  });
  ASSERT_NE(corrupt, files.end());
  io::write_file_atomic(corrupt->string(), "{\"format\": \"teamtask-mission-bound/1\"");
  run(dir.path());
  for (const fs::path& f : files) {
    ASSERT_TRUE(fs::exists(f)) << f;
    if (f == *corrupt) {
      // Solved again: the same bound, another runtime.
      const auto was = nlohmann::json::parse(contents[f]);
      const auto now = nlohmann::json::parse(io::read_file(f.string()));
      EXPECT_EQ(now.at("bound"), was.at("bound"));
      EXPECT_EQ(now.at("status"), was.at("status"));
    } else if (f != *removed) {
      EXPECT_EQ(io::read_file(f.string()), contents[f]) << f << " was run again";
    }
  }
  // Rows differ in runtime_s (the rerun) and bound_runtime_s (the re-solved scenario's) alone.
  const std::vector<std::string> after = lines_of(io::read_file(csv.string()));
  ASSERT_EQ(after.size(), before.size());
  const auto cells_of = [](const std::string& line) {
    std::vector<std::string> cells;
    std::stringstream in(line);
    for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
    return cells;
  };
  const std::vector<std::string> header = cells_of(before.front());
  const auto column = [&](const char* name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  const std::size_t runtime = column("runtime_s"), bound_runtime = column("bound_runtime_s");
  ASSERT_LT(bound_runtime, header.size());
  auto without_runtimes = [&](const std::string& line) {
    std::vector<std::string> cells = cells_of(line);
    if (cells.size() == header.size()) cells[runtime] = cells[bound_runtime] = "";
    return cells;
  };
  std::size_t changed = 0;
  for (std::size_t k = 0; k < after.size(); ++k) {
    EXPECT_EQ(without_runtimes(after[k]), without_runtimes(before[k])) << "line " << k + 1;
    changed += after[k] != before[k] ? 1 : 0;
  }
  EXPECT_LE(changed, 1 + mission::planner_names().size());
}

TEST(MissionsCampaign, ARewardAboveItsBoundIsAFinding) {
  TempDir dir;
  run(dir.path());
  // Tamper with one bound record: a bound below the runs' rewards.
  fs::path bound_file;
  for (const auto& e : fs::directory_iterator(fs::path(dir.path()) / "missions")) {
    if (e.path().filename().string().find(".bound.json") != std::string::npos)
      bound_file = e.path();
  }
  ASSERT_FALSE(bound_file.empty());
  nlohmann::json doc = nlohmann::json::parse(io::read_file(bound_file.string()));
  doc["bound"] = -1.0;
  io::write_file_atomic(bound_file.string(), doc.dump());
  Outcome outcome;
  run(dir.path(), &outcome);
  ASSERT_FALSE(outcome.mission_findings.empty());
  EXPECT_THAT(outcome.mission_findings.front(), HasSubstr("above the clairvoyant bound -1"));
}

// A job that threw: its row says `error` and why; a failed bound leaves the
// scenario's rows without a bound and says so; the report counts the errors.
TEST(MissionsCsv, FailedRunsAndBoundsAreErrorRowsWithTheirReasons) {
  const Config config = parse_config(kReduced, "reduced");
  const std::vector<MissionScenario> scenarios = expand_mission_scenarios(config, "/out");
  const std::vector<MissionJob> jobs = expand_mission_jobs(scenarios, "/out");
  std::map<std::size_t, MissionOutcome> outcomes;
  std::size_t failed_run = jobs.size();
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    const MissionJob& j = jobs[k];
    if (j.scenario == 0 && j.is_bound()) {
      outcomes[k] = {
          .record = "",
          .failure = MissionFailure{.reason = "exact: out of time, badly", .runtime_s = 1}};
    } else if (j.scenario == 1 && !j.is_bound() && failed_run == jobs.size()) {
      failed_run = k;
      outcomes[k] = {.record = "",
                     .failure = MissionFailure{.reason = "planner threw", .runtime_s = 0.5}};
    } else {
      outcomes[k] = {.record = run_mission_job(scenarios[j.scenario], j), .failure = std::nullopt};
    }
  }
  ASSERT_LT(failed_run, jobs.size());
  std::vector<std::string> findings;
  const std::string csv = missions_csv(scenarios, jobs, outcomes, "/out", &findings);
  EXPECT_TRUE(findings.empty());
  const std::vector<report::MissionRow> rows = report::parse_missions(csv, "missions.csv");
  ASSERT_EQ(rows.size(), kReducedScenarios * mission::planner_names().size());
  std::size_t errors = 0;
  for (const report::MissionRow& r : rows) {
    if (r.scenario == scenarios[0].scenario.name()) {
      EXPECT_EQ(r.bound_status, "error");
      EXPECT_FALSE(r.bound);
      EXPECT_FALSE(r.gap);
    }
    if (r.status == "error") {
      ++errors;
      EXPECT_EQ(r.scenario, scenarios[1].scenario.name());
      EXPECT_FALSE(r.reward);
      EXPECT_TRUE(r.run_file.empty());
      EXPECT_DOUBLE_EQ(r.runtime_s, 0.5);
    }
  }
  EXPECT_EQ(errors, 1U);
  EXPECT_THAT(csv,
              HasSubstr("clairvoyant bound: exact: out of time; badly"));  // ',' is ';' in a cell
  EXPECT_THAT(csv, HasSubstr(",planner threw,"));
  const report::Table table = report::mission_table(rows);
  const auto errors_column =
      std::find(table.header.begin(), table.header.end(), "errors") - table.header.begin();
  std::size_t counted = 0;
  for (const auto& row : table.rows)
    counted += std::stoul(row[static_cast<std::size_t>(errors_column)]);
  EXPECT_EQ(counted, 1U);
}

TEST(MissionsReport, SectionHasTheTableAndOnePlotPerFamilyPlusTheGaps) {
  if (std::system("gnuplot --version > /dev/null 2>&1") != 0) GTEST_SKIP() << "gnuplot not on PATH";
  TempDir dir;
  run(dir.path());
  const report::ReportFiles files = report::write_report({.dir = dir.path()});
  EXPECT_EQ(files.mission_rows, kReducedScenarios * mission::planner_names().size());
  EXPECT_EQ(files.plots, kReducedScenarios + 1);  // three families, one scenario each
  const std::string md = io::read_file(files.markdown);
  EXPECT_THAT(md, HasSubstr("## Missions"));
  EXPECT_THAT(md, HasSubstr("Missions per family and planner"));
  for (const char* family : {"search-rescue", "attrition", "tethered"}) {
    EXPECT_THAT(md, HasSubstr(std::string("Reward over time: ") + family));
  }
  const std::string html = io::read_file(files.html);
  std::size_t svgs = 0;
  for (std::size_t at = html.find("<svg"); at != std::string::npos; at = html.find("<svg", at + 1))
    ++svgs;
  EXPECT_EQ(svgs, kReducedScenarios + 1);
}

}  // namespace
}  // namespace teamtask::cli::campaign
