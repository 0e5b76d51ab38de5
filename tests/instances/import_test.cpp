// Importers of the public orienteering benchmarks (data/benchmarks/README.md).
#include "instances/import.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "model/error.hpp"

namespace teamtask::instances {
namespace {

const std::string kBench = TEAMTASK_BENCHMARKS_DIR;
const std::string kData = INSTANCES_TEST_DATA;

TEST(ImportToptw, C101WithOneVehicle) {
  const Problem p = import_toptw(kBench + "/optw_toptw/c_r_rc_100_100/c101.txt", 1);
  EXPECT_EQ(p.name(), "c101");
  EXPECT_EQ(p.num_tasks(), 100);
  EXPECT_EQ(p.max_bundle(), 100);
  ASSERT_EQ(p.num_agents(), 1);
  const Agent& a = p.agent(0);
  EXPECT_EQ(a.type, "vehicle");
  EXPECT_EQ(a.start, (Point{40.0, 50.0, 0.0}));
  EXPECT_EQ(a.return_by, 1236.0);
  EXPECT_FALSE(a.return_to.has_value());
  EXPECT_EQ(a.velocity, 1.0);
  EXPECT_EQ(a.fuel, 0.0);
  EXPECT_EQ(a.avail, 0.0);
  EXPECT_EQ(p.data().distance, (DistanceRule{.round = Rounding::floor, .decimals = 1}));
  EXPECT_FALSE(p.data().compatibility.has_value());
  // Customer 1: `1 45.00 68.00 90.00 10.00 1 1 1 912 967`.
  const Task& t = p.task(p.task_index(1));
  EXPECT_EQ(t.value, 10.0);
  EXPECT_EQ(t.duration, 90.0);
  EXPECT_EQ(t.start, 912.0);
  EXPECT_EQ(t.end, 967.0);
  EXPECT_EQ(t.discount, 0.0);
  EXPECT_EQ(t.type, "customer");
  EXPECT_EQ(p.task(0).id, 1);
  EXPECT_EQ(p.task(99).id, 100);
  // Depot (40, 50) to customer 1 (45, 68): sqrt(349) = 18.681... -> 18.6.
  EXPECT_EQ(p.distance(a.start, t.pos), 18.6);
}

TEST(ImportToptw, SeveralVehiclesNameAndAgents) {
  const Problem p = import_toptw(kBench + "/optw_toptw/c_r_rc_100_100/c101.txt", 3);
  EXPECT_EQ(p.name(), "c101-m3");
  ASSERT_EQ(p.num_agents(), 3);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(p.agent(i).return_by, 1236.0);
}

TEST(ImportToptw, CordeauFilesKeepTwoDecimals) {
  const Problem p = import_toptw(kBench + "/optw_toptw/pr01_10/pr01.txt", 1);  // CRLF file
  EXPECT_EQ(p.num_tasks(), 48);
  EXPECT_EQ(p.agent(0).return_by, 1000.0);
  EXPECT_EQ(p.data().distance, (DistanceRule{.round = Rounding::floor, .decimals = 2}));
}

TEST(ImportToptw, FiftyCustomerVersionsAreSolomonBased) {
  const Problem p = import_toptw(kBench + "/optw_toptw/c_r_rc_100_50/50_c101.txt", 1);
  EXPECT_EQ(p.num_tasks(), 50);
  EXPECT_EQ(p.data().distance.decimals, 1);
}

TEST(ImportToptw, HeaderSplitDifferentlyAcrossLines) {
  // c204 has "2" on line 1 and "4 100 1 0 700" on line 2.
  const Problem p = import_toptw(kBench + "/optw_toptw/c_r_rc_200_100/c204.txt", 1);
  EXPECT_EQ(p.num_tasks(), 100);
  EXPECT_EQ(p.agent(0).return_by, 3390.0);
}

TEST(ImportToptw, EveryPublicFileImports) {
  int files = 0;
  for (const auto& entry :
       std::filesystem::recursive_directory_iterator(kBench + "/optw_toptw")) {
    if (entry.path().extension() != ".txt" || entry.path().filename() == "TOPTW_format.txt") {
      continue;
    }
    EXPECT_NO_THROW(import_toptw(entry.path().string(), 2)) << entry.path();
    ++files;
  }
  EXPECT_GE(files, 100);
}

TEST(ImportTop, DefaultVehiclesAreTheFilesPaths) {
  // p2.2.a states `m 2`; p2.3.a `m 3`. Without --vehicles, each its own P.
  EXPECT_EQ(import_top(kBench + "/top_chao/Set_21_234/p2.2.a.txt", kVehiclesFromFile).num_agents(), 2);
  EXPECT_EQ(import_top(kBench + "/top_chao/Set_21_234/p2.3.a.txt", kVehiclesFromFile).num_agents(), 3);
  EXPECT_EQ(import_top(kBench + "/top_chao/Set_21_234/p2.3.a.txt", 1).num_agents(), 1);
  EXPECT_THROW(import_top(kBench + "/top_chao/Set_21_234/p2.2.a.txt", -1), InputError);
}

TEST(ImportTop, P22aPointsReturnAndBudget) {
  const Problem p = import_top(kBench + "/top_chao/Set_21_234/p2.2.a.txt", 2);
  EXPECT_EQ(p.name(), "p2.2.a-m2");
  EXPECT_EQ(p.num_tasks(), 19);  // 21 points minus start and end
  EXPECT_EQ(p.task(0).id, 1);
  EXPECT_EQ(p.task(18).id, 19);
  EXPECT_EQ(p.max_bundle(), 19);
  ASSERT_EQ(p.num_agents(), 2);
  for (const Agent& a : p.agents()) {
    EXPECT_EQ(a.start, (Point{4.6, 7.1, 0.0}));
    ASSERT_TRUE(a.return_to.has_value());
    EXPECT_EQ(*a.return_to, (Point{5.0, 5.6, 0.0}));
    EXPECT_EQ(a.return_by, 7.5);
    EXPECT_EQ(a.velocity, 1.0);
  }
  for (const Task& t : p.tasks()) {
    EXPECT_EQ(t.duration, 0.0);
    EXPECT_EQ(t.start, 0.0);
    EXPECT_EQ(t.end, 7.5);
  }
  EXPECT_EQ(p.task(0).value, 20.0);  // point 1: 5.700 11.400 20
  EXPECT_EQ(p.data().distance.round, Rounding::none);
}

TEST(ImportTop, EveryPublicFileImports) {
  int files = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(kBench + "/top_chao")) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() != ".txt" || name == "TOP_format.txt" ||
        name.rfind("bks", 0) == 0) {
      continue;
    }
    EXPECT_NO_THROW(import_top(entry.path().string(), 1)) << entry.path();
    ++files;
  }
  EXPECT_EQ(files, 387);
}

