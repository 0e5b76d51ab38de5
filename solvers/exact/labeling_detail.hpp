#pragma once
// Internal to the labeling algorithms: labels, bit sets, extension and
// completion bounds shared by price() and enumerate().

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "solvers/exact/agent_graph.hpp"
#include "solvers/exact/column.hpp"

namespace teamtask::exact::detail {

/// A partial path: its last task, when it is free there, its score so far.
struct Label {
  int parent = kNone;       ///< label index of the prefix, kNone for a first task
  TaskIndex last = kNone;   ///< last task of the path
  int count = 0;            ///< tasks on the path
  double time = 0.0;        ///< start time of `last`
  double ready = 0.0;       ///< finish time of `last`
  double score = 0.0;       ///< rewards - fuel so far (no return leg)
  double adjusted = 0.0;    ///< score - sum of pi over the path
  /// When g.retime: the true score (rewards - fuel) at these earliest times,
  /// a lower bound on the prefix's true value (`score` is the optimistic one).
  double exact = 0.0;
  double bound = 0.0;       ///< adjusted + completion bound
  bool alive = true;        ///< not dominated
  bool extended = false;    ///< children generated (or pruned by bound)
  /// No task twice on the path (price()'s relaxation may repeat tasks
  /// outside its critical set, labeling_relaxed.hpp).
  bool elementary = true;
};

/// Fixed-width bit sets stored back to back, one per label.
class BitStore {
 public:
  explicit BitStore(int bits) : words_((bits + 63) / 64) {}
  int words() const { return words_; }
  std::uint64_t* add() {
    data_.resize(data_.size() + static_cast<std::size_t>(words_), 0);
    return data_.data() + data_.size() - words_;
  }
  std::uint64_t* at(int label) { return data_.data() + static_cast<std::size_t>(label) * words_; }
  const std::uint64_t* at(int label) const {
    return data_.data() + static_cast<std::size_t>(label) * words_;
  }
  static bool test(const std::uint64_t* s, int k) { return ((s[k >> 6] >> (k & 63)) & 1U) != 0; }
  static void set(std::uint64_t* s, int k) { s[k >> 6] |= std::uint64_t{1} << (k & 63); }
  bool subset(const std::uint64_t* a, const std::uint64_t* b) const {
    for (int w = 0; w < words_; ++w) {
      if ((a[w] & ~b[w]) != 0) return false;
    }
    return true;
  }
  bool equal(const std::uint64_t* a, const std::uint64_t* b) const {
    return std::equal(a, a + words_, b);
  }
  std::uint64_t hash(const std::uint64_t* a) const {
    std::uint64_t h = 0x9e3779b97f4a7c15ULL;
    for (int w = 0; w < words_; ++w) h = (h ^ a[w]) * 0x100000001b3ULL + (h >> 29);
    return h;
  }

