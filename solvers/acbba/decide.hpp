#pragma once
// The ACBBA receiver action table (Johnson, Ponda, Choi & How 2011, Table 1;
// docs/acbba.md "Decision table"): what a receiver i does with one task's
// entry in a message from sender k, and what it broadcasts in response.

#include "model/problem.hpp"

namespace teamtask::acbba {

/// One task's entry as an agent holds and sends it: believed winner, winning
/// bid and the time stamp of that bid (simulated seconds of the shared clock).
struct Entry {
  AgentIndex winner = kNone;
  double bid = 0.0;
  double time = 0.0;
  friend bool operator==(const Entry&, const Entry&) = default;
};

/// How the receiver changes its entry.
enum class Change {
  leave,        ///< keep it
  update,       ///< take the sender's entry (winner, bid, time)
  update_time,  ///< keep winner and bid (the receiver's own bid), stamp it with now
  reset,        ///< no winner, bid 0, stamped with now
};

/// What the receiver broadcasts about the task in response.
enum class Rebroadcast {
  none,       ///< nothing
  own,        ///< its entry after the change
  empty_now,  ///< an empty entry (no winner, bid 0) stamped with now
};

struct Decision {
  Change change = Change::leave;
  Rebroadcast broadcast = Rebroadcast::own;
  int row = 0;  ///< the table row (1..34) that applied; 0 for the default
  friend bool operator==(const Decision&, const Decision&) = default;
};

/// The table for one task: `sender` is k's entry as received, `receiver` is
/// i's entry (k != i). Rows (sender thinks / receiver thinks; m, n third
/// agents, m != n; "beats" is the bid rule of docs/spec.md §3):
///    1-3   k/i:  beats -> update, rebroadcast (1 higher, 2 tie won by k);
///                y_k < y_i -> update time when t_k >= t_i, else leave; rebroadcast (3)
///    4-6   k/k:  t_k > t_i -> update, rebroadcast; equal -> leave; older -> leave (no rebroadcast)
///    7-11  k/m:  higher & not older -> update (7); lower & not newer -> leave, rebroadcast (8);
///                equal bids -> the tie rule (9, docs/acbba.md); lower & newer -> update (10);
///                higher & older -> update (11); all rebroadcast
///    12    k/none: update, rebroadcast
///    13    i/i:  equal times -> leave, no rebroadcast (otherwise the default)
///    14    i/k:  reset, rebroadcast (the empty entry stamped now)
///    15    i/m:  leave, rebroadcast
///    16    i/none: leave, broadcast an empty entry stamped now
///   17-19  m/i:  as rows 1-3, but a better claim older than the receiver's bid is left (reading 4)
///    20    m/k:  update, rebroadcast
///   22-24  m/m:  newer -> update, rebroadcast; equal -> leave; older -> leave, rebroadcast
///   25-29  m/n:  as rows 7-10; higher & older -> leave, rebroadcast (29)
///    30    m/none: t_k >= t_i -> update, otherwise leave; rebroadcast (reading)
///    31    none/i: update time, rebroadcast (reading)     32 none/k: update, rebroadcast
///    33    none/m: t_k > t_i -> update, rebroadcast (otherwise the default)
///    34    none/none: leave, no rebroadcast
/// The default (row 0) is leave and rebroadcast. Rows 21 and 27 are not in
/// the 2011 table (docs/acbba.md). Times compare exactly (stamps are copied,
/// never recomputed, so "equal" is equality). Pure: reads only its arguments.
inline Decision decide(const Entry& sender, const Entry& receiver, AgentIndex i, AgentIndex k);

}  // namespace teamtask::acbba

#include "solvers/acbba/decide_rows.hpp"  // the definition, inline
