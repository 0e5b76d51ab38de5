// Digest heartbeats (docs/acbba.md "Digest heartbeats"): the digest of equal
// blocks is equal and of blocks that differ in any field differs; untouched
// entries do not count; an agent's cached digest follows its view; a lost
// block answer is repaired by a later one; the same seed gives the same run;
// the full mode is the default and sends no block answers.

#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "instances/generate.hpp"
#include "solvers/acbba/acbba.hpp"
#include "solvers/acbba/agent.hpp"
#include "solvers/acbba/digest.hpp"
#include "tests/solvers/acbba/expect_valid.hpp"
#include "verify/check.hpp"

namespace teamtask::acbba {
namespace {

using instances::Family;
using instances::NetworkShape;

std::vector<Entry> constructed_block() {
  std::vector<Entry> block(kDigestBlock, Entry{kNone, 0.0, 0.0});
  block[0] = {3, 12.5, 0.25};
  block[7] = {kNone, 0.0, 0.5};  // a withdrawal: no winner, stamped
  block[63] = {1, 40.0, 1.0};
  return block;
}

TEST(AcbbaDigest, EqualBlocksHaveEqualDigestsAndDifferentOnesDiffer) {
  const std::vector<Entry> a = constructed_block();
  const std::vector<Entry> b = constructed_block();
  EXPECT_EQ(block_digest(a, 0), block_digest(b, 0));
  // Every field of every touched entry counts: winner, bid, stamp.
  std::vector<std::vector<Entry>> changed(5, a);
  changed[0][0].winner = 4;
  changed[1][0].bid = 12.75;
  changed[2][7].time = 0.75;
  changed[3][63].time = 1.5;
  changed[4][20] = {2, 5.0, 0.1};  // an entry touched in one view only
  for (std::size_t n = 0; n < changed.size(); ++n) {
    EXPECT_NE(block_digest(changed[n], 0), block_digest(a, 0)) << n;
    for (std::size_t m = 0; m < n; ++m) EXPECT_NE(block_digest(changed[n], 0), block_digest(changed[m], 0)) << n << m;
  }
  // The same entries at other tasks (a moved entry, or another block) differ.
  std::vector<Entry> moved = a;
  std::swap(moved[0], moved[1]);
  EXPECT_NE(block_digest(moved, 0), block_digest(a, 0));
  EXPECT_NE(block_digest(a, kDigestBlock), block_digest(a, 0));
  // Untouched entries say nothing: a block of them is the empty block's digest.
  const std::vector<Entry> untouched(kDigestBlock, Entry{kNone, 0.0, 0.0});
  EXPECT_EQ(block_digest(untouched, 0), block_digest(std::span<const Entry>(), 0));
  EXPECT_EQ(digest_blocks(0), 0U);
  EXPECT_EQ(digest_blocks(64), 1U);
  EXPECT_EQ(digest_blocks(65), 2U);
  EXPECT_EQ(digest_bytes(32), 16 + 8 * 32);
}

// An agent's cached block digests are those of its view after every change,
// and two agents that agree on every entry have the same digests.
TEST(AcbbaDigest, AnAgentsDigestFollowsItsView) {
  const Problem p = instances::generate({.family = Family::uniform, .agents = 4, .tasks = 150, .seed = 2});
  Options o;
  o.heartbeat_mode = HeartbeatMode::digest;
  std::vector<std::vector<Entry>> views;
  const Solution s = solve(p, o, &views);
  ASSERT_EQ(s.status, Status::converged);
  ValueIds ids;
  std::vector<std::vector<std::uint64_t>> digests;
  for (AgentIndex a = 0; a < 4; ++a) {
    Agent agent(p, a, true, ids);
    std::vector<std::uint64_t> before;
    agent.digest(before);  // cached before the seed, recomputed after it
    // Seeding from a view withdraws the agent's own claims (stamped 1.0).
    agent.seed(views[static_cast<std::size_t>(a)], 1.0);
    std::vector<std::uint64_t> d;
    agent.digest(d);
    ASSERT_EQ(d.size(), digest_blocks(150));
    EXPECT_NE(d, before);
    for (std::size_t b = 0; b < d.size(); ++b) {
      std::vector<Entry> block;
      for (std::size_t t = b * kDigestBlock; t < std::min<std::size_t>((b + 1) * kDigestBlock, 150); ++t)
        block.push_back(agent.entry(static_cast<TaskIndex>(t)));
      EXPECT_EQ(d[b], block_digest(block, static_cast<int>(b * kDigestBlock))) << a << " " << b;
      EXPECT_EQ(agent.block_changed_at(b), 1.0);
    }
  }
  // The final views agree on every entry: equal digests.
  for (std::size_t b = 0; b < digest_blocks(150); ++b) {
    const std::size_t first = b * kDigestBlock;
    const std::size_t count = std::min<std::size_t>(kDigestBlock, 150 - first);
    const std::uint64_t d0 = block_digest(std::span<const Entry>(views[0]).subspan(first, count), static_cast<int>(first));
    for (std::size_t a = 1; a < 4; ++a) {
      const bool same = std::equal(views[a].begin() + static_cast<long>(first),
                                   views[a].begin() + static_cast<long>(first + count), views[0].begin() + static_cast<long>(first));
      EXPECT_EQ(block_digest(std::span<const Entry>(views[a]).subspan(first, count), static_cast<int>(first)) == d0, same)
          << a << " " << b;
    }
  }
}

using testing::expect_valid;

// Two agents; every update of agent 1 to agent 0 is lost, and so are the
// first block answers of 1 to 0: agent 0 learns 1's bids only from a later
// block answer (a digest carries no entries).
TEST(AcbbaDigest, ALostBlockAnswerIsRepaired) {
  const Problem p = instances::generate({.family = Family::uniform, .agents = 2, .tasks = 20, .seed = 3});
  double first = 0.0;  // convergence time with no lost answer
  for (const int lost_answers : {0, 1, 3}) {
    Options o;
    o.heartbeat_mode = HeartbeatMode::digest;
    auto answers = std::make_shared<int>(0);
    o.drop = [answers, lost_answers](const net::Envelope& e, AgentIndex from, AgentIndex to) {
      if (from != 1 || to != 0) return false;
      if (e.kind == kBlockKind) return ++*answers <= lost_answers;
      return e.kind == kUpdateKind;
    };
    const Solution s = solve(p, o);
    const std::string what = std::to_string(lost_answers) + " lost answers";
    expect_valid(p, s, what);
    EXPECT_GT(*answers, lost_answers) << what;  // a later answer got through
    EXPECT_GT(s.stats.extra.at("block_messages"), 0.0) << what;
    EXPECT_GE(s.stats.extra.at("lost"), static_cast<double>(lost_answers)) << what;
    // A lost answer is asked for again by the next digest of 0, a heartbeat
    // period (10 s here) later: each lost answer delays the convergence.
    if (lost_answers == 0) first = s.stats.extra.at("simulated_time_s");
    EXPECT_GE(s.stats.extra.at("simulated_time_s"), first + 10.0 * lost_answers - 1e-9) << what;
  }
}

// With every heartbeat a digest, the heartbeat bytes are the digests'
// (16 + 8 per block); block answers are counted on their own.
TEST(AcbbaDigest, DigestsAreCountedAsHeartbeatsAndAnswersOnTheirOwn) {
  const Problem p = instances::generate({.family = Family::uniform, .agents = 6, .tasks = 130, .seed = 1});
  Options o;
  o.heartbeat_mode = HeartbeatMode::digest;
  o.network.latency = net::parse_latency("1~0.5");
  o.network.loss = 0.1;
  const Solution s = solve(p, o);
  expect_valid(p, s, "digest");
  const double heartbeat_messages = s.stats.extra.at("heartbeat_messages");
  EXPECT_GT(heartbeat_messages, 0.0);
  EXPECT_EQ(s.stats.extra.at("heartbeat_bytes"), heartbeat_messages * static_cast<double>(digest_bytes(3)));
  EXPECT_EQ(s.stats.extra.at("update_messages") + heartbeat_messages + s.stats.extra.at("block_messages"),
            static_cast<double>(s.stats.messages.value_or(0)));
  EXPECT_EQ(s.stats.extra.at("update_bytes") + s.stats.extra.at("heartbeat_bytes") + s.stats.extra.at("block_bytes"),
            static_cast<double>(s.stats.bytes.value_or(0)));
  // Full mode, the default: no block answers, no digest statistics.
  Options full = o;
  full.heartbeat_mode = HeartbeatMode::full;
  EXPECT_EQ(Options{}.heartbeat_mode, HeartbeatMode::full);
  const Solution f = solve(p, full);
  EXPECT_EQ(f.stats.extra.at("block_messages"), 0.0);
  EXPECT_EQ(f.stats.extra.at("digest_mismatches"), 0.0);
}

// While updates are still propagating, digests differ from the views they
// reach; without the settle time every such difference is answered (a storm
// of block answers), with it the busy blocks are not answered
// (docs/acbba.md "Digest heartbeats": 100 x 2000 jitter, 85 338 block
// transmissions against 495). Here no answer at all is needed, and the
// digest run sends a fraction of the full run's bytes.
TEST(AcbbaDigest, TheSettleTimeKeepsBusyAgentsFromAnsweringDigests) {
  const Problem p = instances::generate({.family = Family::uniform, .agents = 20, .tasks = 300, .seed = 1, .max_bundle = 6});
  Options o;
  o.network.latency = net::parse_latency("0.01~0.005");
  o.heartbeat_mode = HeartbeatMode::digest;
  const Solution settled = solve(p, o);
  o.digest_settle_s = 0.0;
  const Solution eager = solve(p, o);
  o.heartbeat_mode = HeartbeatMode::full;
  const Solution full = solve(p, o);
  for (const Solution* s : {&settled, &eager, &full}) expect_valid(p, *s, s->options.at("heartbeat_mode"));
  EXPECT_GT(settled.stats.extra.at("digest_unsettled"), 0.0);
  EXPECT_EQ(eager.stats.extra.at("digest_unsettled"), 0.0);
  EXPECT_GT(eager.stats.extra.at("block_bytes"), 10.0 * settled.stats.extra.at("block_bytes"));
  EXPECT_LT(4 * settled.stats.bytes.value_or(0), full.stats.bytes.value_or(0));
}

TEST(AcbbaDigest, SameSeedSameRun) {
  const Problem p = instances::generate({.agents = 8, .tasks = 100, .seed = 4, .network = NetworkShape::ring});
  for (const double loss : {0.0, 0.1, 0.3}) {
    Options o;
    o.heartbeat_mode = HeartbeatMode::digest;
    o.network.latency = net::parse_latency("1~0.5");
    o.network.loss = loss;
    o.network.seed = 7;
    o.max_messages = 50000;
    const Solution a = solve(p, o);
    const Solution b = solve(p, o);
    EXPECT_EQ(a.plans, b.plans) << loss;
    EXPECT_EQ(a.stats.messages, b.stats.messages) << loss;
    EXPECT_EQ(a.stats.bytes, b.stats.bytes) << loss;
    EXPECT_EQ(a.stats.extra, b.stats.extra) << loss;
  }
}

}  // namespace
}  // namespace teamtask::acbba
