#include "solvers/acbba/agent.hpp"

#include <algorithm>
#include <limits>

#include "solvers/cbba/bundle.hpp"
#include "solvers/cbba/release.hpp"

namespace teamtask::acbba {

long long message_bytes(std::size_t entries) { return 16 + 24 * static_cast<long long>(entries); }

Agent::Agent(const Problem& problem, AgentIndex self, bool release_stale, ValueIds& ids)
    : problem_(&problem),
      state_(problem, self),
      release_stale_(release_stale),
      view_(static_cast<std::size_t>(problem.num_tasks()), Entry{kNone, 0.0, 0.0}),
      view_ids_(static_cast<std::size_t>(problem.num_tasks()), ids.untouched()),
      ids_(&ids),
      queued_(static_cast<std::size_t>(problem.num_tasks()), 0),
      empty_time_(static_cast<std::size_t>(problem.num_tasks()), 0.0),
      last_sent_(static_cast<std::size_t>(problem.num_tasks()), Entry{kNone, 0.0, -1.0}),
      block_hash_(digest_blocks(problem.num_tasks()), 0),
      block_fresh_(digest_blocks(problem.num_tasks()), 0),
      block_changed_(digest_blocks(problem.num_tasks()), -std::numeric_limits<double>::infinity()) {}

void Agent::rename(std::size_t t) {
  view_ids_[t] = ids_->fresh();
  touch_block(t);
  if (!covered_.empty()) covered_[t] = 0;  // changed here: no longer the covering sender's entry
}

void Agent::set_belief(TaskIndex j, AgentIndex winner, double bid) {
  state_.set_belief(j, winner, bid);
  Entry& v = view_[static_cast<std::size_t>(j)];
  v.winner = winner;
  v.bid = bid;
  rename(static_cast<std::size_t>(j));
}

void Agent::mirror_log(long long since) {
  for (long long e = std::max(since, state_.log_begin()); e < state_.events(); ++e) {
    const TaskIndex j = state_.logged(e);
    Entry& v = view_[static_cast<std::size_t>(j)];
    v.winner = state_.z()[j];
    v.bid = state_.y()[j];
    rename(static_cast<std::size_t>(j));
  }
}


bool Agent::receive(AgentIndex k, std::span<const WireEntry> entries, double now) {
  const AgentIndex i = self();
  clock_ = now;
  bool changed = false;
  for (const WireEntry& w : entries) {
    const TaskIndex j = w.task;
    const auto t = static_cast<std::size_t>(j);
    // The same name: the same value (ValueId), rows 5, 13, 23 or 34 as below.
    if (w.id == view_ids_[t] && w.id != kNoValueId) continue;
    Entry& view = view_[t];
    const Entry held = view;
    // An entry identical to the one held is rows 5, 13, 23 or 34: leave,
    // no rebroadcast. Skipped before the table (not counted in decisions).
    if (w.entry == held) continue;
    const Decision d = decide(w.entry, held, i, k);
    ++decisions_;
    const double past = now;  // the stamp of a reset, a confirmation or an empty entry
    switch (d.change) {
      case Change::leave:
        break;
      case Change::update:
        // held != w.entry (skipped above)
        state_.set_belief(j, w.entry.winner, w.entry.bid);
        view = w.entry;
        view_ids_[t] = w.id;
        touch_block(t);
        changed = true;
        // Relay pruning: remember whether the sender's broadcast covered this relay.
        if (!covering_.empty()) covered_[t] = covering_[static_cast<std::size_t>(k)];
        break;
      case Change::update_time:
        if (view.time != past) {
          view.time = past;
          rename(t);
          changed = true;
        }
        break;
      case Change::reset:
        state_.set_belief(j, kNone, 0.0);
        view = {kNone, 0.0, past};
        rename(t);
        changed = true;
        break;
    }
    enqueue(j, d.broadcast, past);
  }
  dirty_ = dirty_ || changed;
  return changed;
}

bool Agent::flush(double now, std::vector<WireEntry>& out) {
  bool changed = false;
  clock_ = now;
  if (dirty_) {
    dirty_ = false;
    const AgentIndex i = self();
    // The bundle's bids before release: a task released and re-added with
    // the same bid keeps its stamp and is not re-announced.
    std::vector<TaskIndex> held(state_.bundle().begin(), state_.bundle().end());
    std::vector<double> held_bids(state_.bundle_bids().begin(), state_.bundle_bids().end());
    const std::vector<TaskIndex> before_path(state_.path().tasks().begin(), state_.path().tasks().end());
    const long long since = state_.events();
    cbba::release_outbid(state_);
    if (release_stale_) stale_releases_ += cbba::release_stale(state_, since, false);
    cbba::build_bundle(*problem_, state_, false);
    ++rebuilds_;
    mirror_log(since);
    for (long long e = std::max(since, state_.log_begin()); e < state_.events(); ++e) {
      const TaskIndex j = state_.logged(e);
      const auto t = static_cast<std::size_t>(j);
      bool same = false;
      for (std::size_t n = 0; n < held.size(); ++n) {
        if (held[n] == j) same = state_.z()[j] == i && state_.y()[j] == held_bids[n];
      }
      if (same) continue;
      if (view_[t].time != now) {
        view_[t].time = now;
        rename(t);
        changed = true;
      }
      enqueue(j, Rebroadcast::own, now);
    }
    state_.trim_log(state_.events());
    changed = changed || !std::equal(before_path.begin(), before_path.end(), state_.path().tasks().begin(),
                                     state_.path().tasks().end());
  }
  // In task order: receivers then walk their views forward (cache-friendly);
  // entries of one message are about distinct tasks and are applied
  // independently, so their order changes nothing (docs/acbba.md "Messages").
  std::sort(queue_.begin(), queue_.end());
  for (const TaskIndex j : queue_) {
    const auto t = static_cast<std::size_t>(j);
    Entry e = entry(j);
    const bool empty_now = queued_[t] == static_cast<char>(Rebroadcast::empty_now);
    if (empty_now) e = {kNone, 0.0, empty_time_[t]};
    queued_[t] = 0;
    // Relay pruning: the entry is the one a covering sender broadcast, and
    // nothing here changed it since, so every neighbour had that broadcast
    // (loss is the heartbeat's business, as below): it counts as sent.
    bool covered = false;
    if (!covering_.empty()) {
      covered = !empty_now && covered_[t] != 0;
      covered_[t] = 0;
    }
    // An entry this agent broadcast already went to every neighbour; loss
    // and down links are the heartbeat's business (docs/acbba.md "Agents").
    if (e == last_sent_[t]) continue;
    last_sent_[t] = e;
    if (covered) {
      ++pruned_relays_;
      continue;
    }
    out.push_back({j, empty_now ? ids_->fresh() : view_ids_[t], e});
  }
  queue_.clear();
  return changed;
}

void Agent::prune_relays(std::vector<char> covering) {
  covering_ = std::move(covering);
  covered_.assign(covering_.empty() ? 0 : static_cast<std::size_t>(state_.num_tasks()), 0);
}

void Agent::seed(std::span<const Entry> view, double now) {
  clock_ = now;
  for (TaskIndex j = 0; j < state_.num_tasks(); ++j) {
    const Entry& e = view[static_cast<std::size_t>(j)];
    const auto t = static_cast<std::size_t>(j);
    if (e.winner == self()) {
      view_[t].time = now;  // withdrawn: the first build re-bids from the agent's new state
    } else {
      if (e.winner != kNone) set_belief(j, e.winner, e.bid);
      view_[t].time = e.time;
    }
    rename(t);
    if (view_[t].winner != kNone || view_[t].time > 0.0) enqueue(j, Rebroadcast::own, now);
  }
}

void Agent::heartbeat(std::vector<WireEntry>& out) const {
  for (TaskIndex j = 0; j < state_.num_tasks(); ++j) {
    const Entry& v = view_[static_cast<std::size_t>(j)];
    if (touched(v)) out.push_back({j, view_ids_[static_cast<std::size_t>(j)], v});
  }
}

std::uint64_t Agent::block_digest(std::size_t b) {
  if (block_fresh_[b] == 0) {
    const std::size_t first = b * kDigestBlock;
    const std::size_t count = std::min<std::size_t>(kDigestBlock, view_.size() - first);
    block_hash_[b] = acbba::block_digest(std::span<const Entry>(view_).subspan(first, count), static_cast<int>(first));
    block_fresh_[b] = 1;
  }
  return block_hash_[b];
}

void Agent::digest(std::vector<std::uint64_t>& out) {
  out.clear();
  for (std::size_t b = 0; b < block_hash_.size(); ++b) out.push_back(block_digest(b));
}

void Agent::block_entries(std::size_t b, std::vector<WireEntry>& out) const {
  const std::size_t first = b * kDigestBlock;
  const std::size_t end = std::min<std::size_t>(first + kDigestBlock, view_.size());
  for (std::size_t t = first; t < end; ++t) {
    if (touched(view_[t])) out.push_back({static_cast<TaskIndex>(t), view_ids_[t], view_[t]});
  }
}

}  // namespace teamtask::acbba
