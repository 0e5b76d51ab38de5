// enumerate(): all task sets of one agent with their best order. Labels are
// extended level by level; two labels compete only when they visited the same
// set and end at the same task, and then the one that is ready earlier with
// at least the score wins (rewards never increase with time, fuel of the rest
// does not depend on the past). A label is not extended when even its
// completion bound cannot reach the threshold.
//
// When the agent's rewards may increase (g.retime), labels score with the
// non-increasing envelopes (optimistic); a label ready earlier may then be
// worse in truth, so dominance needs more: M beats L (same set and last task)
// when it is ready no later and its true score at its earliest times is at
// least L's optimistic score. Every order whose optimistic bound reaches the
// threshold is generated unless so dominated, closed orders are re-timed
// exactly, and each set keeps its best true order (optimistic score: the best
// over its kept orders).

#include <algorithm>
#include <limits>
#include <unordered_map>

#include "solvers/exact/labeling.hpp"
#include "solvers/exact/labeling_detail.hpp"
#include "solvers/exact/labeling_time_bound.hpp"

namespace teamtask::exact {

using detail::BitStore;
using detail::Label;

namespace {

constexpr int kClockEvery = 256;
/// Closed scores at or below this are no better than the empty path.
constexpr double kPositiveScore = 1e-9;

class Enumerator {
 public:
  Enumerator(const AgentGraph& g, std::span<const double> pi, double threshold,
             const Deadline& deadline, long long budget)
      : g_(g), pi_(pi), threshold_(threshold), deadline_(deadline), budget_(budget),
        bits_(g.num_tasks), time_(g, pi) {}

  EnumerationResult run() {
    std::vector<int> level;
    scratch_.assign(static_cast<std::size_t>(bits_.words()), 0);
    for (const TaskIndex k : g_.tasks) {
      if (stopped_) break;
      Label l;
      if (detail::extend(g_, pi_, nullptr, kNone, k, l)) add(l, kNone, level);
    }
    std::vector<int> next;
    while (!level.empty() && !stopped_) {
      next.clear();
      for (const int id : level) {
        if (stopped_) break;
        const Label parent = labels_[static_cast<std::size_t>(id)];
        if (!parent.alive || parent.count >= g_.max_bundle || parent.bound < threshold_) continue;
        for (const TaskIndex k : g_.tasks) {
          if (BitStore::test(bits_.at(id), k)) continue;
          Label child;
          if (!detail::extend(g_, pi_, &parent, id, k, child)) continue;
          add(child, id, next);
          if (stopped_) break;
        }
      }
      level.swap(next);
    }
    return finish();
  }

 private:
  void add(Label l, int parent, std::vector<int>& queue) {
    ++created_;
    check_clock();
    std::fill(scratch_.begin(), scratch_.end(), 0);
    if (parent != kNone) {
      const std::uint64_t* ps = bits_.at(parent);
      std::copy(ps, ps + bits_.words(), scratch_.begin());
    }
    BitStore::set(scratch_.data(), l.last);
    gains_.clear();
    for (const TaskIndex m : g_.tasks) {
      if (BitStore::test(scratch_.data(), m)) continue;
      const double t = detail::earliest_next(g_, l, m);
      if (detail::unreachable(g_, l, m, t)) continue;
      const double gain = detail::gain_bound(g_, pi_, m, t);
      if (gain > 0.0) gains_.push_back(gain);
    }
    l.bound = l.adjusted + detail::top_sum(gains_, g_.max_bundle - l.count);
    if (l.bound >= threshold_ && threshold_ > -std::numeric_limits<double>::infinity() &&
        time_.may_beat_count(l.ready, g_.max_bundle - l.count)) {
      // The time knapsack over the same open tasks (labeling_time_bound.hpp):
      // it bounds every elementary completion too, so the smaller is kept.
      const std::uint64_t* set = scratch_.data();
      const double knapsack = time_.bound(
          l.ready,
          [&](TaskIndex m) {
            return !BitStore::test(set, m) && !detail::unreachable(g_, l, m, detail::earliest_next(g_, l, m));
          },
          l.bound - l.adjusted);
      l.bound = std::min(l.bound, l.adjusted + knapsack);
    }
    const bool closes = detail::can_close(g_, l) &&
                        l.score - detail::closing_fuel(g_, l) > kPositiveScore &&
                        l.adjusted - detail::closing_fuel(g_, l) >= threshold_;
    if (!closes && l.bound < threshold_) return;
    // Rewards never increase: L's score is what it proves. Re-timing mode:
    // only its true score at earliest times is proved (the score bounds it).
    front(l, closes, queue, g_.retime ? &Label::exact : &Label::score);
  }

