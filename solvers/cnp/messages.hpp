#pragma once
// The messages of the Contract Net Protocol (seed 1.2; FIPA Contract Net
// Interaction Protocol, FIPA SC00029H) and their size model.
//
// Every auction is one conversation with its own id; every message names the
// conversation it belongs to. docs/cnp.md draws the message flow.

#include <cstdint>
#include <vector>

#include "model/problem.hpp"

namespace teamtask::cnp {

/// FIPA performatives used by the protocol. The first seven are the Contract
/// Net flow; the last three serve fault recovery and sub-contracting.
enum class Performative : std::uint8_t {
  cfp,              ///< call for proposals: the announcement (task, deadline, reserve)
  propose,          ///< a bid: the bidder's marginal insertion score (seed 1.6)
  refuse,           ///< the bidder is not capable or not interested
  accept_proposal,  ///< the award (retransmitted until answered)
  reject_proposal,  ///< informs a losing bidder
  inform_done,      ///< the winner inserted the task (commits the award)
  failure,          ///< the winner could not insert it any more (expediting failed)
  query_ref,        ///< recovery: "which of these tasks do you hold?"
  inform_ref,       ///< recovery: the answer to query_ref
  inform_transfer,  ///< sub-contracting: holder tells the task's manager who holds it now
};
inline constexpr int kNumPerformatives = 10;

/// FIPA name ("cfp", "accept-proposal", ...).
const char* to_string(Performative p);
/// Statistics key: "messages_cfp", "messages_accept_proposal", ...
const char* stats_key(Performative p);

/// Conversation id: initiator index in the high 32 bits, the initiator's own
/// counter in the low 32 bits; unique without coordination.
using ConversationId = std::uint64_t;

inline constexpr AgentIndex kBroadcast = -2;  ///< receiver of a cfp: every reachable agent

/// What an auction is for.
enum class AuctionKind : std::uint8_t {
  allocation,   ///< the task's manager looks for a holder (reserve 0)
  subcontract,  ///< the holder offers its task; only a bid above its reserve wins (seed 1.2.5)
};

/// Why a contractor refuses a cfp (carried for traces and tests).
enum class RefuseReason : std::uint8_t {
  incapable,     ///< wrong type
  full,          ///< bundle at L_t
  infeasible,    ///< no feasible insertion position
  unprofitable,  ///< best marginal <= the reserve
  held,          ///< the bidder already holds the task
  busy,          ///< the bidder is handing over a task of its own
};

struct Message {
  Performative type = Performative::cfp;
  ConversationId conversation = 0;
  AgentIndex sender = kNone;
  AgentIndex receiver = kNone;  ///< final receiver, or kBroadcast
  TaskIndex task = kNone;
  AuctionKind kind = AuctionKind::allocation;
  /// cfp / accept: reserve (a winning bid must exceed it); propose: the bid;
  /// inform_done: the start time of the inserted task.
  double value = 0.0;
  long long deadline = 0;         ///< cfp: bid deadline in protocol time
  AgentIndex manager = kNone;     ///< cfp / accept / inform_transfer: the task's manager
  AgentIndex holder = kNone;      ///< inform_transfer: the new holder
  RefuseReason reason = RefuseReason::incapable;  ///< refuse only
  std::vector<TaskIndex> tasks;   ///< query_ref: asked; inform_ref: held among them
};

/// Size model (bytes per hop): a 20-byte header (performative 1, flags 3,
/// conversation 8, sender 4, receiver 4) plus the body: cfp 88 (task
/// specification 72: id, type code, value, start, end, duration, x, y, z,
/// discount; deadline 8; reserve 8), propose 12 (task, bid), refuse 5 (task,
/// reason), accept 16 (task, reserve, manager), reject 4, inform-done 12
/// (task, time), failure 4, inform-transfer 12 (task, manager, holder),
/// query-ref / inform-ref 4 + 4 per task.
long long message_bytes(const Message& m);

}  // namespace teamtask::cnp
