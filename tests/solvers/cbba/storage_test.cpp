// Storage chosen by size (docs/cbba.md "Storage chosen by size"): the
// large-instance kinds (staged rows instead of copied message rows, the
// hashed slot table of the lazy cache) forced on small instances give the
// same run, bit for bit, as the defaults.

#include <gtest/gtest.h>

#include "instances/generate.hpp"
#include "solvers/cbba/cbba.hpp"

namespace teamtask::cbba {
namespace {

using instances::Family;
using instances::NetworkShape;

void expect_same(const Solution& a, const Solution& b, const std::string& where) {
  EXPECT_EQ(a.plans, b.plans) << where;
  EXPECT_EQ(a.objective, b.objective) << where;
  EXPECT_EQ(a.status, b.status) << where;
  EXPECT_EQ(a.stats.rounds, b.stats.rounds) << where;
  EXPECT_EQ(a.stats.messages, b.stats.messages) << where;
  EXPECT_EQ(a.stats.bytes, b.stats.bytes) << where;
  EXPECT_EQ(a.stats.extra.at("decisions"), b.stats.extra.at("decisions")) << where;
}

// (In the ThreadSanitizer run: its suite name matches "CbbaThreads".)
TEST(CbbaThreadsStorage, LargeInstanceKindsGiveTheSameRuns) {
  int runs = 0;
  for (const Family family : {Family::uniform, Family::clustered, Family::tight_windows, Family::heterogeneous,
                              Family::return_deadline}) {
    for (const NetworkShape shape : {NetworkShape::full, NetworkShape::line, NetworkShape::star, NetworkShape::ring}) {
      for (const int threads : {1, 2}) {
        const Problem p = instances::generate(
            {.family = family, .agents = 12, .tasks = 80, .seed = 5, .max_bundle = 6, .network = shape});
        const std::string where = std::string(to_string(family)) + " " + to_string(shape) + " threads " +
                                  std::to_string(threads);
        const Solution defaults = solve(p, {.threads = threads});
        Options forced{.threads = threads};
        forced.copied_rows_pairs = 0;  // every message staged
        forced.dense_slot_tasks = 0;   // every lazy cache hashed
        expect_same(defaults, solve(p, forced), where + " (both forced)");
        Options staged_only{.threads = threads};
        staged_only.copied_rows_pairs = 0;
        expect_same(defaults, solve(p, staged_only), where + " (staged rows)");
        ++runs;
      }
    }
  }
  EXPECT_EQ(runs, 40);
}

TEST(CbbaStorage, NegativeLimitsAreRefused) {
  Options o;
  o.copied_rows_pairs = -1;
  o.dense_slot_tasks = -1;
  EXPECT_EQ(o.validate().size(), 2U);
}

}  // namespace
}  // namespace teamtask::cbba
