#pragma once
// ACBBA, asynchronous CBBA (Johnson, Ponda, Choi & How 2011; Johnson 2012):
// event-driven agents on the discrete-event network model (net/network.hpp),
// per-task bid time stamps and the receiver action table of decide.hpp.
// docs/acbba.md describes the algorithm as implemented.

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "model/problem.hpp"
#include "model/solution.hpp"
#include "net/network.hpp"
#include "solvers/acbba/decide.hpp"
#include "solvers/acbba/relay.hpp"

namespace teamtask::acbba {

/// What a heartbeat carries (docs/acbba.md "Heartbeat", "Digest heartbeats").
enum class HeartbeatMode {
  full,    ///< the whole view: every touched entry
  digest,  ///< one hash per block of kDigestBlock tasks; a receiver whose block
           ///< differs broadcasts the block's entries
};

struct Options {
  /// The network (latency, bandwidth, loss, link flaps, seed); routing is
  /// always one-hop broadcast to the current neighbours.
  net::Config network;
  /// Heartbeat period (simulated s): every agent re-broadcasts its whole
  /// view (every entry with a winner or a stamp > 0), or its block digests
  /// (heartbeat_mode), at k * period;
  /// 0 = default_heartbeat(network.latency) (docs/acbba.md "Heartbeat").
  double heartbeat_s = 0.0;
  /// Heartbeats only from idle agents: an agent that broadcast an update
  /// within the last period skips its heartbeat, unless it has given up a
  /// gap (seen a loss). Fewer heartbeats while the agents are busy, slower
  /// repair of the first losses (docs/acbba.md "Idle heartbeats").
  bool idle_heartbeat = false;
  /// Whole-view or digest heartbeats (docs/acbba.md "Digest heartbeats").
  HeartbeatMode heartbeat_mode = HeartbeatMode::full;
  /// Digest mode: a receiver answers a mismatched block only when its own
  /// block has not changed for this many simulated seconds (its recent
  /// changes are still on their way as updates); < 0 = hold_time(latency,
  /// period), the in-order layer's bound on a message in flight.
  double digest_settle_s = -1.0;
  /// Simulated-time budget; 0 = 1000 heartbeat periods.
  double max_time_s = 0.0;
  /// Budget of hop transmissions; 0 = kDefaultMaxMessages.
  long long max_messages = 0;
  /// Simulated seconds an agent waits after a delivery before it rebuilds and
  /// broadcasts (deliveries meanwhile join the batch); < 0 = default_batch(latency)
  /// (docs/acbba.md "Batching").
  double batch_s = -1.0;
  /// Stop when this many heartbeat periods pass with no change anywhere, no
  /// topology change and nothing in flight on a connected network while the
  /// agents still disagree (docs/acbba.md "Quiescence").
  int quiet_periods = 10;
  /// Relaying (docs/acbba.md "Relay pruning"): `pruned` skips a relay of
  /// an entry whose sender's broadcast reached every neighbour of the
  /// relaying agent on the instance's network; with link flaps or a
  /// scripted topology change the agents do not know the links of the
  /// moment and every rebroadcast goes out, as with `flood`.
  Relay relay = Relay::pruned;
  /// Also release bundle choices that a changed belief made stale (cbba::release_stale).
  bool release_stale = true;
  /// Test hook (net::Network::set_drop): a hop transmission for which it
  /// returns true is lost. Envelope kinds: kUpdateKind, kHeartbeatKind, kBlockKind.
  std::function<bool(const net::Envelope&, AgentIndex from, AgentIndex to)> drop;
  /// Test hook: compare every received entry with the held one by value,
  /// without the names that skip most of them (agent.hpp ValueId); the run
  /// is the same either way.
  bool compare_by_value = false;
  /// When set (by another thread), the run ends and throws teamtask::Interrupted.
  const std::atomic<bool>* stop = nullptr;
  /// Continuing an earlier run (docs/acbba.md "Continuing a run"; the
  /// mission's `acbba` planner). Bids are stamped clock_start + the
  /// network's simulated time, so that stamps of successive runs on one
  /// clock stay ordered.
  double clock_start = 0.0;
  /// Per agent (empty: every view empty): its view at the start, one entry
  /// per task (a winner, its bid and stamp, or no winner with the stamp of
  /// the last release). The agent's own claims in it are withdrawn (stamped
  /// clock_start) and its bundle is built afresh; every entry is broadcast
  /// with its first update.
  std::vector<std::vector<Entry>> initial;
  /// Per agent (empty: none): 1 = passive, an agent of another radio group
  /// that appears only as the winner of claims in the views. Passive agents
  /// have no links, build no bundle and send nothing; convergence and the
  /// connectivity requirement concern the other agents.
  std::vector<char> passive;
  /// Every problem with the options, one sentence each (empty: valid).
  std::vector<std::string> validate() const;
};

/// The message kinds on the network (net::Envelope::kind; statistics
/// `update_*`, `heartbeat_*`, `block_*`). Digest mode: the heartbeat is the
/// digest, a block answer (a broadcast of the blocks that differ) is kBlockKind.
inline constexpr int kUpdateKind = 0;
inline constexpr int kHeartbeatKind = 1;
inline constexpr int kBlockKind = 2;

/// The default heartbeat period: 10 x net::mean(latency), 1 s when that mean is 0.
double default_heartbeat(const net::Latency& latency);
/// The default batching delay: the latency's spread (0 for a fixed latency,
/// HI - LO for a uniform one, the mean of the exponential part for an exponential one).
double default_batch(const net::Latency& latency);
/// The default budget of hop transmissions (a guard against memory
/// exhaustion; docs/acbba.md "Quiescence").
inline constexpr long long kDefaultMaxMessages = 100'000'000;
/// How long a receiver holds a sender's message that arrived ahead of a gap
/// before it gives the gap up as lost (docs/acbba.md "Reordering"):
/// 3 x net::mean(latency), or a tenth of the heartbeat period when that mean is 0.
double hold_time(const net::Latency& latency, double heartbeat);

/// Runs ACBBA until quiescence (docs/acbba.md "Quiescence"): status
/// `converged` when no hop is in flight and every agent holds the same winner
/// and bid for every task (a fixed point: no heartbeat can change anything
/// any more); `not_converged` when a budget runs out or the agents stay
/// quiet but disagree (the plans are then made conflict-free and feasible
/// as for CBBA). Stats: messages (hop transmissions), bytes, extra:
/// simulated_time_s (last change), quiescent_at_s, rebuilds, heartbeats,
/// decisions and per-kind counters. Throws std::invalid_argument when
/// options.validate() is not empty.
/// When `views` is given it receives every agent's final view (per agent,
/// per task), as Options::initial takes it.
Solution solve(const Problem& problem, const Options& options = {},
               std::vector<std::vector<Entry>>* views = nullptr);

}  // namespace teamtask::acbba
