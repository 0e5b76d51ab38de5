// price(): best adjusted elementary paths of one agent (the pricing problem
// of the column generation). Labels are extended level by level (by number of
// tasks). A label's set holds the tasks it visited and those it can no longer
// reach (Feillet et al. 2004), so M dominates L at the same last task when
// set(M) is a subset of set(L), count(M) <= count(L), ready(M) <= ready(L) and
// adjusted(M) >= adjusted(L): the labeling's rewards never increase with time
// (the rewards themselves, or their non-increasing envelopes when the agent
// re-times, agent_graph.hpp), so every completion of L is a completion of M
// that scores at least as much.

#include <algorithm>
#include <functional>
#include <optional>
#include <queue>

#include "solvers/exact/labeling.hpp"
#include "solvers/exact/labeling_detail.hpp"

namespace teamtask::exact {

using detail::BitStore;
using detail::Label;

namespace {

constexpr int kClockEvery = 256;  ///< labels between deadline checks

class Pricer {
 public:
  Pricer(const AgentGraph& g, std::span<const double> pi, double floor, int max_columns,
         const Deadline& deadline, long long budget, int beam)
      : g_(g), pi_(pi), floor_(floor), max_columns_(std::max(1, max_columns)), beam_(beam),
        deadline_(deadline), budget_(budget), bits_(g.num_tasks),
        buckets_(static_cast<std::size_t>(g.num_tasks)) {}

  PricingResult run() {
    std::vector<int> level;
    for (const TaskIndex k : g_.tasks) {
      if (stopped_) break;
      Label l;
      if (detail::extend(g_, pi_, nullptr, kNone, k, l)) add(l, nullptr, level);
    }
    first_level_done_ = !stopped_;
    std::vector<int> next;
    while (!level.empty() && !stopped_) {
      if (beam_ > 0 && static_cast<int>(level.size()) > beam_) {
        // Heuristic: extend the most promising labels only; the others stay
        // open (alive, not extended), so the upper bound accounts for them.
        std::partial_sort(level.begin(), level.begin() + beam_, level.end(), [&](int a, int b) {
          const double ba = labels_[static_cast<std::size_t>(a)].bound;
          const double bb = labels_[static_cast<std::size_t>(b)].bound;
          return ba > bb || (ba == bb && a < b);
        });
        level.resize(static_cast<std::size_t>(beam_));
        truncated_ = true;
      }
      next.clear();
      for (const int id : level) {
        if (stopped_) break;
        Label& l = labels_[static_cast<std::size_t>(id)];
        if (!l.alive) continue;
        if (l.bound <= prune_floor() || l.count >= g_.max_bundle) {
          l.extended = true;
          continue;
        }
        extend_label(id, next);
      }
      level.swap(next);
    }
    return finish();
  }

 private:
  double prune_floor() const {
    return static_cast<int>(best_.size()) < max_columns_ ? floor_
                                                         : std::max(floor_, best_.top().first);
  }

  void extend_label(int id, std::vector<int>& next) {
    const std::uint64_t* set = bits_.at(id);
    // Copy: labels_ may reallocate while children are added.
    const Label parent = labels_[static_cast<std::size_t>(id)];
    std::vector<TaskIndex> candidates;
    for (const TaskIndex k : g_.tasks) {
      if (!BitStore::test(set, k)) candidates.push_back(k);
    }
    for (const TaskIndex k : candidates) {
      Label child;
      if (!detail::extend(g_, pi_, &parent, id, k, child)) continue;
      add(child, bits_.at(id), next);
      if (stopped_) return;
    }
    labels_[static_cast<std::size_t>(id)].extended = true;
  }

