#pragma once
// Consensus messages (seed 2.5): what agent k sends its neighbours in a round,
// the (z_k, y_k, s_k) it holds at the end of that round's building phase.
// The runner owns one outbox per agent; the sender writes it (publish), the
// receivers read it. Above kCopiedRowsPairs agent-task pairs the (z_k, y_k)
// rows are not copied: the message shows the sender's own rows, which stay
// as published until the delivery phase ends (the sender's writes of that
// phase are staged, AgentState), so no receiver ever sees a row the sender
// changed after publishing. Up to it the message keeps a copy (12 bytes per
// pair) and receivers write their rows directly, which costs fewer
// instructions per row (docs/cbba.md, "Under 500 MB").

#include <span>
#include <vector>

#include "model/problem.hpp"
#include "solvers/cbba/agent_state.hpp"

namespace teamtask::cbba {

/// Read-only view of one agent's (z, y, s) rows, as consensus compares them.
struct BeliefView {
  std::span<const AgentIndex> z;  ///< [task] believed winner, kNone
  std::span<const double> y;      ///< [task] winning bid
  std::span<const Stamp> s;       ///< [agent] timestamps (eq. 2.6)
};

inline BeliefView view_of(const AgentState& a) { return {a.z(), a.y(), a.s()}; }

/// How messages hold the sender's rows (see above).
enum class Rows { copied, staged };
/// Largest N_a x N_t whose messages copy the rows by default (at most 12 MB
/// of copies; Options::copied_rows_pairs).
inline constexpr long long kCopiedRowsPairs = 1'000'000;
inline Rows rows_for(const Problem& problem, long long copied_rows_pairs = kCopiedRowsPairs) {
  const long long pairs = static_cast<long long>(problem.num_agents()) * problem.num_tasks();
  return pairs <= copied_rows_pairs ? Rows::copied : Rows::staged;
}

/// One agent's outgoing message, kept between rounds so that publishing costs
/// only the changes since the previous round. The content *is* the full
/// (z, y, s) snapshot; `delta` and `own` are an encoding aid that lets
/// receivers skip entries that cannot change anything (docs/cbba.md).
struct Message {
  /// One row the sender believes it wins itself: (j, z_kj = sender, y_kj).
  struct OwnBid {
    TaskIndex task;
    double bid;
  };
  // The members every receiver reads first, together.
  AgentIndex sender = kNone;
  Stamp round = 0;                 ///< round it was published in
  Stamp complete_since = kNever;   ///< sender's AgentState::complete_since
  Stamp others_max = 0;            ///< max of s[a] over a != sender
  std::vector<OwnBid> own;         ///< the rows with z == sender, compact
  std::vector<TaskIndex> delta;    ///< tasks whose (z, y) may differ from the previous message
  std::span<const AgentIndex> z;   ///< [task] z_k at publication: the sender's rows or z_copy (see above)
  std::span<const double> y;       ///< [task] y_k at publication: the sender's rows or y_copy
  std::vector<Stamp> s;            ///< [agent] s_k at publication (a copy: merged while delivering)
  long long published_events = 0;  ///< sender's event clock at publication
  Rows rows = Rows::staged;
  std::vector<AgentIndex> z_copy;  ///< Rows::copied: [task] z_k at publication
  std::vector<double> y_copy;      ///< Rows::copied: [task] y_k at publication

  BeliefView view() const { return {z, y, s}; }
};

/// Sizes `msg` for the problem (empty beliefs); with Rows::staged makes
/// `sender` remember what it published (AgentState::track_publication).
/// Call it before the sender's first set_belief.
void init_message(const Problem& problem, AgentState& sender, Message& msg,
                  Rows rows = Rows::staged);

/// Writes agent's current (z, y, s) into its outbox for `round`. With
/// Rows::staged, until the agent's next set_belief outside staging, the
/// message reads its rows.
void publish(AgentState& agent, Stamp round, Message& msg);

}  // namespace teamtask::cbba
