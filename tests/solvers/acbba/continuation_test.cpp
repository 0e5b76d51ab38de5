// Continuing an ACBBA run (docs/acbba.md "Continuing a run"): seeded views,
// passive agents holding claims, withdrawal of an agent's own old claims and
// stamps on a shifted clock.

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

#include "instances/generate.hpp"
#include "solvers/acbba/acbba.hpp"
#include "model/solution.hpp"
#include "verify/check.hpp"

namespace teamtask::acbba {
namespace {

/// Three agents on a line with three tasks near each; agent 2 has no links
/// (it is made passive), agents 0 and 1 are linked.
Problem three_agents() {
  Problem::Data d;
  d.name = "three";
  for (int i = 0; i < 3; ++i) {
    d.agents.push_back(Agent{.id = i, .type = "", .avail = 0.0, .start = {1000.0 * i, 0, 0}, .velocity = 10.0});
  }
  for (int j = 0; j < 9; ++j) {
    Task t;
    t.id = 100 + j;
    t.pos = {1000.0 * (j / 3) + 50.0 * (j % 3 + 1), 0, 0};
    t.value = 100.0;
    t.start = 0.0;
    t.end = 1e5;
    d.tasks.push_back(t);
  }
  d.max_bundle = 3;
  d.network.kind = Network::Kind::edges;
  d.network.edges = {{0, 1}};
  return Problem(std::move(d));
}

Options lossless() {
  Options o;
  o.network.latency = net::parse_latency("0.01");
  return o;
}

/// Every task's winner in agent a's final view.
std::vector<AgentIndex> winners(const std::vector<std::vector<Entry>>& views, std::size_t a) {
  std::vector<AgentIndex> out;
  for (const Entry& e : views[a]) out.push_back(e.winner);
  return out;
}

bool plans_task(const Solution& s, AgentIndex a, TaskIndex j) {
  const auto& path = s.plans[static_cast<std::size_t>(a)].path;
  return std::find(path.begin(), path.end(), j) != path.end();
}

TEST(AcbbaContinuation, APassiveAgentsHigherClaimIsRespected) {
  const Problem p = three_agents();
  Options o = lossless();
  o.passive = {0, 0, 1};
  // Both active agents believe agent 2 holds task 0 with a bid no one beats.
  std::vector<Entry> view(9);
  view[0] = {.winner = 2, .bid = 1e9, .time = 3.0};
  o.initial = {view, view, {}};
  o.clock_start = 10.0;
  std::vector<std::vector<Entry>> after;
  const Solution s = solve(p, o, &after);
  EXPECT_EQ(s.status, Status::converged);
  EXPECT_FALSE(plans_task(s, 0, 0));
  EXPECT_FALSE(plans_task(s, 1, 0));
  EXPECT_TRUE(s.plans[2].path.empty()) << "a passive agent builds nothing";
  for (const std::size_t a : {0u, 1u}) {
    EXPECT_EQ(after[a][0], view[0]) << "the claim is kept as it was, stamp included";
    EXPECT_EQ(winners(after, a), winners(after, 0));
  }
  EXPECT_TRUE(verify::check(p, to_record(p, s)).ok());
}

TEST(AcbbaContinuation, APassiveAgentsLowerClaimIsOutbidAndStampedOnTheNewClock) {
  const Problem p = three_agents();
  Options o = lossless();
  o.passive = {0, 0, 1};
  std::vector<Entry> view(9);
  view[0] = {.winner = 2, .bid = 1e-6, .time = 3.0};
  o.initial = {view, view, {}};
  o.clock_start = 10.0;
  std::vector<std::vector<Entry>> after;
  const Solution s = solve(p, o, &after);
  EXPECT_EQ(s.status, Status::converged);
  EXPECT_TRUE(plans_task(s, 0, 0)) << "task 0 lies next to agent 0";
  EXPECT_EQ(after[1][0].winner, 0);
  EXPECT_GE(after[1][0].time, 10.0);
}

TEST(AcbbaContinuation, AnAgentsOwnOldClaimIsWithdrawnAndRebid) {
  const Problem p = three_agents();
  // Agent 0 once claimed task 8 (next to agent 2, far from agent 0) with a
  // bid it cannot make any more; both active agents hold that claim.
  Options o = lossless();
  o.passive = {0, 0, 1};
  std::vector<Entry> view(9);
  view[8] = {.winner = 0, .bid = 1e9, .time = 1.0};
  o.initial = {view, view, {}};
  o.clock_start = 5.0;
  std::vector<std::vector<Entry>> after;
  const Solution s = solve(p, o, &after);
  EXPECT_EQ(s.status, Status::converged);
  for (const std::size_t a : {0u, 1u}) {
    EXPECT_NE(after[a][8], view[8]) << "the old claim does not survive";
    EXPECT_GE(after[a][8].time, 5.0);
    EXPECT_EQ(winners(after, a), winners(after, 0));
  }
  EXPECT_TRUE(verify::check(p, to_record(p, s)).ok());
}

TEST(AcbbaContinuation, AConvergedViewContinuedUnchangedStaysConflictFreeAndAgreed) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const Problem p = instances::generate({.family = instances::Family::uniform, .agents = 5, .tasks = 20, .seed = seed});
    std::vector<std::vector<Entry>> first;
    const Solution a = solve(p, lossless(), &first);
    ASSERT_EQ(a.status, Status::converged);
    Options o = lossless();
    o.initial = first;
    o.clock_start = 100.0;
    std::vector<std::vector<Entry>> second;
    const Solution b = solve(p, o, &second);
    EXPECT_EQ(b.status, Status::converged) << seed;
    EXPECT_TRUE(verify::check(p, to_record(p, b)).ok()) << seed;
    for (std::size_t k = 1; k < second.size(); ++k) EXPECT_EQ(winners(second, k), winners(second, 0)) << seed;
  }
}

TEST(AcbbaContinuation, ADefaultContinuationIsTheSameRun) {
  // clock_start 0 and empty views: exactly a fresh run.
  const Problem p = instances::generate({.family = instances::Family::clustered, .agents = 6, .tasks = 24, .seed = 3});
  Options o = lossless();
  o.network.latency = net::parse_latency("0.01~0.005");
  const Solution fresh = solve(p, o);
  o.initial.assign(6, {});
  o.passive.assign(6, 0);
  const Solution continued = solve(p, o);
  EXPECT_EQ(fresh.objective, continued.objective);
  EXPECT_EQ(fresh.stats.messages, continued.stats.messages);
  for (std::size_t i = 0; i < fresh.plans.size(); ++i) EXPECT_EQ(fresh.plans[i].path, continued.plans[i].path);
}

TEST(AcbbaContinuation, MalformedContinuationsAreRefused) {
  const Problem p = three_agents();
  Options o = lossless();
  o.passive = {0, 1, 1};  // agent 1 is linked to agent 0
  EXPECT_THROW(solve(p, o), std::invalid_argument);
  o.passive = {1, 1, 1};
  EXPECT_THROW(solve(p, o), std::invalid_argument);
  o.passive = {0, 0};
  EXPECT_THROW(solve(p, o), std::invalid_argument);
  o.passive = {0, 0, 1};
  o.initial = {std::vector<Entry>(3), {}, {}};
  EXPECT_THROW(solve(p, o), std::invalid_argument);
}

}  // namespace
}  // namespace teamtask::acbba
