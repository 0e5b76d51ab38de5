// Message processing (seed 2.5, eq. 2.6) on a three-agent line 0 - 1 - 2:
// timestamps, and messages processed one after the other in ascending sender
// id, each against the receiver's state left by the previous one.

#include <algorithm>
#include <array>

#include <gtest/gtest.h>

#include "solvers/cbba/consensus.hpp"
#include "solvers/cbba/mailbox.hpp"
#include "tests/solvers/cbba/fixtures.hpp"
#include "net/graph.hpp"

namespace teamtask::cbba {
namespace {

/// The delivery phase of the runner: every receiver processes its
/// neighbours in ascending id with its writes staged, then the staged rows
/// take effect.
template <class Memory, class Outbox>
void deliver(const Problem& problem, std::vector<AgentState>& agents, Memory& memory,
             const Outbox& outbox, Stamp round, ConsensusScan scan, ConsensusCounters& counters) {
  const net::Graph graph = net::Graph::of(problem);
  AgentState::StagedRows staged;
  for (AgentIndex i = 0; i < static_cast<AgentIndex>(agents.size()); ++i) {
    const std::vector<AgentIndex>& nb = graph.neighbours(i);
    agents[i].begin_staging(staged);
    for (std::size_t slot = 0; slot < nb.size(); ++slot) {
      receive(agents[i], memory[i], static_cast<int>(slot), outbox[nb[slot]], round, scan, counters);
    }
    agents[i].end_staging();
  }
  for (auto& a : agents) a.apply_staged();
}

struct Line : ::testing::Test {
  Problem problem = testing::line_problem(3, 4, {{0, 1}, {1, 2}});
  std::vector<AgentState> agents;
  std::array<ReceiverMemory, 3> memory;
  std::array<Message, 3> outbox;
  ConsensusCounters counters;