 private:
  int words_;
  std::vector<std::uint64_t> data_;
};

/// The label reached by appending task k to `from` (nullptr: the agent's
/// start), or false when k cannot be started in its window or the agent could
/// no longer return home in time.
inline bool extend(const AgentGraph& g, std::span<const double> pi, const Label* from, int from_index,
                   TaskIndex k, Label& out) {
  const double ready = from == nullptr ? g.avail : from->ready;
  double arrive = 0.0;
  if (g.moving) {
    arrive = g.arrival(from == nullptr ? kNone : from->last, from == nullptr ? 0.0 : from->time, ready, k);
  } else {
    const double travel = from == nullptr ? g.travel_from_start[k] : g.tt(from->last, k);
    arrive = ready + travel;
  }
  const double t = std::max(g.start_time[k], arrive);
  if (late(t, g.end_time[k])) return false;
  const double finish = t + g.duration[k];
  if (g.has_return) {
    // Moving graphs: the direct way home from k's departure point bounds
    // every way home (docs/exact.md "Moving targets").
    const double home = g.moving ? g.home_arrival(k, t, finish) - g.margin : finish + g.home_bound(k);
    if (late(home, g.return_by)) return false;
  }
  const double fuel = (!g.path_fuel || from == nullptr) ? g.task_fuel[k] : g.leg(from->last, k);
  const double gain = g.reward(k, t) - fuel;
  out.parent = from_index;
  out.last = k;
  out.count = from == nullptr ? 1 : from->count + 1;
  out.time = t;
  out.ready = finish;
  out.score = (from == nullptr ? 0.0 : from->score) + gain;
  out.adjusted = (from == nullptr ? 0.0 : from->adjusted) + gain - pi[k];
  if (g.retime) out.exact = (from == nullptr ? 0.0 : from->exact) + reward_at(g.problem->task(k), t) - fuel;
  out.alive = true;
  out.extended = false;
  return true;
}

/// Closing the path at `l`: feasible when home is reached by return_by.
inline bool can_close(const AgentGraph& g, const Label& l) {
  if (g.moving) return !g.has_return || !late(g.home_arrival(l.last, l.time, l.ready), g.return_by);
  return !g.has_return || !late(l.ready + g.travel_home[l.last], g.return_by);
}
/// Fuel of the return leg (path model with return_by), else 0.
inline double closing_fuel(const AgentGraph& g, const Label& l) { return g.home_fuel[l.last]; }

/// Lower bound on the start time of task m if it follows `l` (possibly after others).
/// Moving graphs: the direct intercept from l's departure point and time
/// minus the margin (the reachable set grows at the agent's speed, docs/exact.md
/// "Moving targets"), never below l.ready.
inline double earliest_next(const AgentGraph& g, const Label& l, TaskIndex m) {
  if (g.moving) {
    const double direct = g.arrival(l.last, l.time, l.ready, m) - g.margin;
    return std::max(g.start_time[m], std::max(l.ready, direct));
  }
  return std::max(g.start_time[m], l.ready + g.travel_bound(l.last, m));
}

/// Is m out of reach after `l` (window missed or no return possible)? `t`
/// is a lower bound on m's start time (earliest_next).
inline bool unreachable(const AgentGraph& g, const Label& l, TaskIndex m, double t) {
  (void)l;
  return late(t, g.end_time[m]) ||
         (g.has_return && late(t + g.duration[m] + g.home_bound(m), g.return_by));
}

/// Upper bound of the gain of task m after `l` starting no earlier than t.
inline double gain_bound(const AgentGraph& g, std::span<const double> pi, TaskIndex m, double t) {
  const double fuel = g.path_fuel ? g.min_in_fuel[m] : g.task_fuel[m];
  return g.reward(m, t) - fuel - pi[m];
}

/// Sum of the `slots` largest values of `gains` (all positive).
inline double top_sum(std::vector<double>& gains, int slots) {
  if (slots <= 0) return 0.0;
  if (static_cast<int>(gains.size()) > slots) {
    std::nth_element(gains.begin(), gains.begin() + (slots - 1), gains.end(),
                     [](double a, double b) { return a > b; });
    gains.resize(static_cast<std::size_t>(slots));
  }
  double sum = 0.0;
  for (const double v : gains) sum += v;
  return sum;
}

/// The column of the path ending at label `end`: times and score from the
/// labels, re-timed (retime_column) when the agent's rewards may increase.
inline Column make_column(const AgentGraph& g, const std::vector<Label>& labels, int end) {
  Column c;
  c.agent = g.agent;
  for (int l = end; l != kNone; l = labels[static_cast<std::size_t>(l)].parent) {
    c.order.push_back(labels[static_cast<std::size_t>(l)].last);
    c.times.push_back(labels[static_cast<std::size_t>(l)].time);
  }
  std::reverse(c.order.begin(), c.order.end());
  std::reverse(c.times.begin(), c.times.end());
  const Label& last = labels[static_cast<std::size_t>(end)];
  c.score = last.score - closing_fuel(g, last);
  c.optimistic = c.score;
  if (g.retime) retime_column(g, c);
  return c;
}

}  // namespace teamtask::exact::detail