// ---------------------------------------------------------- malformed files

// The InputError message of importing `fixture`, or "" when it imports.
template <class Import>
std::string error_of(Import import, const std::string& fixture) {
  try {
    import(kData + "/" + fixture, 1);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

struct Broken {
  const char* file;
  const char* line;  ///< expected "line <n>: expected" prefix
};

std::string fixture_name(const ::testing::TestParamInfo<Broken>& param) {
  const std::string file = param.param.file;
  return file.substr(0, file.find('.'));
}

class BrokenToptw : public ::testing::TestWithParam<Broken> {};

TEST_P(BrokenToptw, RaisesInputErrorNamingFileAndLine) {
  const std::string what = error_of(import_toptw, GetParam().file);
  EXPECT_NE(what.find(GetParam().file), std::string::npos) << what;
  EXPECT_NE(what.find(std::string(": ") + GetParam().line + ": expected "), std::string::npos)
      << what;
}

INSTANTIATE_TEST_SUITE_P(
    Fixtures, BrokenToptw,
    ::testing::Values(Broken{"toptw_list_shorter_than_a.txt", "line 5"},
                      Broken{"toptw_missing_customer.txt", "line 5"},
                      Broken{"toptw_vertex_out_of_order.txt", "line 5"},
                      Broken{"toptw_window_closes_before_opening.txt", "line 4"},
                      Broken{"toptw_header_not_numeric.txt", "line 1"},
                      Broken{"toptw_crlf_bad_number.txt", "line 4"}),
    fixture_name);

class BrokenTop : public ::testing::TestWithParam<Broken> {};

TEST_P(BrokenTop, RaisesInputErrorNamingFileAndLine) {
  const std::string what = error_of(import_top, GetParam().file);
  EXPECT_NE(what.find(GetParam().file), std::string::npos) << what;
  EXPECT_NE(what.find(std::string(": ") + GetParam().line + ": expected "), std::string::npos)
      << what;
}

INSTANTIATE_TEST_SUITE_P(Fixtures, BrokenTop,
                         ::testing::Values(Broken{"top_missing_tmax.txt", "line 3"},
                                           Broken{"top_point_without_score.txt", "line 5"},
                                           Broken{"top_fewer_points_than_n.txt", "line 7"}),
                         fixture_name);

TEST(Import, MissingFileIsAnInputError) {
  EXPECT_THROW(import_toptw(kData + "/no_such_file.txt", 1), InputError);
  EXPECT_THROW(import_top(kData + "/no_such_file.txt", 1), InputError);
}

TEST(Import, NeedsAtLeastOneVehicle) {
  // (import_top takes kVehiclesFromFile = 0 as "the file's number of paths".)
  EXPECT_THROW(import_toptw(kBench + "/optw_toptw/c_r_rc_100_100/c101.txt", 0), InputError);
  EXPECT_THROW(import_top(kBench + "/top_chao/Set_21_234/p2.2.a.txt", -1), InputError);
}

}  // namespace
}  // namespace teamtask::instances
