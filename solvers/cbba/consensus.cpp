#include "solvers/cbba/consensus.hpp"

#include <algorithm>
#include <cassert>

#include "solvers/cbba/bid_rule.hpp"

namespace teamtask::cbba {

const char* to_string(Row row) {
  switch (row) {
    case Row::k_i: return "k/i";
    case Row::k_k: return "k/k";
    case Row::k_m: return "k/m";
    case Row::k_none: return "k/none";
    case Row::i_i: return "i/i";
    case Row::i_k: return "i/k";
    case Row::i_m: return "i/m";
    case Row::i_none: return "i/none";
    case Row::m_i: return "m/i";
    case Row::m_k: return "m/k";
    case Row::m_m: return "m/m";
    case Row::m_n: return "m/n";
    case Row::m_none: return "m/none";
    case Row::none_i: return "none/i";
    case Row::none_k: return "none/k";
    case Row::none_m: return "none/m";
    case Row::none_none: return "none/none";
  }
  return "?";
}

namespace {

inline Row classify_row(AgentIndex k, AgentIndex z_kj, AgentIndex i, AgentIndex z_ij) {
  // Receiver column: 0 = i, 1 = k, 2 = third agent, 3 = none.
  auto column = [&](AgentIndex z) { return z == i ? 0 : z == k ? 1 : z == kNone ? 3 : 2; };
  const int c = column(z_ij);
  if (z_kj == k) return static_cast<Row>(static_cast<int>(Row::k_i) + c);
  if (z_kj == i) return static_cast<Row>(static_cast<int>(Row::i_i) + c);
  if (z_kj == kNone) return static_cast<Row>(static_cast<int>(Row::none_i) + c);
  if (c == 0) return Row::m_i;
  if (c == 1) return Row::m_k;
  if (c == 3) return Row::m_none;
  return z_ij == z_kj ? Row::m_m : Row::m_n;
}

/// decide() on the row values (z_kj, y_kj) and (z_ij, y_ij) and the two
/// agents' stamps, inlined into the message loops.
inline Action decide_row(AgentIndex k, AgentIndex zk, double yk, const Stamp* sk, AgentIndex i,
                         AgentIndex zi, double yi, const Stamp* si) {
  // "s_ka > s_ia": the sender has newer information about agent a.
  auto newer = [&](AgentIndex a) { return sk[a] > si[a]; };
  auto older = [&](AgentIndex a) { return si[a] > sk[a]; };
  auto higher = [&] { return beats(yk, zk, yi, zi); };

  switch (classify_row(k, zk, i, zi)) {
    case Row::k_i: return higher() ? Action::update : Action::leave;
    case Row::k_k: return Action::update;
    case Row::k_m: return (newer(zi) || higher()) ? Action::update : Action::leave;
    case Row::k_none: return Action::update;

    case Row::i_i: return Action::leave;
    case Row::i_k: return Action::reset;
    case Row::i_m: return newer(zi) ? Action::reset : Action::leave;
    case Row::i_none: return Action::leave;

    case Row::m_i: return (newer(zk) && higher()) ? Action::update : Action::leave;
    case Row::m_k: return newer(zk) ? Action::update : Action::reset;
    case Row::m_m: return newer(zk) ? Action::update : Action::leave;
    case Row::m_n:
      if (newer(zk) && newer(zi)) return Action::update;
      if (newer(zk) && higher()) return Action::update;
      if (newer(zi) && older(zk)) return Action::reset;
      return Action::leave;
    case Row::m_none: return newer(zk) ? Action::update : Action::leave;

    case Row::none_i: return Action::leave;
    case Row::none_k: return Action::update;
    case Row::none_m: return newer(zi) ? Action::update : Action::leave;
    case Row::none_none: return Action::leave;
  }
  return Action::leave;
}

}  // namespace

Row classify(AgentIndex k, AgentIndex z_kj, AgentIndex i, AgentIndex z_ij) {
  return classify_row(k, z_kj, i, z_ij);
}

Action decide(AgentIndex k, const BeliefView& sender, AgentIndex i, const BeliefView& receiver,
              TaskIndex j) {
  return decide_row(k, sender.z[j], sender.y[j], sender.s.data(), i, receiver.z[j], receiver.y[j],
                    receiver.s.data());
}

void ReceiverMemory::init(const Problem& /*problem*/, const net::Graph& graph, AgentIndex self) {
  mark.assign(graph.neighbours(self).size(), -1);
  raised.init(graph.neighbours(self).size());
  floor = 0;
  floor_round = -1;
}

namespace {

/// The receiver's current (z_ij, y_ij): while staging (docs/cbba.md "Agents
/// and their state") the staged value where there is one, else its row.
template <bool Staged>
[[gnu::always_inline]] inline AgentState::Belief current_belief(const AgentState& receiver, TaskIndex j) {
  if constexpr (Staged) {
    return receiver.staged_belief(j);
  } else {
    return {receiver.z()[j], receiver.y()[j]};
  }
}

/// Writes (z_ij, y_ij): staged while staging, else into the row.
template <bool Staged>
[[gnu::always_inline]] inline void adopt(AgentState& receiver, TaskIndex j, AgentIndex winner, double bid) {
  if constexpr (Staged) {
    receiver.stage_belief(j, winner, bid);
  } else {
    receiver.set_belief(j, winner, bid);
  }
}

}  // namespace

template <bool Staged>
void receive_rows(AgentState& receiver, ReceiverMemory& memory, int slot, const Message& msg,
                  Stamp round, ConsensusScan scan, ConsensusCounters& counters) {
  const AgentIndex i = receiver.self();
  const AgentIndex k = msg.sender;
  const long long now = receiver.events();
  std::vector<Stamp>& s = receiver.s_mut();
  SlotLists& raised = memory.raised;
  // In a static network, once the receiver's stamps have been complete since
  // round - 2, the n with s_kn > s_in are those of last round (docs/cbba.md,
  // "Steady timestamps"): `raised` of this slot.
  const bool steady = scan == ConsensusScan::sparse && receiver.complete_since <= round - 2;

  // Which task rows to decide. A row whose outcome cannot change the
  // receiver is skipped (docs/cbba.md, "Sparse consensus").
  const long long nt = receiver.num_tasks();
  // Is k the only agent a (!= i) with s_ka > s_ia? Then every row that can
  // act has k as the sender's or the receiver's winner (docs/cbba.md).
  // nobody_else: every stamp of the sender about a third agent is at most
  // one the receiver already holds (no stamp scan needed).
  bool nobody_else = false;
  bool only_k = false;
  if (scan == ConsensusScan::sparse) {
    if (memory.floor_round != round) {
      memory.floor = kNever;
      for (AgentIndex a = 0; a < static_cast<AgentIndex>(s.size()); ++a) {
        if (a != i) memory.floor = std::min(memory.floor, s[a]);
      }
      memory.floor_round = round;
    }
    nobody_else = msg.others_max <= memory.floor;
    if (nobody_else) {
      only_k = true;
    } else if (steady) {
#ifndef NDEBUG
      for (AgentIndex a = 0; a < static_cast<AgentIndex>(s.size()); ++a) {
        if (a == i || a == k) continue;
        const std::span<const AgentIndex> last = raised.get(slot);
        assert((msg.s[a] > s[a]) == (std::find(last.begin(), last.end(), a) != last.end()));
      }
#endif
      only_k = raised.get(slot).empty();
    } else {
      only_k = true;
      for (AgentIndex a = 0; a < static_cast<AgentIndex>(s.size()) && only_k; ++a) {
        if (a != i && a != k && msg.s[a] > s[a]) only_k = false;
      }
    }
  }
  const long long winner_rows =
      only_k ? static_cast<long long>(msg.own.size()) + receiver.won_count(k) : nt;
  // The winner lists read the sender's compact own list and the receiver's
  // rows, and rarely the sender's full rows (each of those is a cache miss
  // when agents are many): preferred whenever they apply.
  const bool by_winner = only_k && winner_rows < nt;
  // The sender's rows as published; the receiver's current beliefs (its
  // rows or what it staged since the publication, AgentState::belief).
  const AgentIndex* zk = msg.z.data();
  const double* yk = msg.y.data();
  const Stamp* sk = msg.s.data();
  const Stamp* si = s.data();  // s never reallocates
  // Decides one row that is not equal. The row lambdas (apply,
  // decide_unless_equal, consider) are forced inline: called out of line,
  // their closures (a dozen references) were built on the stack at every
  // message, about 28 instructions, even by the messages that decide no row
  // through them (docs/cbba.md, "Back under 20 M").
  auto apply = [&](TaskIndex j, const AgentState::Belief& b) __attribute__((always_inline)) {
    ++counters.decisions;
    switch (decide_row(k, zk[j], yk[j], sk, i, b.z, b.y, si)) {
      case Action::leave: break;
      case Action::update: adopt<Staged>(receiver, j, zk[j], yk[j]); break;
      case Action::reset: adopt<Staged>(receiver, j, kNone, 0.0); break;
    }
  };
  // Equal rows (same z and y) never change anything (k/k, m/m update to the
  // same value; i/i, none/none leave): decides row j unless it is equal.
  auto decide_unless_equal = [&](TaskIndex j) __attribute__((always_inline)) {
    const AgentState::Belief b = current_belief<Staged>(receiver, j);
    if (zk[j] != b.z || yk[j] != b.y) apply(j, b);
  };
  if (by_winner) {
    // Every row of the table that can act names k or an agent a with
    // s_ka > s_ia as the sender's or the receiver's winner, and k is the
    // only such agent (docs/cbba.md, "Sparse consensus"). First the
    // sender's own rows (z_kj = k) from its compact list: rows k/i, k/k,
    // k/m, k/none, which update when the pair differs and the receiver
    // thinks k or nobody, or when the sender's bid beats (s_km > s_im never
    // holds here).
    int agreed = 0;  // own rows the receiver now gives k
    for (const Message::OwnBid& own : msg.own) {
      const TaskIndex j = own.task;
      const AgentState::Belief b = current_belief<Staged>(receiver, j);
      if (b.z == k && b.y == own.bid) {  // equal
        ++agreed;
        continue;
      }
      ++counters.decisions;
      const bool update = b.z == k || b.z == kNone || beats(own.bid, k, b.y, b.z);
      assert(update == (decide_row(k, zk[j], yk[j], sk, i, b.z, b.y, si) == Action::update));
      if (update) {
        adopt<Staged>(receiver, j, k, own.bid);
        ++agreed;
      }
    }
    // Then the rows the receiver believes k wins. Those the sender also
    // gives k were own rows: k/k updates, so each is equal now and is
    // skipped as such (no mark of visited rows is needed). Deciding one of
    // the others (i/k, m/k, none/k) resets it or gives it the sender's
    // winner, never k, so it leaves this list: the walk keeps its successor
    // first and meets every row once. When the list holds only the `agreed`
    // own rows (distinct tasks, all in it) there is nothing else to decide.
    if (receiver.won_count(k) != agreed) {
      for (TaskIndex j = receiver.first_won(k); j != kNone;) {
        const TaskIndex after = receiver.next_won(j);
        decide_unless_equal(j);
        j = after;
      }
    }
  } else {
    // [task] serial of the message that visited it: scratch of this thread
    // (a receive() call never spans threads).
    thread_local std::vector<std::uint32_t> visits;
    thread_local std::uint32_t serials = 0;
    if (visits.size() < static_cast<std::size_t>(nt)) visits.resize(static_cast<std::size_t>(nt), 0);
    if (++serials == 0) {  // wrapped: forget every old serial
      std::fill(visits.begin(), visits.end(), 0);
      serials = 1;
    }
    std::uint32_t* const seen = visits.data();  // no thread-local lookups in the loops
    const std::uint32_t serial = serials;
    const long long prev_mark = memory.mark[static_cast<std::size_t>(slot)];
    // Rows changed by either side since this neighbour's previous message.
    const bool stable = msg.complete_since <= round - 2 && receiver.complete_since <= round - 2 &&
                        prev_mark >= receiver.log_begin();
    const long long changed_rows =
        stable ? static_cast<long long>(msg.delta.size()) + (now - prev_mark) : nt;
    // A dense pass over every row (equal rows skipped) decides the same
    // rows that change anything as the sparse lists; it is cheaper when
    // those lists are long compared with N_t (sequential, no dedup).
    const bool dense = scan == ConsensusScan::exhaustive || changed_rows >= nt;
    if (dense) {
      for (TaskIndex j = 0; j < static_cast<TaskIndex>(nt); ++j) decide_unless_equal(j);
    } else {
      // Timestamps are shift-invariant now: a row that neither side changed
      // since this neighbour's previous message gives last round's outcome,
      // which changed nothing. Each listed row is decided at its first
      // visit when not equal (a row only changes when it is decided, so an
      // equal row stays equal; `seen` keeps a decided row from being
      // decided again).
      auto consider = [&](TaskIndex j) __attribute__((always_inline)) {
        if (seen[j] == serial) return;
        seen[j] = serial;
        decide_unless_equal(j);
      };
      for (const TaskIndex j : msg.delta) consider(j);
      for (long long e = prev_mark; e < now; ++e) consider(receiver.logged(e));
    }
  }

  // eq. 2.6 after the message: direct neighbour k -> this round; everyone
  // else -> the newest stamp heard (s only grows, so max over neighbours is
  // the running max over messages). In a static network, once the
  // receiver's stamps have been complete since round - 2, s_in before this
  // message and s_kn are both round - (a constant of i, k, n and the slot),
  // so s_kn > s_in holds for the same n as last round: only those are merged.
  if (steady) {
    for (const AgentIndex n : raised.get(slot)) s[n] = std::max(s[n], msg.s[n]);
  } else if (nobody_else) {
    // What the scan below finds: every msg.s[n] <= s[n] for n != k.
    raised.clear(slot);
    s[k] = std::max(s[k], round);
    if (msg.s[k] > s[k]) {
      s[k] = msg.s[k];
      raised.edit(slot).push_back(k);
    }
  } else {
    // s_ik is this round (set first: the sender's own stamp is not above
    // it, so k is not listed) and s_ii is not merged (restored after).
    raised.clear(slot);
    std::vector<AgentIndex>* list = nullptr;  // created at the first raise
    const Stamp own = s[i];
    s[k] = std::max(s[k], round);
    for (AgentIndex n = 0; n < static_cast<AgentIndex>(s.size()); ++n) {
      if (!(msg.s[n] > s[n])) continue;
      s[n] = msg.s[n];
      if (list == nullptr) list = &raised.edit(slot);
      list->push_back(n);
    }
    if (s[i] != own) {
      s[i] = own;
      list->erase(std::find(list->begin(), list->end(), i));
    }
  }
  s[k] = round;
  memory.mark[static_cast<std::size_t>(slot)] = now;
}

template void receive_rows<true>(AgentState&, ReceiverMemory&, int, const Message&, Stamp,
                                  ConsensusScan, ConsensusCounters&);
template void receive_rows<false>(AgentState&, ReceiverMemory&, int, const Message&, Stamp,
                                   ConsensusScan, ConsensusCounters&);

}  // namespace teamtask::cbba