  void SetUp() override {
    for (AgentIndex i = 0; i < 3; ++i) {
      agents.emplace_back(problem, i);
      memory[i].init(problem, net::Graph::of(problem), i);
    }
    for (AgentIndex i = 0; i < 3; ++i) init_message(problem, agents[i], outbox[i]);
  }
  /// Publication at the end of the building phase of `round`.
  void publish_all(Stamp round) {
    for (AgentIndex i = 0; i < 3; ++i) {
      agents[i].s_mut()[i] = round;
      publish(agents[i], round, outbox[i]);
    }
  }
  /// Every receiver processes its neighbours in ascending id (writes
  /// staged until all have read, as the runner does).
  void deliver_all(Stamp round, ConsensusScan scan = ConsensusScan::exhaustive) {
    deliver(problem, agents, memory, outbox, round, scan, counters);
  }
};

TEST_F(Line, DirectNeighboursGetTheRoundOthersTheNewestRelayedStamp) {
  publish_all(1);
  deliver_all(1);
  EXPECT_EQ(agents[1].s(), (std::vector<Stamp>{1, 1, 1}));
  EXPECT_EQ(agents[0].s(), (std::vector<Stamp>{1, 1, 0}));  // nothing about 2 yet
  EXPECT_EQ(agents[2].s(), (std::vector<Stamp>{0, 1, 1}));
  publish_all(2);
  deliver_all(2);
  // Agent 0 hears about 2 through 1, whose information is one round old.
  EXPECT_EQ(agents[0].s(), (std::vector<Stamp>{2, 2, 1}));
  EXPECT_EQ(agents[1].s(), (std::vector<Stamp>{2, 2, 2}));
  EXPECT_EQ(agents[2].s(), (std::vector<Stamp>{1, 2, 2}));
}

TEST_F(Line, LaterSenderIsComparedWithTheStateLeftByTheEarlierOne) {
  agents[0].set_belief(0, 0, 5.0);
  agents[2].set_belief(0, 2, 7.0);
  publish_all(1);
  deliver_all(1);
  // From 0: k/none -> update to (0, 5). From 2: k/m, not newer about 0
  // (1 just heard from 0 directly), but 7 beats 5 -> update.
  EXPECT_EQ(agents[1].z()[0], 2);
  EXPECT_EQ(agents[1].y()[0], 7.0);
}

TEST_F(Line, LowerLaterBidDoesNotOverwrite) {
  agents[0].set_belief(0, 0, 7.0);
  agents[2].set_belief(0, 2, 5.0);
  publish_all(1);
  deliver_all(1);
  EXPECT_EQ(agents[1].z()[0], 0);
  EXPECT_EQ(agents[1].y()[0], 7.0);
}

TEST_F(Line, RelayedWinnerTravelsOneHopPerRound) {
  agents[0].set_belief(1, 0, 9.0);
  publish_all(1);
  deliver_all(1);
  EXPECT_EQ(agents[1].z()[1], 0);
  EXPECT_EQ(agents[2].z()[1], kNone);
  publish_all(2);
  deliver_all(2);
  // Row m/none with s_10 = 1 > s_20 = 0: update.
  EXPECT_EQ(agents[2].z()[1], 0);
  EXPECT_EQ(agents[2].y()[1], 9.0);
}

TEST_F(Line, SparseScanMatchesExhaustiveOnTheSameMessages) {
  Problem p2 = testing::line_problem(3, 4, {{0, 1}, {1, 2}});
  // Two copies of the same three agents, one processed each way.
  std::vector<AgentState> copy;
  std::array<ReceiverMemory, 3> copy_memory;
  std::array<Message, 3> copy_outbox;
  for (AgentIndex i = 0; i < 3; ++i) {
    copy.emplace_back(p2, i);
    copy_memory[i].init(p2, net::Graph::of(p2), i);
  }
  for (AgentIndex i = 0; i < 3; ++i) init_message(p2, copy[i], copy_outbox[i]);
  const std::array<std::array<double, 3>, 4> bids{{{5, 0, 7}, {9, 2, 0}, {0, 3, 3}, {1, 1, 1}}};
  for (TaskIndex j = 0; j < 4; ++j) {
    for (AgentIndex i = 0; i < 3; ++i) {
      if (bids[j][i] > 0) {
        agents[i].set_belief(j, i, bids[j][i]);
        copy[i].set_belief(j, i, bids[j][i]);
      }
    }
  }
  for (Stamp round = 1; round <= 5; ++round) {
    publish_all(round);
    deliver_all(round, ConsensusScan::exhaustive);
    for (AgentIndex i = 0; i < 3; ++i) {
      copy[i].s_mut()[i] = round;
      publish(copy[i], round, copy_outbox[i]);
    }
    deliver(p2, copy, copy_memory, copy_outbox, round, ConsensusScan::sparse, counters);
    for (AgentIndex i = 0; i < 3; ++i) {
      EXPECT_EQ(agents[i].z(), copy[i].z()) << "round " << round << " agent " << i;
      EXPECT_EQ(agents[i].y(), copy[i].y()) << "round " << round << " agent " << i;
      EXPECT_EQ(agents[i].s(), copy[i].s()) << "round " << round << " agent " << i;
    }
  }
  // Everyone agrees in the end: the highest bid per task.
  for (AgentIndex i = 0; i < 3; ++i) {
    EXPECT_EQ(agents[i].z(), (std::vector<AgentIndex>{2, 0, 1, 0}));
  }
}

// Once an agent's stamps have been complete for two rounds the sparse scan
// merges only the stamps each neighbour raised in the previous round. On a
// tree and on a ring (stamps complete at different rounds per agent) the
// stamps equal the literal merge after every message, for many rounds.
TEST(SteadyStamps, EqualTheFullMergeAfterEveryMessage) {
  const std::vector<std::vector<std::pair<int, int>>> graphs{
      {{0, 1}, {1, 2}, {1, 3}, {3, 4}, {4, 5}, {2, 6}},
      {{0, 1}, {1, 2}, {2, 3}, {3, 4}, {4, 5}, {5, 6}, {6, 0}}};
  for (const auto& edges : graphs) {
    const Problem p = testing::line_problem(7, 4, edges);
    std::vector<AgentState> lit, lazy;
    std::vector<ReceiverMemory> lit_memory(7), lazy_memory(7);
    std::vector<Message> lit_outbox(7), lazy_outbox(7);
    for (AgentIndex i = 0; i < 7; ++i) {
      lit.emplace_back(p, i);
      lazy.emplace_back(p, i);
      lit_memory[i].init(p, net::Graph::of(p), i);
      lazy_memory[i].init(p, net::Graph::of(p), i);
    }
    for (AgentIndex i = 0; i < 7; ++i) {
      init_message(p, lit[i], lit_outbox[i]);
      init_message(p, lazy[i], lazy_outbox[i]);
    }
    AgentState::StagedRows lit_staged, lazy_staged;
    ConsensusCounters counters;
    int steady_checks = 0;
    for (Stamp round = 1; round <= 14; ++round) {
      for (AgentIndex i = 0; i < 7; ++i) {
        lit[i].s_mut()[i] = lazy[i].s_mut()[i] = round;
        publish(lit[i], round, lit_outbox[i]);
        publish(lazy[i], round, lazy_outbox[i]);
      }
      for (AgentIndex i = 0; i < 7; ++i) {
        const std::vector<AgentIndex> nb = net::Graph::of(p).neighbours(i);
        lit[i].begin_staging(lit_staged);
        lazy[i].begin_staging(lazy_staged);
        for (std::size_t slot = 0; slot < nb.size(); ++slot) {
          receive(lit[i], lit_memory[i], static_cast<int>(slot), lit_outbox[nb[slot]], round,
                  ConsensusScan::exhaustive, counters);
          receive(lazy[i], lazy_memory[i], static_cast<int>(slot), lazy_outbox[nb[slot]], round,
                  ConsensusScan::sparse, counters);
          ASSERT_EQ(lit[i].s(), lazy[i].s()) << "round " << round << " agent " << i;
          if (lazy[i].complete_since <= round - 2) ++steady_checks;
        }
        lit[i].end_staging();
        lazy[i].end_staging();
      }
      // As the runner does at the end of the delivery phase.
      for (AgentIndex i = 0; i < 7; ++i) {
        for (AgentState* a : {&lit[i], &lazy[i]}) {
          a->apply_staged();
          if (a->complete_since == kNever &&
              std::all_of(a->s().begin(), a->s().end(), [](Stamp x) { return x > 0; })) {
            a->complete_since = round;
          }
        }
      }
    }
    EXPECT_GT(steady_checks, 50);
  }
}

}  // namespace
}  // namespace teamtask::cbba
