#pragma once
// The rows of the ACBBA receiver table (docs/acbba.md "Decision table"),
// inline: decide() runs once per received entry that differs from the held
// one (25 M times on 100 x 2000 with jitter, docs/acbba.md "Known limits").
// Included by decide.hpp only.

#include "solvers/cbba/bid_rule.hpp"

namespace teamtask::acbba {
namespace table {

constexpr Decision update(int row) { return {Change::update, Rebroadcast::own, row}; }
constexpr Decision leave(int row) { return {Change::leave, Rebroadcast::own, row}; }
constexpr Decision quiet(int row) { return {Change::leave, Rebroadcast::none, row}; }
constexpr Decision kDefault = leave(0);

/// "Update time": the receiver confirms its own bid with a stamp newer than
/// the losing entry; when its stamp is already newer, rebroadcasting it is
/// enough (Johnson 2012 pushes the stamp past the losing one;
/// docs/acbba.md "Readings").
inline Decision confirm(const Entry& s, const Entry& r, int row) {
  return s.time >= r.time ? Decision{Change::update_time, Rebroadcast::own, row} : leave(row);
}

/// Rows 1-3 and 17-19: the receiver believes it wins; the sender names
/// another. `relayed` (rows 17-19: the sender names a third agent): a better
/// claim older than the receiver's own bid is left (reading 4,
/// docs/acbba.md "Readings").
inline Decision contested(const Entry& s, const Entry& r, int first_row, bool relayed) {
  if (cbba::beats(s.bid, s.winner, r.bid, r.winner)) {
    const int row = s.bid > r.bid ? first_row : first_row + 1;
    return relayed && s.time < r.time ? leave(row) : update(row);
  }
  if (s.bid < r.bid) return confirm(s, r, first_row + 2);
  return kDefault;  // an equal bid the receiver wins by the tie rule: not in the table
}

/// Rows 4-6 and 22-24: both name the same winner; the newer stamp wins.
inline Decision agreed(const Entry& s, const Entry& r, int first_row, bool older_rebroadcasts) {
  if (s.time > r.time) return update(first_row);
  if (s.time == r.time) return quiet(first_row + 1);
  return older_rebroadcasts ? leave(first_row + 2) : quiet(first_row + 2);
}

/// Rows 7-11 and 25-29: two different winners, neither the receiver.
inline Decision two_winners(const Entry& s, const Entry& r, int first_row, bool higher_older_updates) {
  if (s.bid > r.bid && s.time >= r.time) return update(first_row);
  if (s.bid < r.bid && s.time <= r.time) return leave(first_row + 1);
  if (s.bid == r.bid) {
    // Equal bids: the table leaves; here the tie rule of docs/spec.md §3
    // (lower index wins) decides, so that two agents disagreeing about a tie
    // settle (docs/acbba.md "Readings").
    return cbba::beats(s.bid, s.winner, r.bid, r.winner) ? update(first_row + 2) : leave(first_row + 2);
  }
  if (s.bid < r.bid) return update(first_row + 3);
  return higher_older_updates ? update(first_row + 4) : leave(first_row + 4);
}

}  // namespace table

inline Decision decide(const Entry& s, const Entry& r, AgentIndex i, AgentIndex k) {
  using namespace table;
  const AgentIndex zk = s.winner;
  const AgentIndex zi = r.winner;
  if (zk == k) {
    if (zi == i) return contested(s, r, 1, false);
    if (zi == k) return agreed(s, r, 4, false);
    if (zi != kNone) return two_winners(s, r, 7, true);
    return update(12);
  }
  if (zk == i) {
    if (zi == i) return s.time == r.time ? quiet(13) : kDefault;
    if (zi == k) return {Change::reset, Rebroadcast::own, 14};
    if (zi != kNone) return leave(15);
    return {Change::leave, Rebroadcast::empty_now, 16};
  }
  if (zk != kNone) {
    if (zi == i) return contested(s, r, 17, true);
    if (zi == k) return update(20);
    if (zi == zk) return agreed(s, r, 22, true);
    if (zi != kNone) return two_winners(s, r, 25, false);
    // Row 30 updates whatever the stamps; a relayed claim older than the
    // receiver's empty entry is one its bidder has since withdrawn, and
    // taking it back revives it forever (docs/acbba.md "Readings").
    return s.time >= r.time ? update(30) : leave(30);
  }
  // Row 31 leaves; the receiver still bids, so it confirms its bid with a
  // stamp newer than the empty entry (the "update time" of rows 3 and 19;
  // docs/acbba.md "Readings").
  if (zi == i) return confirm(s, r, 31);
  if (zi == k) return update(32);
  if (zi != kNone) return s.time > r.time ? update(33) : kDefault;
  return quiet(34);
}

}  // namespace teamtask::acbba
