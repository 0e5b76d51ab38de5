// One test per row of the decision table of seed 2.5.1 (and per branch of
// its conditional rows), from hand-made beliefs of a sender k and a receiver
// i about one task, with third agents m and n.

#include <array>

#include <gtest/gtest.h>

#include "solvers/cbba/consensus.hpp"

namespace teamtask::cbba {
namespace {

constexpr AgentIndex M = 0;  // a third agent
constexpr AgentIndex I = 1;  // the receiver
constexpr AgentIndex K = 2;  // the sender
constexpr AgentIndex N = 3;  // a fourth agent
constexpr TaskIndex J = 0;   // the task

/// One agent's belief about task J plus its timestamps about agents 0..3.
struct Side {
  AgentIndex z = kNone;
  double y = 0.0;
  std::array<Stamp, 4> s{5, 5, 5, 5};
};

struct Case {
  Side sender;
  Side receiver;
  AgentIndex k = K;
  AgentIndex i = I;

  Action decide() const {
    const std::array<AgentIndex, 1> zk{sender.z}, zi{receiver.z};
    const std::array<double, 1> yk{sender.y}, yi{receiver.y};
    const BeliefView s{zk, yk, sender.s};
    const BeliefView r{zi, yi, receiver.s};
    return cbba::decide(k, s, i, r, J);
  }
  Row row() const { return classify(k, sender.z, i, receiver.z); }
};

/// Sender's stamps newer about agent a than the receiver's.
Side with_newer(Side side, AgentIndex a) {
  side.s[a] = 9;
  return side;
}
/// Stamps about agent a older than the default.
Side with_older(Side side, AgentIndex a) {
  side.s[a] = 1;
  return side;
}

// --- sender thinks k (itself) -----------------------------------------------

TEST(DecisionTable, SenderK_ReceiverI_UpdatesWhenSenderBidBeats) {
  const Case higher{.sender = {.z = K, .y = 10}, .receiver = {.z = I, .y = 8}};
  EXPECT_EQ(higher.row(), Row::k_i);
  EXPECT_EQ(higher.decide(), Action::update);
  const Case lower{.sender = {.z = K, .y = 7}, .receiver = {.z = I, .y = 8}};
  EXPECT_EQ(lower.decide(), Action::leave);
  // Equal bids: the lower agent index wins (docs/spec.md §3).
  const Case tie_receiver_lower{.sender = {.z = K, .y = 8}, .receiver = {.z = I, .y = 8}};
  EXPECT_EQ(tie_receiver_lower.decide(), Action::leave);
  const Case tie_sender_lower{.sender = {.z = M, .y = 8}, .receiver = {.z = I, .y = 8}, .k = M};
  EXPECT_EQ(tie_sender_lower.row(), Row::k_i);
  EXPECT_EQ(tie_sender_lower.decide(), Action::update);
}

TEST(DecisionTable, SenderK_ReceiverK_Updates) {
  const Case c{.sender = {.z = K, .y = 3}, .receiver = {.z = K, .y = 8}};
  EXPECT_EQ(c.row(), Row::k_k);
  EXPECT_EQ(c.decide(), Action::update);  // even to a lower bid: k knows its own bid
}

TEST(DecisionTable, SenderK_ReceiverM_UpdatesWhenNewerAboutMOrHigher) {
  const Case newer{.sender = with_newer({.z = K, .y = 3}, M), .receiver = {.z = M, .y = 8}};
  EXPECT_EQ(newer.row(), Row::k_m);
  EXPECT_EQ(newer.decide(), Action::update);
  const Case higher{.sender = {.z = K, .y = 9}, .receiver = {.z = M, .y = 8}};
  EXPECT_EQ(higher.decide(), Action::update);
  const Case neither{.sender = {.z = K, .y = 3}, .receiver = {.z = M, .y = 8}};
  EXPECT_EQ(neither.decide(), Action::leave);
  // Equal bid, m has the lower index: m keeps it.
  const Case tie{.sender = {.z = K, .y = 8}, .receiver = {.z = M, .y = 8}};
  EXPECT_EQ(tie.decide(), Action::leave);
}

TEST(DecisionTable, SenderK_ReceiverNone_Updates) {
  const Case c{.sender = {.z = K, .y = 3}, .receiver = {.z = kNone, .y = 0}};
  EXPECT_EQ(c.row(), Row::k_none);
  EXPECT_EQ(c.decide(), Action::update);
}

// --- sender thinks i (the receiver) -------------------------------------------

TEST(DecisionTable, SenderI_ReceiverI_Leaves) {
  const Case c{.sender = {.z = I, .y = 5}, .receiver = {.z = I, .y = 5}};
  EXPECT_EQ(c.row(), Row::i_i);
  EXPECT_EQ(c.decide(), Action::leave);
}

TEST(DecisionTable, SenderI_ReceiverK_Resets) {
  const Case c{.sender = {.z = I, .y = 5}, .receiver = {.z = K, .y = 6}};
  EXPECT_EQ(c.row(), Row::i_k);
  EXPECT_EQ(c.decide(), Action::reset);
}

TEST(DecisionTable, SenderI_ReceiverM_ResetsWhenNewerAboutM) {
  const Case newer{.sender = with_newer({.z = I, .y = 5}, M), .receiver = {.z = M, .y = 6}};
  EXPECT_EQ(newer.row(), Row::i_m);
  EXPECT_EQ(newer.decide(), Action::reset);
  const Case same{.sender = {.z = I, .y = 5}, .receiver = {.z = M, .y = 6}};
  EXPECT_EQ(same.decide(), Action::leave);
  const Case older{.sender = with_older({.z = I, .y = 9}, M), .receiver = {.z = M, .y = 6}};
  EXPECT_EQ(older.decide(), Action::leave);
}

TEST(DecisionTable, SenderI_ReceiverNone_Leaves) {
  const Case c{.sender = {.z = I, .y = 5}, .receiver = {.z = kNone, .y = 0}};
  EXPECT_EQ(c.row(), Row::i_none);
  EXPECT_EQ(c.decide(), Action::leave);
}

// --- sender thinks m (a third agent) -------------------------------------------

TEST(DecisionTable, SenderM_ReceiverI_UpdatesWhenNewerAndHigher) {
  const Case both{.sender = with_newer({.z = M, .y = 9}, M), .receiver = {.z = I, .y = 8}};
  EXPECT_EQ(both.row(), Row::m_i);
  EXPECT_EQ(both.decide(), Action::update);
  const Case only_newer{.sender = with_newer({.z = M, .y = 7}, M), .receiver = {.z = I, .y = 8}};
  EXPECT_EQ(only_newer.decide(), Action::leave);
  const Case only_higher{.sender = {.z = M, .y = 9}, .receiver = {.z = I, .y = 8}};
  EXPECT_EQ(only_higher.decide(), Action::leave);
  // Equal bid and newer: m (index 0) beats i (index 1).
  const Case tie{.sender = with_newer({.z = M, .y = 8}, M), .receiver = {.z = I, .y = 8}};
  EXPECT_EQ(tie.decide(), Action::update);
}

TEST(DecisionTable, SenderM_ReceiverK_UpdatesWhenNewerElseResets) {
  const Case newer{.sender = with_newer({.z = M, .y = 2}, M), .receiver = {.z = K, .y = 8}};
  EXPECT_EQ(newer.row(), Row::m_k);
  EXPECT_EQ(newer.decide(), Action::update);
  const Case not_newer{.sender = {.z = M, .y = 9}, .receiver = {.z = K, .y = 8}};
  EXPECT_EQ(not_newer.decide(), Action::reset);
}

TEST(DecisionTable, SenderM_ReceiverM_UpdatesWhenNewer) {
  const Case newer{.sender = with_newer({.z = M, .y = 2}, M), .receiver = {.z = M, .y = 8}};
  EXPECT_EQ(newer.row(), Row::m_m);
  EXPECT_EQ(newer.decide(), Action::update);
  const Case not_newer{.sender = {.z = M, .y = 9}, .receiver = {.z = M, .y = 8}};
  EXPECT_EQ(not_newer.decide(), Action::leave);
}

TEST(DecisionTable, SenderM_ReceiverN_NewerAboutBothUpdates) {
  const Case c{.sender = with_newer(with_newer({.z = M, .y = 2}, M), N),
               .receiver = {.z = N, .y = 8}};
  EXPECT_EQ(c.row(), Row::m_n);
  EXPECT_EQ(c.decide(), Action::update);  // even to a lower bid
}

TEST(DecisionTable, SenderM_ReceiverN_NewerAboutMAndHigherUpdates) {
  const Case c{.sender = with_newer({.z = M, .y = 9}, M), .receiver = {.z = N, .y = 8}};
  EXPECT_EQ(c.row(), Row::m_n);
  EXPECT_EQ(c.decide(), Action::update);
  const Case lower{.sender = with_newer({.z = M, .y = 7}, M), .receiver = {.z = N, .y = 8}};
  EXPECT_EQ(lower.decide(), Action::leave);
}

TEST(DecisionTable, SenderM_ReceiverN_NewerAboutNOlderAboutMResets) {
  const Case c{.sender = with_older(with_newer({.z = M, .y = 9}, N), M),
               .receiver = {.z = N, .y = 8}};
  EXPECT_EQ(c.row(), Row::m_n);
  EXPECT_EQ(c.decide(), Action::reset);
  // Newer about n but *equal* about m: none of the three clauses holds.
  const Case equal_m{.sender = with_newer({.z = M, .y = 9}, N), .receiver = {.z = N, .y = 8}};
  EXPECT_EQ(equal_m.decide(), Action::leave);
}

TEST(DecisionTable, SenderM_ReceiverN_OtherwiseLeaves) {
  const Case same{.sender = {.z = M, .y = 9}, .receiver = {.z = N, .y = 8}};
  EXPECT_EQ(same.row(), Row::m_n);
  EXPECT_EQ(same.decide(), Action::leave);  // higher but not newer
  const Case older{.sender = with_older(with_older({.z = M, .y = 9}, M), N),
                   .receiver = {.z = N, .y = 8}};
  EXPECT_EQ(older.decide(), Action::leave);
}

TEST(DecisionTable, SenderM_ReceiverNone_UpdatesWhenNewer) {
  const Case newer{.sender = with_newer({.z = M, .y = 2}, M), .receiver = {.z = kNone, .y = 0}};
  EXPECT_EQ(newer.row(), Row::m_none);
  EXPECT_EQ(newer.decide(), Action::update);
  const Case not_newer{.sender = {.z = M, .y = 2}, .receiver = {.z = kNone, .y = 0}};
  EXPECT_EQ(not_newer.decide(), Action::leave);
}

// --- sender thinks none ------------------------------------------------------------

TEST(DecisionTable, SenderNone_ReceiverI_Leaves) {
  const Case c{.sender = {.z = kNone, .y = 0}, .receiver = {.z = I, .y = 4}};
  EXPECT_EQ(c.row(), Row::none_i);
  EXPECT_EQ(c.decide(), Action::leave);
}

TEST(DecisionTable, SenderNone_ReceiverK_Updates) {
  const Case c{.sender = {.z = kNone, .y = 0}, .receiver = {.z = K, .y = 4}};
  EXPECT_EQ(c.row(), Row::none_k);
  EXPECT_EQ(c.decide(), Action::update);  // k itself says it does not hold j
}

TEST(DecisionTable, SenderNone_ReceiverM_UpdatesWhenNewer) {
  const Case newer{.sender = with_newer({.z = kNone, .y = 0}, M), .receiver = {.z = M, .y = 4}};
  EXPECT_EQ(newer.row(), Row::none_m);
  EXPECT_EQ(newer.decide(), Action::update);
  const Case not_newer{.sender = {.z = kNone, .y = 0}, .receiver = {.z = M, .y = 4}};
  EXPECT_EQ(not_newer.decide(), Action::leave);
}

TEST(DecisionTable, SenderNone_ReceiverNone_Leaves) {
  const Case c{.sender = {.z = kNone, .y = 0}, .receiver = {.z = kNone, .y = 0}};
  EXPECT_EQ(c.row(), Row::none_none);
  EXPECT_EQ(c.decide(), Action::leave);
}

TEST(DecisionTable, ClassifyCoversSeventeenRows) {
  // Every (sender, receiver) belief pair over {i, k, m, n, none} maps to one row.
  const std::array<AgentIndex, 5> who{I, K, M, N, kNone};
  int rows_seen = 0;
  std::array<bool, 17> seen{};
  for (AgentIndex zk : who) {
    for (AgentIndex zi : who) {
      const Row r = classify(K, zk, I, zi);
      if (!seen[static_cast<std::size_t>(r)]) ++rows_seen;
      seen[static_cast<std::size_t>(r)] = true;
    }
  }
  EXPECT_EQ(rows_seen, 17);
  EXPECT_STREQ(to_string(Row::m_n), "m/n");
}

}  // namespace
}  // namespace teamtask::cbba
