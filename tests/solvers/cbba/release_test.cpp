// Release (eq. 2.7-2.8, docs/spec.md §3) on agent 0 of line_problem() with the full
// bundle [0, 1, 2, 3] at times 10, 20, 30, 40.

#include <gtest/gtest.h>

#include "solvers/cbba/agent_state.hpp"
#include "solvers/cbba/bundle.hpp"
#include "solvers/cbba/release.hpp"
#include "tests/solvers/cbba/fixtures.hpp"

namespace teamtask::cbba {
namespace {

using V = std::vector<TaskIndex>;
using T = std::vector<double>;

struct Release : ::testing::Test {
  Problem problem = testing::line_problem(3);
  AgentState agent{problem, 0};
  void SetUp() override {
    ASSERT_EQ(build_bundle(problem, agent, false), 4);
    ASSERT_EQ(agent.bundle(), (V{0, 1, 2, 3}));
  }
  V path() const { return {agent.path().tasks().begin(), agent.path().tasks().end()}; }
  T times() const { return {agent.path().times().begin(), agent.path().times().end()}; }
};

TEST_F(Release, NothingOutbidReleasesNothing) {
  EXPECT_EQ(release_outbid(agent), 0);
  EXPECT_EQ(agent.bundle(), (V{0, 1, 2, 3}));
  EXPECT_EQ(times(), (T{10, 20, 30, 40}));
}

TEST_F(Release, OutbidFirstTaskReleasesAllAndResetsLaterOnes) {
  agent.set_belief(0, 1, 150.0);  // a message: agent 1 wins task 0
  EXPECT_EQ(release_outbid(agent), 4);
  EXPECT_TRUE(agent.bundle().empty());
  EXPECT_TRUE(path().empty());
  EXPECT_EQ(agent.z()[0], 1);  // the outbid task keeps what was learned
  EXPECT_EQ(agent.y()[0], 150.0);
  for (TaskIndex j : {1, 2, 3}) {  // eq. 2.7: later own bids are withdrawn
    EXPECT_EQ(agent.z()[j], kNone) << j;
    EXPECT_EQ(agent.y()[j], 0.0) << j;
  }
}

TEST_F(Release, OutbidMiddleTaskKeepsThePrefixWithItsTimes) {
  agent.set_belief(2, 1, 85.0);
  EXPECT_EQ(release_outbid(agent), 2);
  EXPECT_EQ(agent.bundle(), (V{0, 1}));
  EXPECT_EQ(path(), (V{0, 1}));
  EXPECT_EQ(times(), (T{10, 20}));
  EXPECT_EQ(agent.z()[1], 0);
  EXPECT_EQ(agent.y()[1], 90.0);
  EXPECT_EQ(agent.z()[2], 1);
  EXPECT_EQ(agent.y()[2], 85.0);
  EXPECT_EQ(agent.z()[3], kNone);
}

TEST_F(Release, OutbidLastTaskReleasesOnlyIt) {
  agent.set_belief(3, 2, 75.0);
  EXPECT_EQ(release_outbid(agent), 1);
  EXPECT_EQ(agent.bundle(), (V{0, 1, 2}));
  EXPECT_EQ(agent.z()[3], 2);
}

TEST_F(Release, ResetCountsAsLost) {
  agent.set_belief(1, kNone, 0.0);  // a reset by the table
  EXPECT_EQ(release_outbid(agent), 3);
  EXPECT_EQ(agent.bundle(), (V{0}));
  EXPECT_EQ(agent.z()[1], kNone);
  EXPECT_EQ(agent.z()[2], kNone);
  EXPECT_EQ(agent.z()[3], kNone);
}

TEST_F(Release, LaterTaskOutbidByAMessageKeepsItsWinner) {
  agent.set_belief(1, 1, 95.0);
  agent.set_belief(3, 2, 72.0);
  EXPECT_EQ(release_outbid(agent), 3);
  EXPECT_EQ(agent.bundle(), (V{0}));
  EXPECT_EQ(agent.z()[1], 1);
  EXPECT_EQ(agent.z()[2], kNone);  // still carried the agent's own bid: reset
  EXPECT_EQ(agent.y()[2], 0.0);
  EXPECT_EQ(agent.z()[3], 2);      // learned from a message: kept
  EXPECT_EQ(agent.y()[3], 72.0);
}

TEST_F(Release, RebuildAfterReleaseUsesTheCachedPrefixLevel) {
  agent.set_belief(1, 1, 95.0);
  release_outbid(agent);
  // Constant fuel: the lazy cache keeps its records for the prefixes [] and [0].
  ASSERT_TRUE(agent.lazy_bids.has_value());
  EXPECT_EQ(agent.lazy_bids->deepest(), 1);
  EXPECT_EQ(build_bundle(problem, agent, false), 2);
  EXPECT_EQ(agent.bundle(), (V{0, 2, 3}));
  EXPECT_EQ(times(), (T{10, 30, 40}));
  // Same as a fresh agent that knows task 1 is taken.
  AgentState fresh(problem, 0);
  fresh.set_belief(1, 1, 95.0);
  build_bundle(problem, fresh, false);
  EXPECT_EQ(fresh.bundle(), agent.bundle());
  EXPECT_EQ(fresh.z(), agent.z());
  EXPECT_EQ(fresh.y(), agent.y());
}

}  // namespace
}  // namespace teamtask::cbba
