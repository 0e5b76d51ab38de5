#pragma once
// The tie rule of docs/spec.md §3 shared by bundle building (h_ij, eq. 2.4) and the
// consensus table ("y_kj > y_ij" of seed 2.5.1).

#include "model/problem.hpp"

namespace teamtask::cbba {

/// Does the bid (bid, bidder) beat the current winner (y, z)? docs/spec.md §3: iff z is
/// none and bid > 0, or bid > y, or bid == y and bidder < z (exact floating
/// comparison; agents are compared by index, which is id order).
inline bool beats(double bid, AgentIndex bidder, double y, AgentIndex z) {
  if (z == kNone) return bid > 0.0;
  return bid > y || (bid == y && bidder < z);
}

}  // namespace teamtask::cbba
