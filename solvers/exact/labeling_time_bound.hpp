#pragma once
// Internal to the labeling: the time-resource completion bound, a fractional
// knapsack over the open tasks (docs/exact.md "Completion bound: time
// knapsack"). With long routes (L_t close to N_t, OPTW) the count bound of
// labeling_price.cpp adds nearly every remaining gain; time is the binding
// resource there.
//
// Every elementary completion m_1 .. m_k of a label ready at r is preceded
// task by task by a task of the graph (the label's last one, then m_1, ...),
// never waits less than 0, and finishes its last task by the horizon H, so
//   sum_i (smallest leg into m_i from a possible predecessor + duration(m_i))
//     <= finish(m_k) - r <= H - r:
// the completion is a 0/1 solution of the knapsack of capacity H - r whose
// items are the open tasks with weight w_m = in_leg(m) + duration(m) and
// gain the count bound's static gain (reward at m's earliest start on any
// path - least fuel into m - pi_m >= m's gain in the completion). The
// fractional optimum (items by gain / weight, best first, the last one cut)
// bounds every such solution.

#include <algorithm>
#include <limits>
#include <span>
#include <vector>

#include "solvers/exact/agent_graph.hpp"

namespace teamtask::exact::detail {

class TimeKnapsack {
 public:
  struct Item {
    double gain = 0.0;    ///< static gain bound (> 0)
    double weight = 0.0;  ///< lower bound on the time the item adds to a completion (>= 0)
    TaskIndex task = kNone;
  };

  /// Items of the tasks of g with a positive static gain under pi and some
  /// possible predecessor, best ratio first (ties: lower task first).
  TimeKnapsack(const AgentGraph& g, std::span<const double> pi);

  /// Upper bound on the adjusted gain (without the return leg's fuel, >= 0)
  /// of every elementary completion of a label ready (finished its last
  /// task) at `ready` whose tasks all satisfy open(m). Stops as soon as the
  /// sum reaches `enough` (a bound the caller has already) and then returns
  /// a value >= enough, so min(enough, result) is a bound either way.
  template <class Open>
  double bound(double ready, Open&& open,
               double enough = std::numeric_limits<double>::infinity()) const {
    double room = horizon_ - ready;
    if (room < 0.0) return 0.0;
    double sum = 0.0;
    for (const Item& item : items_) {
      if (!open(item.task)) continue;
      if (item.weight <= room) {
        sum += item.gain;
        room -= item.weight;
        if (sum >= enough) return sum;
      } else {
        sum += item.gain * (room / item.weight);
        break;
      }
    }
    return sum;
  }

  /// Can the knapsack be below the count bound of `slots` tasks for a label
  /// ready at `ready`? Not when the `slots` heaviest items fit in the room
  /// left: then the count bound's tasks are a 0/1 solution of the knapsack,
  /// so its optimum is at least their gains (short routes: skipped).
  bool may_beat_count(double ready, int slots) const {
    if (slots <= 0 || items_.empty()) return false;
    const auto k = static_cast<std::size_t>(std::min<std::size_t>(static_cast<std::size_t>(slots), items_.size()));
    return heaviest_[k - 1] > horizon_ - ready;
  }

  /// The horizon H (with its rounding allowance): no task of a feasible path
  /// finishes after it.
  double horizon() const { return horizon_; }
  const std::vector<Item>& items() const { return items_; }

 private:
  std::vector<Item> items_;
  std::vector<double> heaviest_;  ///< [k]: the sum of the k + 1 largest weights
  double horizon_ = std::numeric_limits<double>::infinity();
};

}  // namespace teamtask::exact::detail