  /// Pareto front of (ready, score) among labels with this set and last
  /// task: M dominates L when it is ready no later and its proved score
  /// (`proved`) is at least L's score. In re-timing mode (proved = exact)
  /// any schedule of L's order and a completion is beaten by M's prefix at
  /// earliest times with the same completion times.
  void front(const Label& l, bool closes, std::vector<int>& queue, double Label::*proved) {
    const std::uint64_t key = bits_.hash(scratch_.data()) * 31 + static_cast<std::uint64_t>(l.last);
    std::vector<int>& group = groups_[key];
    for (std::size_t b = 0; b < group.size();) {
      const int other = group[b];
      const Label& m = labels_[static_cast<std::size_t>(other)];
      if (m.last != l.last || !bits_.equal(bits_.at(other), scratch_.data())) {
        ++b;  // hash collision
        continue;
      }
      if (m.ready <= l.ready && m.*proved >= l.score) return;
      if (l.ready <= m.ready && l.*proved >= m.score) {
        labels_[static_cast<std::size_t>(other)].alive = false;  // its closing too
        group[b] = group.back();
        group.pop_back();
        continue;
      }
      ++b;
    }
    group.push_back(push(l, closes, queue));
  }

  int push(const Label& l, bool closes, std::vector<int>& queue) {
    const int id = static_cast<int>(labels_.size());
    labels_.push_back(l);
    std::copy(scratch_.begin(), scratch_.end(), bits_.add());
    if (closes) closings_.push_back(id);
    queue.push_back(id);
    return id;
  }

  void check_clock() {
    if (created_ >= budget_) {
      stopped_ = true;
    } else if (created_ % kClockEvery == 0 && deadline_.expired()) {
      stopped_ = true;
      timed_out_ = true;
    }
  }

  EnumerationResult finish() {
    EnumerationResult r;
    r.labels = created_;
    r.timed_out = timed_out_;
    r.complete = !stopped_;
    if (g_.retime) {
      r.columns = best_true_orders();
      return r;
    }
    // One column per set: the best closed score over its last tasks and orders.
    std::unordered_map<std::uint64_t, std::vector<int>> best;  // set hash -> labels
    for (const int id : closings_) {
      const Label& l = labels_[static_cast<std::size_t>(id)];
      const double closed = l.score - detail::closing_fuel(g_, l);
      std::vector<int>& slot = best[bits_.hash(bits_.at(id))];
      bool placed = false;
      for (int& other : slot) {
        if (!bits_.equal(bits_.at(other), bits_.at(id))) continue;
        const Label& o = labels_[static_cast<std::size_t>(other)];
        if (closed > o.score - detail::closing_fuel(g_, o)) other = id;
        placed = true;
        break;
      }
      if (!placed) slot.push_back(id);
    }
    std::vector<int> chosen;
    for (const auto& [hash, ids] : best) chosen.insert(chosen.end(), ids.begin(), ids.end());
    std::sort(chosen.begin(), chosen.end());
    r.columns.reserve(chosen.size());
    for (const int id : chosen) r.columns.push_back(detail::make_column(g_, labels_, id));
    return r;
  }

  /// Re-timing mode: per set, the closed order of best true score, with the
  /// best optimistic score over the set's closed orders; sets in order of
  /// their first closed label.
  std::vector<Column> best_true_orders() {
    std::vector<Column> out;
    std::vector<int> representative;  // a closing label of each output set
    std::unordered_map<std::uint64_t, std::vector<int>> slots;  // set hash -> output indices
    for (const int id : closings_) {
      if (!labels_[static_cast<std::size_t>(id)].alive) continue;  // a dominating label closes
      Column c = detail::make_column(g_, labels_, id);
      std::vector<int>& slot = slots[bits_.hash(bits_.at(id))];
      bool placed = false;
      for (const int k : slot) {
        if (!bits_.equal(bits_.at(representative[static_cast<std::size_t>(k)]), bits_.at(id))) continue;
        Column& o = out[static_cast<std::size_t>(k)];
        const double optimistic = std::max(o.optimistic, c.optimistic);
        if (c.score > o.score) o = std::move(c);
        o.optimistic = optimistic;
        placed = true;
        break;
      }
      if (!placed) {
        slot.push_back(static_cast<int>(out.size()));
        representative.push_back(id);
        out.push_back(std::move(c));
      }
    }
    return out;
  }

  const AgentGraph& g_;
  std::span<const double> pi_;
  double threshold_;
  const Deadline& deadline_;
  long long budget_;
  BitStore bits_;
  std::vector<Label> labels_;
  std::unordered_map<std::uint64_t, std::vector<int>> groups_;  ///< (set, last) hash -> labels
  std::vector<int> closings_;  ///< labels whose closed path is a candidate column
  std::vector<std::uint64_t> scratch_;
  std::vector<double> gains_;
  detail::TimeKnapsack time_;  ///< the time-resource completion bound
  long long created_ = 0;
  bool stopped_ = false;
  bool timed_out_ = false;  ///< the deadline (not the budget) stopped it
};

}  // namespace

EnumerationResult enumerate(const AgentGraph& g, std::span<const double> pi, double threshold,
                            const Deadline& deadline, long long label_budget) {
  return Enumerator(g, pi, threshold, deadline, label_budget).run();
}

}  // namespace teamtask::exact