  /// Completes `l` (set, bound), records it as a path, files it in its bucket
  /// unless dominated, and queues it for extension.
  void add(Label l, const std::uint64_t* parent_set, std::vector<int>& queue) {
    // The set: parent's tasks, the new task, tasks out of reach from here.
    std::vector<std::uint64_t> set(static_cast<std::size_t>(bits_.words()), 0);
    if (parent_set != nullptr) std::copy(parent_set, parent_set + bits_.words(), set.begin());
    BitStore::set(set.data(), l.last);
    gains_.clear();
    for (const TaskIndex m : g_.tasks) {
      if (BitStore::test(set.data(), m)) continue;
      const double t = detail::earliest_next(g_, l, m);
      if (l.count >= g_.max_bundle || detail::unreachable(g_, l, m, t)) {
        BitStore::set(set.data(), m);
        continue;
      }
      const double gain = detail::gain_bound(g_, pi_, m, t);
      if (gain > 0.0) gains_.push_back(gain);
    }
    l.bound = l.adjusted + detail::top_sum(gains_, g_.max_bundle - l.count);
    ++created_;
    if (detail::can_close(g_, l)) {
      const double closed = l.adjusted - detail::closing_fuel(g_, l);
      if (closed > prune_floor()) record_pending_ = closed;
      else record_pending_.reset();
    } else {
      record_pending_.reset();
    }
    if (!record_pending_ && l.bound <= prune_floor()) {
      check_clock();
      return;  // neither a useful path nor a useful prefix
    }
    // Dominance within the bucket of the last task.
    std::vector<int>& bucket = buckets_[static_cast<std::size_t>(l.last)];
    for (std::size_t b = 0; b < bucket.size();) {
      const int other = bucket[b];
      const Label& m = labels_[static_cast<std::size_t>(other)];
      if (m.count <= l.count && m.ready <= l.ready && m.adjusted >= l.adjusted &&
          bits_.subset(bits_.at(other), set.data())) {
        check_clock();
        return;  // dominated (its closing is no better than m's either)
      }
      if (l.count <= m.count && l.ready <= m.ready && l.adjusted >= m.adjusted &&
          bits_.subset(set.data(), bits_.at(other))) {
        labels_[static_cast<std::size_t>(other)].alive = false;
        bucket[b] = bucket.back();
        bucket.pop_back();
        continue;
      }
      ++b;
    }
    const int id = static_cast<int>(labels_.size());
    labels_.push_back(l);
    std::copy(set.begin(), set.end(), bits_.add());
    bucket.push_back(id);
    if (record_pending_) {
      best_.emplace(*record_pending_, id);
      if (static_cast<int>(best_.size()) > max_columns_) best_.pop();
    }
    queue.push_back(id);
    check_clock();
  }

  void check_clock() {
    if (created_ >= budget_) {
      stopped_ = true;
    } else if (created_ % kClockEvery == 0 && deadline_.expired()) {
      stopped_ = true;
      timed_out_ = true;
    }
  }

  PricingResult finish() {
    PricingResult r;
    r.labels = created_;
    r.timed_out = timed_out_;
    r.complete = !stopped_ && !truncated_;
    std::vector<std::pair<double, int>> found;
    while (!best_.empty()) {
      found.push_back(best_.top());
      best_.pop();
    }
    std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) {
      return a.first > b.first || (a.first == b.first && a.second < b.second);
    });
    for (const auto& [adjusted, id] : found) {
      r.columns.push_back(detail::make_column(g_, labels_, id));
      r.adjusted.push_back(adjusted);
    }
    if (!found.empty()) r.upper_bound = found.front().first;
    if (!r.complete) {
      // Any path not found extends a label that was never extended.
      for (const Label& l : labels_) {
        if (l.alive && !l.extended) r.upper_bound = std::max(r.upper_bound, l.bound);
      }
      if (!first_level_done_) {
        // Stopped before every first label existed: the root's completion bound.
        std::vector<double> gains;
        for (const TaskIndex m : g_.tasks) {
          // Earliest possible start and least fuel of m anywhere on a path.
          const double t = g_.earliest[static_cast<std::size_t>(m)];
          const double fuel = g_.path_fuel ? std::min(g_.task_fuel[m], g_.min_in_fuel[m]) : g_.task_fuel[m];
          const double gain = g_.reward(m, t) - fuel - pi_[m];
          if (gain > 0.0) gains.push_back(gain);
        }
        r.upper_bound = std::max(r.upper_bound, detail::top_sum(gains, g_.max_bundle));
      }
    }
    return r;
  }

  const AgentGraph& g_;
  std::span<const double> pi_;
  double floor_;
  int max_columns_;
  int beam_;  ///< 0: exact; else labels extended per level
  bool truncated_ = false;  ///< the beam left labels open
  bool first_level_done_ = false;  ///< every one-task label was created
  const Deadline& deadline_;
  long long budget_;
  BitStore bits_;
  std::vector<Label> labels_;
  std::vector<std::vector<int>> buckets_;  ///< per last task: alive labels
  /// min-heap of (closed adjusted score, label) of the best paths found
  std::priority_queue<std::pair<double, int>, std::vector<std::pair<double, int>>, std::greater<>>
      best_;
  std::optional<double> record_pending_;
  std::vector<double> gains_;
  long long created_ = 0;
  bool stopped_ = false;
  bool timed_out_ = false;  ///< the deadline (not the budget) stopped it
};

}  // namespace

PricingResult price(const AgentGraph& g, std::span<const double> pi, double floor,
                    int max_columns, const Deadline& deadline, long long label_budget, int beam) {
  return Pricer(g, pi, floor, max_columns, deadline, label_budget, beam).run();
}

}  // namespace teamtask::exact
