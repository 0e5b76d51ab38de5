// Faults: a lost cfp, proposal, award or inform-done, random loss, and crash
// failures mid-protocol and after the allocation. In every case each task
// ends with at most one holder and the checker accepts the plans.

#include <gtest/gtest.h>

#include <memory>

#include "solvers/cnp/cnp.hpp"
#include "tests/solvers/cnp/fixtures.hpp"

namespace teamtask::cnp {
namespace {

using K = TraceEvent::Kind;
using P = Performative;

/// Drops the first `times` hops of `type` from `from` to `to` (kNone: any).
std::function<bool(const Message&, AgentIndex, AgentIndex)> drop_first(P type, AgentIndex from,
                                                                       AgentIndex to,
                                                                       int times = 1) {
  auto left = std::make_shared<int>(times);
  return [=](const Message& m, AgentIndex f, AgentIndex t) {
    if (m.type != type || (from != kNone && f != from) || (to != kNone && t != to) || *left == 0) {
      return false;
    }
    --*left;
    return true;
  };
}

TEST(CnpFaults, LostCfpTheManagerWaitsForTheDeadline) {
  const Problem p = testing::stage_problem();
  std::vector<TraceEvent> trace;
  const Solution s = solve(p, {.drop = drop_first(P::cfp, 1, 0), .trace = &trace});
  EXPECT_EQ(testing::count(trace, P::cfp, K::lost), 1);
  EXPECT_EQ(testing::count(trace, P::propose), 1);  // only agent 2 heard it
  // One reply of two: the manager closes at the deadline (3), not before.
  bool accepted_at_deadline = false;
  for (const TraceEvent& e : trace) {
    if (e.message.type == P::accept_proposal && e.kind == K::send) {
      accepted_at_deadline = e.time == 3 && e.hop_to == 2;
    }
  }
  EXPECT_TRUE(accepted_at_deadline);
  EXPECT_EQ(testing::holder(s, 0), 2);
  EXPECT_EQ(testing::check(p, s), "");
}

TEST(CnpFaults, LostProposalAwardsAmongTheOthers) {
  const Problem p = testing::stage_problem();
  std::vector<TraceEvent> trace;
  const Solution s = solve(p, {.drop = drop_first(P::propose, 0, 1), .trace = &trace});
  EXPECT_EQ(testing::count(trace, P::propose, K::lost), 1);
  EXPECT_EQ(testing::holder(s, 0), 2);
  EXPECT_DOUBLE_EQ(s.objective, 89.0);
  EXPECT_EQ(testing::check(p, s), "");
}

TEST(CnpFaults, NoBidAtTheDeadlineReannouncesBoundedly) {
  // Every cfp to agent 0 and 2 lost: three bounded re-announcements, then
  // the task stays unassigned and the protocol still ends.
  const Problem p = testing::stage_problem();
  const Solution s = solve(p, {.drop = drop_first(P::cfp, kNone, kNone, 1000)});
  EXPECT_EQ(s.status, Status::converged);
  EXPECT_EQ(s.stats.extra.at("reannouncements"), 3.0);
  EXPECT_EQ(s.stats.extra.at("auctions"), 4.0);
  EXPECT_EQ(testing::holder(s, 0), kNone);
}

TEST(CnpFaults, LostAwardIsRetransmittedNeverDoubleHeld) {
  const Problem p = testing::stage_problem();
  std::vector<TraceEvent> trace;
  const Solution s = solve(p, {.drop = drop_first(P::accept_proposal, 1, 0), .trace = &trace});
  EXPECT_EQ(testing::count(trace, P::accept_proposal, K::lost), 1);
  EXPECT_EQ(testing::count(trace, P::accept_proposal, K::send), 1);
  EXPECT_EQ(s.stats.extra.at("retransmissions"), 1.0);
  EXPECT_EQ(s.stats.extra.at("reannouncements"), 0.0);  // no re-award while in doubt
  EXPECT_EQ(testing::holder(s, 0), 0);
  EXPECT_EQ(testing::check(p, s), "");
}

TEST(CnpFaults, LostInformDoneIsAnsweredAgainNotInsertedTwice) {
  const Problem p = testing::stage_problem();
  std::vector<TraceEvent> trace;
  const Solution s = solve(p, {.drop = drop_first(P::inform_done, 0, 1), .trace = &trace});
  EXPECT_EQ(testing::count(trace, P::inform_done, K::lost), 1);
  EXPECT_EQ(testing::count(trace, P::inform_done, K::send), 1);
  EXPECT_EQ(s.stats.extra.at("retransmissions"), 1.0);
  EXPECT_EQ(s.plans[0].path, std::vector<TaskIndex>{0});
  EXPECT_EQ(testing::holder(s, 0), 0);
  EXPECT_EQ(testing::check(p, s), "");
}

TEST(CnpFaults, RandomLossNeverMakesTwoHolders) {
  const Problem p = testing::stage_problem();
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const Solution s = solve(p, {.message_loss = 0.5, .seed = seed});
    (void)testing::holder(s, 0);
    EXPECT_EQ(testing::check(p, s), "") << "seed " << seed;
    EXPECT_EQ(s.status, Status::converged) << "seed " << seed;
  }
}

TEST(CnpFaults, LossIsReproducibleBySeed) {
  const Problem p = testing::stage_problem();
  const Solution a = solve(p, {.message_loss = 0.3, .seed = 7});
  const Solution b = solve(p, {.message_loss = 0.3, .seed = 7});
  EXPECT_EQ(a.plans, b.plans);
  EXPECT_EQ(a.stats.messages, b.stats.messages);
}

TEST(CnpFaults, ContractorCrashAfterItsAwardIsDetectedAndReannounced) {
  const Problem p = testing::stage_problem();
  std::vector<TraceEvent> trace;
  const Solution s = solve(p, {.failures = {{.agent_id = 0, .time = 5}}, .trace = &trace});
  // Detected at 5 + N_a + 1 = 9; the manager asks who holds the task, nobody
  // live does, so it re-announces and agent 2 wins.
  EXPECT_GT(testing::count(trace, P::query_ref), 0);
  EXPECT_EQ(s.stats.extra.at("reannouncements"), 1.0);
  EXPECT_TRUE(s.plans[0].path.empty());  // the crashed agent ends idle
  EXPECT_EQ(testing::holder(s, 0), 2);
  EXPECT_EQ(s.status, Status::converged);
  EXPECT_EQ(testing::check(p, s), "");
}

TEST(CnpFaults, CrashAfterTheInitialAllocation) {
  const Problem p = testing::stage_problem();
  const Solution s = solve(p, {.failures = {{.agent_id = 0}}});
  EXPECT_TRUE(s.plans[0].path.empty());
  EXPECT_EQ(testing::holder(s, 0), 2);
  EXPECT_EQ(testing::check(p, s), "");
}

TEST(CnpFaults, CrashOfTheAwardeeWhileTheAwardIsInDoubt) {
  // Agent 0 crashes at 3, the step its award arrives: it never inserts. The
  // manager retransmits until the detector reports the crash, then re-announces.
  const Problem p = testing::stage_problem();
  const Solution s = solve(p, {.failures = {{.agent_id = 0, .time = 3}}});
  EXPECT_GE(s.stats.extra.at("retransmissions"), 1.0);
  EXPECT_EQ(testing::holder(s, 0), 2);
  EXPECT_EQ(testing::check(p, s), "");
}

TEST(CnpFaults, ManagerCrashMidBiddingIsInheritedBySuccessor) {
  // The manager (agent 1) crashes while the proposals are on their way; its
  // successor by the nearest rule (agent 0) inherits the task, queries, and
  // re-announces it; its own bid wins.
  const Problem p = testing::stage_problem();
  std::vector<TraceEvent> trace;
  const Solution s = solve(p, {.failures = {{.agent_id = 1, .time = 1}}, .trace = &trace});
  EXPECT_GT(testing::count(trace, P::propose, K::dropped), 0);
  EXPECT_EQ(testing::holder(s, 0), 0);
  EXPECT_EQ(s.stats.extra.at("reannouncements"), 1.0);
  EXPECT_EQ(testing::check(p, s), "");
}

}  // namespace
}  // namespace teamtask::cnp
