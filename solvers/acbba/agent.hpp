#pragma once
// One ACBBA agent (docs/acbba.md "Agents"): the CBBA agent state (bundle,
// path, winners z, bids y; solvers/cbba/agent_state.hpp) plus a time stamp
// per task, reacting to received entries through the decision table and
// broadcasting only what changed.

#include <cstdint>
#include <span>
#include <vector>

#include "model/problem.hpp"
#include "solvers/acbba/decide.hpp"
#include "solvers/acbba/digest.hpp"
#include "solvers/cbba/agent_state.hpp"

namespace teamtask::acbba {

/// The simulation's name of one entry value (winner, bid, stamp), not part
/// of the message (message_bytes does not count it): every value is named
/// once, where it is made (a bid stamped, a reset, a confirmation, an empty
/// entry), and copies carry the name. Equal names are equal values, so a
/// receiver that holds the name skips the entry reading 4 bytes instead of
/// the 24 of the entry; different names are compared by value
/// (docs/acbba.md "Known limits").
using ValueId = std::uint32_t;
/// No name (the names of a run ran out): always compared by value.
inline constexpr ValueId kNoValueId = 0xFFFFFFFFu;
/// The name of the entry every view starts with (no winner, bid 0, stamp 0).
inline constexpr ValueId kUntouchedValueId = 0;

/// Hands out the value names of one run (shared by its agents). Disabled
/// (Options::compare_by_value, a test hook), every name is kNoValueId.
class ValueIds {
 public:
  explicit ValueIds(bool enabled = true) : next_(enabled ? kUntouchedValueId + 1 : kNoValueId) {}
  ValueId fresh() { return next_ == kNoValueId ? kNoValueId : next_++; }
  /// The name of the untouched entry (kNoValueId when disabled).
  ValueId untouched() const { return next_ == kNoValueId ? kNoValueId : kUntouchedValueId; }

 private:
  ValueId next_;
};

/// One entry on the wire: a task, its entry and the entry's name.
struct WireEntry {
  TaskIndex task = kNone;
  ValueId id = kNoValueId;
  Entry entry;
};

class Agent {
 public:
  /// `ids` names the entry values this agent makes; it must outlive the agent.
  Agent(const Problem& problem, AgentIndex self, bool release_stale, ValueIds& ids);

  AgentIndex self() const { return state_.self(); }
  /// The agent's entry for task j.
  Entry entry(TaskIndex j) const { return view_[static_cast<std::size_t>(j)]; }
  const cbba::AgentState& state() const { return state_; }

  /// Applies the entries of a message from agent k (k != self) received at
  /// `now`, each through decide(); queues the rebroadcasts. Returns true when
  /// an entry changed (winner, bid or stamp).
  bool receive(AgentIndex k, std::span<const WireEntry> entries, double now);
  /// Whether receive() changed something or queued a rebroadcast since the last flush.
  bool has_work() const { return dirty_ || !queue_.empty(); }
  /// Release of outbid (and, when enabled, stale) tasks and bundle rebuilding
  /// after received changes (the first call builds the initial bundle); new
  /// and withdrawn bids are stamped `now`. Appends to `out` the queued
  /// entries and every entry that changed; returns true when the bundle or
  /// an entry changed.
  bool flush(double now, std::vector<WireEntry>& out);
  /// Starts from `view` (one entry per task; Options::initial): entries
  /// won by this agent are withdrawn, stamped `now` (its first build bids
  /// afresh), the others are taken as if received; every entry with a
  /// winner or a stamp is queued for the first broadcast.
  void seed(std::span<const Entry> view, double now);
  /// Appends every entry with a winner, stamps unchanged (the heartbeat,
  /// docs/acbba.md "Heartbeat"): the agent's own bids and those it relays.
  void heartbeat(std::vector<WireEntry>& out) const;

