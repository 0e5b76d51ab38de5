#pragma once
// Consensus (seed 2.5): the decision table of 2.5.1 as one pure function,
// and the processing of one received message including the timestamp
// update of eq. 2.6.

#include <cstdint>
#include <span>
#include <vector>

#include "model/problem.hpp"
#include "net/graph.hpp"
#include "solvers/cbba/agent_state.hpp"
#include "solvers/cbba/cbba.hpp"
#include "solvers/cbba/mailbox.hpp"

namespace teamtask::cbba {

/// Receiver action of seed 2.5.1: update (z_ij, y_ij) = (z_kj, y_kj), reset
/// (z_ij, y_ij) = (none, 0), or leave.
enum class Action { leave, update, reset };

/// The 17 rows of the table, "sender thinks / receiver thinks" (m, n are
/// third agents, m != n).
enum class Row {
  k_i, k_k, k_m, k_none,
  i_i, i_k, i_m, i_none,
  m_i, m_k, m_m, m_n, m_none,
  none_i, none_k, none_m, none_none,
};
const char* to_string(Row row);

/// The row of the table for task j (sender k's z_kj, receiver i's z_ij).
Row classify(AgentIndex k, AgentIndex z_kj, AgentIndex i, AgentIndex z_ij);

/// Seed 2.5.1 for task j of a message from sender k to receiver i. "y_kj >
/// y_ij" is "(y_kj, z_kj) beats (y_ij, z_ij)" (docs/spec.md §3, bid_rule.hpp);
/// "s_km > s_im" compares sender.s[m] with receiver.s[m]. Pure: reads only
/// its arguments. Rows:
///   k/i: beats -> update        k/k: update
///   k/m: s_km > s_im or beats -> update      k/none: update
///   i/i: leave    i/k: reset    i/m: s_km > s_im -> reset    i/none: leave
///   m/i: s_km > s_im and beats -> update
///   m/k: s_km > s_im -> update, else reset
///   m/m: s_km > s_im -> update       m/none: s_km > s_im -> update
///   m/n: s_km > s_im and s_kn > s_in -> update; s_km > s_im and beats ->
///        update; s_kn > s_in and s_im > s_km -> reset (first match)
///   none/i: leave   none/k: update   none/m: s_km > s_im -> update
///   none/none: leave
/// Every other case leaves.
Action decide(AgentIndex k, const BeliefView& sender, AgentIndex i, const BeliefView& receiver,
              TaskIndex j);

/// One list of agents per neighbour slot. A slot whose list was never
/// filled costs 4 bytes, not an empty vector's 24 (in a full network every
/// list stays empty, and a receiver has N_a - 1 slots).
class SlotLists {
 public:
  void init(std::size_t slots) {
    at_.assign(slots, -1);
    lists_.clear();
  }
  std::span<const AgentIndex> get(int slot) const {
    const int at = at_[static_cast<std::size_t>(slot)];
    if (at < 0) return {};
    return lists_[static_cast<std::size_t>(at)];
  }
  void clear(int slot) {
    const int at = at_[static_cast<std::size_t>(slot)];
    if (at >= 0) lists_[static_cast<std::size_t>(at)].clear();
  }
  /// The list of `slot`, created on first use (invalidates other slots' references).
  std::vector<AgentIndex>& edit(int slot) {
    int& at = at_[static_cast<std::size_t>(slot)];
    if (at < 0) {
      at = static_cast<int>(lists_.size());
      lists_.emplace_back();
    }
    return lists_[static_cast<std::size_t>(at)];
  }

 private:
  std::vector<int> at_;                          ///< [slot] index in lists_, -1: empty
  std::vector<std::vector<AgentIndex>> lists_;
};

/// What a receiver remembers between messages to skip work (its own memory,
/// never shared): per neighbour slot, its event clock when it began that
/// neighbour's message in the previous round. (Which rows one message has
/// visited is scratch of the thread running receive(), not per agent.)
struct ReceiverMemory {
  std::vector<long long> mark;        ///< [neighbour slot] event clock, -1 before round 1
  /// [neighbour slot] the agents n whose stamp s_in that neighbour's message
  /// raised (s_kn > s_in) when it was last merged.
  SlotLists raised;
  /// A lower bound of s_ia over a != i (stamps never decrease), taken at
  /// the first message of round `floor_round`.
  Stamp floor = 0;
  Stamp floor_round = -1;
  void init(const Problem& problem, const net::Graph& graph, AgentIndex self);
};

/// Counters of one consensus phase of one agent.
struct ConsensusCounters {
  long long decisions = 0;  ///< table rows evaluated
};

/// Processes the message `msg` of neighbour in slot `slot` (sender msg.sender)
/// received in round `round`: every task row through decide() and the
/// resulting update/reset, then the timestamps by eq. 2.6: s_in = max(s_in,
/// s_kn) for n != i and s_ik = round. With ConsensusScan::sparse only the
/// tasks whose row can change anything are decided (docs/cbba.md proves the
/// equivalence); the result is the same as with ConsensusScan::exhaustive.
/// Once the receiver's stamps have been complete since round - 2 the sparse
/// scan merges only the stamps this neighbour raised last round (the raised
/// set is shift-invariant then, docs/cbba.md); exhaustive merges all.
/// The receiver's writes are staged (AgentState::begin_staging) or go to its
/// rows (messages with copied rows, mailbox.hpp): one function for each, so
/// neither pays for the other's reads.
template <bool Staged>
void receive_rows(AgentState& receiver, ReceiverMemory& memory, int slot, const Message& msg,
                  Stamp round, ConsensusScan scan, ConsensusCounters& counters);
inline void receive(AgentState& receiver, ReceiverMemory& memory, int slot, const Message& msg,
                    Stamp round, ConsensusScan scan, ConsensusCounters& counters) {
  if (receiver.staging()) {
    receive_rows<true>(receiver, memory, slot, msg, round, scan, counters);
  } else {
    receive_rows<false>(receiver, memory, slot, msg, round, scan, counters);
  }
}

}  // namespace teamtask::cbba
