// Sub-contracting (seed 1.2.5): a holder re-awards a task when another agent
// would do it better; every committed re-award raises the objective by more
// than epsilon, so the passes end.

#include <gtest/gtest.h>

#include "solvers/cnp/cnp.hpp"
#include "tests/solvers/cnp/fixtures.hpp"

namespace teamtask::cnp {
namespace {

using P = Performative;

/// 'path' fuel, agent 0 at the origin, agent 1 at (10, 15); task A at
/// (10, 0), task B at (-100, 0) not before t = 100. Agent 0 manages and wins
/// both (A: 190 vs 185; B appended after A: 90 vs 88.98). Once B is in its
/// path, dropping A costs agent 0 only 180 (the detour via A was 20 m), so
/// agent 1's 185 is better: one re-award, +5.
Problem detour_problem() {
  Problem::Data d{.name = "detour", .max_bundle = 3, .fuel_model = FuelModel::path};
  d.agents = {testing::agent_at(0, 0, 0, "quad", 1.0), testing::agent_at(1, 10, 15, "quad", 1.0)};
  d.tasks = {testing::task_at(0, 10, 0, 200.0), testing::task_at(1, -100, 0, 200.0, 100.0)};
  return Problem(std::move(d));
}

TEST(CnpSubcontract, HolderReawardsWhenAnotherAgentDoesItBetter) {
  const Problem p = detour_problem();
  const Solution plain = solve(p);
  EXPECT_EQ(testing::holder(plain, 0), 0);
  EXPECT_EQ(testing::holder(plain, 1), 0);
  EXPECT_NEAR(plain.objective, 280.0, 1e-9);

  std::vector<TraceEvent> trace;
  const Solution sub = solve(p, {.subcontract = true, .trace = &trace});
  EXPECT_EQ(testing::holder(sub, 0), 1);
  EXPECT_EQ(testing::holder(sub, 1), 0);
  EXPECT_NEAR(sub.objective, 285.0, 1e-9);
  EXPECT_EQ(sub.stats.extra.at("transfers"), 1.0);
  EXPECT_EQ(sub.stats.extra.at("passes"), 2.0);  // the second pass finds nothing
  EXPECT_EQ(sub.status, Status::converged);
  // The offer of A carries the holder's reserve (its removal loss, 180).
  bool offered = false;
  for (const TraceEvent& e : trace) {
    if (e.message.type == P::cfp && e.message.kind == AuctionKind::subcontract &&
        e.message.task == 0 && e.message.sender == 0) {
      EXPECT_NEAR(e.message.value, 180.0, 1e-9);
      offered = true;
    }
  }
  EXPECT_TRUE(offered);
  EXPECT_EQ(testing::count(trace, P::inform_transfer), 0);  // agent 0 manages A itself
  EXPECT_EQ(testing::check(p, sub), "");
}

TEST(CnpSubcontract, LostTransferAwardKeepsOneHolder) {
  const Problem p = detour_problem();
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    const Solution s = solve(p, {.subcontract = true, .message_loss = 0.4, .seed = seed});
    (void)testing::holder(s, 0);
    (void)testing::holder(s, 1);
    EXPECT_EQ(testing::check(p, s), "") << "seed " << seed;
    EXPECT_LE(s.objective, 285.0 + 1e-9);
  }
}

TEST(CnpSubcontract, StepLimitCutoffStaysConflictFree) {
  // Cut the run at every step: whatever is in flight, at most one holder.
  const Problem p = detour_problem();
  for (long long limit = 1; limit <= 40; ++limit) {
    const Solution s = solve(p, {.subcontract = true, .message_loss = 0.2, .max_rounds = limit});
    (void)testing::holder(s, 0);
    (void)testing::holder(s, 1);
    EXPECT_EQ(testing::check(p, s), "") << "limit " << limit;
  }
}

}  // namespace
}  // namespace teamtask::cnp
