// exact on the Chao, Golden & Wasil TOP files against an independent oracle
// (top_oracle.cpp) and the vendored best-known values (docs/exact.md "TOP"):
// p2.3.h, whose best-known 170 is infeasible — the optimum is 165.

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "instances/import.hpp"
#include "solvers/exact/exact.hpp"
#include "top_oracle.hpp"
#include "verify/check.hpp"

namespace teamtask::testing {
namespace {

const std::string kDir = std::string(TEAMTASK_BENCHMARKS_DIR) + "/top_chao";

std::map<std::string, int> best_known() {
  std::ifstream in(kDir + "/bks_chao_DarioDaF.txt");
  std::map<std::string, int> out;
  std::string name;
  double value = 0.0;
  while (in >> name >> value) out[name] = static_cast<int>(value);
  return out;
}

/// The oracle's optimum of the file, after checking that exact proves the
/// same value with a solution the checker accepts.
int oracle_checked(const std::string& file, const std::string& name) {
  const TopOptimum oracle = top_optimum(file);
  const Problem p = instances::import_top(file, instances::kVehiclesFromFile);
  const Solution s = exact::solve(p, {.time_limit_s = 60.0});
  EXPECT_EQ(s.status, Status::optimal) << name;
  EXPECT_NEAR(s.objective, oracle.score, 1e-9) << name;
  EXPECT_TRUE(verify::check(p, to_record(p, s)).ok()) << name;
  return oracle.score;
}

TEST(Top, ExactEqualsAnIndependentOracleOnSetTwoThree) {
  const std::map<std::string, int> bks = best_known();
  int disagreements = 0;
  for (const char* letter : {"a", "b", "c", "d", "e", "f", "g", "h"}) {
    const std::string name = std::string("p2.3.") + letter + ".txt";
    const std::string file = kDir + "/Set_21_234/" + name;
    const int optimum = oracle_checked(file, name);
    ASSERT_TRUE(bks.contains(name)) << name;
    if (bks.at(name) != optimum) {
      ++disagreements;
      // The one known disagreement: the best-known value cannot be reached.
      EXPECT_EQ(name, "p2.3.h.txt");
      EXPECT_EQ(optimum, 165);
      EXPECT_EQ(bks.at(name), 170);
    }
  }
  EXPECT_EQ(disagreements, 1);
}

// Set 1 (32 points), m = 2, 3, 4: every file with at most 18 reachable
// customers (p1.2.a-f, p1.3.a-h, p1.4.a-l), which the oracle enumerates. The
// best-known file disagrees on p1.3.h: it lists 75, the optimum is 70.
TEST(Top, ExactEqualsAnIndependentOracleOnSetOne) {
  const std::map<std::string, int> bks = best_known();
  std::vector<std::string> disagreements;
  int compared = 0;
  for (const auto& [m, last] : {std::pair{'2', 'f'}, std::pair{'3', 'h'}, std::pair{'4', 'l'}}) {
    for (char letter = 'a'; letter <= last; ++letter) {
      const std::string name = std::string("p1.") + m + "." + letter + ".txt";
      const std::string file = kDir + "/Set_32_234/" + name;
      const int optimum = oracle_checked(file, name);
      ASSERT_TRUE(bks.contains(name)) << name;
      ++compared;
      if (bks.at(name) != optimum) {
        disagreements.push_back(name + ": best-known " + std::to_string(bks.at(name)) + ", optimum " +
                                std::to_string(optimum));
      }
    }
  }
  EXPECT_EQ(compared, 26);
  ASSERT_EQ(disagreements.size(), 1U) << ::testing::PrintToString(disagreements);
  EXPECT_EQ(disagreements.front(), "p1.3.h.txt: best-known 75, optimum 70");
}

}  // namespace
}  // namespace teamtask::testing