  /// Digest heartbeats (digest.hpp, docs/acbba.md "Digest heartbeats"): the
  /// digest of block b of the view (cached; recomputed after a change).
  std::uint64_t block_digest(std::size_t b);
  /// The digests of every block, in block order.
  void digest(std::vector<std::uint64_t>& out);
  /// When block b of the view last changed (-infinity: never).
  double block_changed_at(std::size_t b) const { return block_changed_[b]; }
  /// Appends the touched entries of block b (a block answer), stamps unchanged.
  void block_entries(std::size_t b, std::vector<WireEntry>& out) const;

  /// Relay pruning (relay.hpp, docs/acbba.md "Relay pruning"): per sender,
  /// 1 when a relay of that sender's entry would reach no agent the
  /// sender's broadcast did not (covering_senders). Empty: every
  /// rebroadcast goes out (flooding, the default before the call).
  void prune_relays(std::vector<char> covering);

  long long rebuilds() const { return rebuilds_; }
  /// Relays skipped by relay pruning (entries not sent).
  long long pruned_relays() const { return pruned_relays_; }
  long long decisions() const { return decisions_; }
  long long stale_releases() const { return stale_releases_; }

 private:
  /// Queues task j for the next broadcast (inline: once per decision).
  void enqueue(TaskIndex j, Rebroadcast kind, double now) {
    const auto t = static_cast<std::size_t>(j);
    if (kind == Rebroadcast::none) return;
    if (queued_[t] == 0) queue_.push_back(j);
    // The last decision about a task is what goes out (docs/acbba.md "Agents").
    queued_[t] = static_cast<char>(kind);
    if (kind == Rebroadcast::empty_now) empty_time_[t] = now;
  }
  /// A new name for view_[t], which this agent just changed (ValueId).
  void rename(std::size_t t);
  /// view_[t] changed at clock_: its block's digest is stale.
  void touch_block(std::size_t t) {
    const std::size_t b = t / kDigestBlock;
    block_fresh_[b] = 0;
    block_changed_[b] = clock_;
  }
  /// Sets (z_ij, y_ij) through the CBBA state and mirrors it in view_.
  void set_belief(TaskIndex j, AgentIndex winner, double bid);
  /// Mirrors in view_ the (z, y) changes logged since event `since` (made by
  /// cbba::release_outbid, release_stale and build_bundle).
  void mirror_log(long long since);

  const Problem* problem_;
  cbba::AgentState state_;
  bool release_stale_;
  /// [task] the agent's entry: (z_ij, y_ij) mirrored from state_ and the
  /// time stamp; one contiguous record per task, so that comparing a
  /// received entry with the held one reads one cache line, not three arrays.
  std::vector<Entry> view_;
  std::vector<ValueId> view_ids_;    ///< [task] the name of view_[task] (ValueId)
  ValueIds* ids_;
  std::vector<char> queued_;         ///< [task] Rebroadcast kind queued (0: none)
  std::vector<double> empty_time_;   ///< [task] stamp of a queued empty_now
  std::vector<TaskIndex> queue_;     ///< queued tasks, in queue order
  std::vector<Entry> last_sent_;     ///< [task] the entry last broadcast (stamp -1: never)
  /// Relay pruning: [sender] 1 when the sender covers this agent's
  /// neighbours (empty: flooding); [task] 1 when the entry held was taken
  /// since the last flush from a covering sender and nothing here changed
  /// it since (rename() clears it), so a relay need not repeat it.
  std::vector<char> covering_;
  std::vector<char> covered_;
  long long pruned_relays_ = 0;
  /// Digest heartbeats: [block] the cached digest, whether it is up to date,
  /// and when the block last changed; clock_ is the time of the call in
  /// progress (receive, flush, seed).
  std::vector<std::uint64_t> block_hash_;
  std::vector<char> block_fresh_;
  std::vector<double> block_changed_;
  double clock_ = 0.0;
  bool dirty_ = true;                ///< the initial build is due
  long long rebuilds_ = 0;
  long long decisions_ = 0;
  long long stale_releases_ = 0;
};

/// Size model of one ACBBA message with `entries` entries: a 16-byte header
/// (sender, kind, count) + 24 bytes per entry (task 4, winner 4, bid 8,
/// stamp 8); docs/acbba.md "Messages".
long long message_bytes(std::size_t entries);

}  // namespace teamtask::acbba
