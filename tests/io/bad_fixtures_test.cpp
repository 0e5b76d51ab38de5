// One test per broken fixture in tests/data/bad (each a near-copy of
// tests/data/good/small.json with exactly one defect): reading it throws one
// InputError naming the file and the JSON path of the defect.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "io/json_io.hpp"
#include "model/error.hpp"

namespace teamtask {
namespace {

struct BadFixture {
  std::string defect;  ///< file name without ".json"
  std::string path;    ///< JSON path the message must name (or "invalid JSON at byte")
};

const std::vector<BadFixture>& fixtures() {
  static const std::vector<BadFixture> list{
      {"malformed_json", "invalid JSON at byte"},
      {"truncated_json", "invalid JSON at byte"},
      {"wrong_format_tag", "format"},
      {"missing_field", "tasks[3].end"},
      {"mistyped_field", "tasks[2].end"},
      {"duplicate_agent_id", "agents[2].id"},
      {"duplicate_task_id", "tasks[4].id"},
      {"negative_velocity", "agents[1].velocity"},
      {"zero_velocity", "agents[0].velocity"},
      {"start_after_end", "tasks[1].end"},
      {"max_bundle_zero", "max_bundle"},
      {"edge_unknown_agent", "network.edges[1][1]"},
      {"unknown_top_level_key", "colour"},
      {"negative_value", "tasks[5].value"},
      {"negative_duration", "tasks[0].duration"},
      {"bad_fuel_model", "fuel_model"},
      {"partial_task_velocity", "tasks[4].vy"},
      {"self_loop_edge", "network.edges[1]"},
      {"non_integer_id", "tasks[1].id"},
      {"negative_fuel", "agents[1].fuel"},
      {"negative_discount", "tasks[3].discount"},
      {"unknown_agent_key", "agents[0].speed"},
      {"duplicate_json_key", "tasks[2].value"},
      {"bad_network_kind", "network.kind"},
      {"mistyped_return_by", "agents[1].return_by"},
      {"bad_score_kind", "tasks[2].score.kind"},
      {"revisit_zero_width", "tasks[1].score.peaks[0].width"},
      {"piecewise_unsorted", "tasks[4].score.points[2][0]"},
      {"score_unknown_key", "tasks[0].score.floor"},
      {"revisit_bad_shape", "tasks[5].score.shape"},
  };
  return list;
}

const std::string kBadDir = std::string(TEAMTASK_TEST_DATA) + "/bad/";

class BadFixtureTest : public ::testing::TestWithParam<BadFixture> {};

TEST_P(BadFixtureTest, IsRejectedNamingFileAndPath) {
  const BadFixture& f = GetParam();
  const std::string file = kBadDir + f.defect + ".json";
  ASSERT_TRUE(std::filesystem::exists(file)) << file;
  try {
    (void)io::read_problem(file);
    FAIL() << "no error for " << file;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(file + ": ", 0), 0u) << msg;
    // The path is a whole message component, not part of a longer path.
    const bool syntax = f.path.starts_with("invalid JSON");
    const std::string component = syntax ? ": " + f.path + " " : ": " + f.path + ": expected ";
    EXPECT_NE(msg.find(component), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;
  }
}

INSTANTIATE_TEST_SUITE_P(Defects, BadFixtureTest, ::testing::ValuesIn(fixtures()),
                         [](const ::testing::TestParamInfo<BadFixture>& param_info) {
                           return param_info.param.defect;
                         });

// EXPECTED.tsv drives the CLI tests: it must list exactly these fixtures.
TEST(BadFixtureIndex, ExpectedTsvMatchesFixtureTable) {
  std::ifstream in(kBadDir + "EXPECTED.tsv");
  ASSERT_TRUE(in) << "missing EXPECTED.tsv";
  std::vector<std::pair<std::string, std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    const auto tab = line.find('\t');
    ASSERT_NE(tab, std::string::npos) << line;
    rows.emplace_back(line.substr(0, tab), line.substr(tab + 1));
  }
  ASSERT_EQ(rows.size(), fixtures().size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    EXPECT_EQ(rows[k].first, fixtures()[k].defect + ".json");
    EXPECT_EQ(rows[k].second, fixtures()[k].path);
  }
}

TEST(BadFixtureIndex, EveryFixtureFileIsListed) {
  std::set<std::string> listed;
  for (const BadFixture& f : fixtures()) listed.insert(f.defect + ".json");
  for (const auto& entry : std::filesystem::directory_iterator(kBadDir)) {
    if (entry.path().extension() == ".json") {
      EXPECT_TRUE(listed.contains(entry.path().filename().string())) << entry.path();
    }
  }
}

// The base of the fixtures is valid, so each fixture's error is its own defect.
TEST(BadFixtureIndex, BaseInstanceIsValid) {
  EXPECT_NO_THROW((void)io::read_problem(std::string(TEAMTASK_TEST_DATA) + "/good/small.json"));
}

}  // namespace
}  // namespace teamtask
