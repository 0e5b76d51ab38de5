#pragma once
// Internal to price(): one labeling pass of the state-space relaxation of
// Righini & Salani (2009), "New dynamic programming algorithms for the
// resource constrained elementary shortest path problem", Networks 51(3).
// Elementarity is enforced only on a critical set Theta: a label's set holds
// the Theta tasks it visited or can no longer reach, dominance compares those
// sets, and a path may repeat a task outside Theta (never the task it just
// left). Every elementary path is then matched by a recorded (possibly
// repeating) path of at least its adjusted score (docs/exact.md
// "Pricing: decremental state-space relaxation"), so the best recorded value
// bounds the best elementary path, and equals it when that path is elementary.
// With Theta = every task this is the elementary labeling of Feillet et al.
// (2004), pass for pass.

#include <span>
#include <vector>

#include "solvers/exact/agent_graph.hpp"
#include "solvers/exact/deadline.hpp"
#include "solvers/exact/labeling.hpp"
#include "solvers/exact/subset_row.hpp"

namespace teamtask::exact::detail {

/// The critical set Theta: slot[k] >= 0 is task k's bit in the labels' sets.
struct CriticalSet {
  std::vector<int> slot;  ///< per task of the problem: bit index, or -1 (not critical)
  int size = 0;           ///< tasks in Theta
  /// Theta = every task (the elementary labeling).
  static CriticalSet all(const AgentGraph& g);
  /// Theta = no task.
  static CriticalSet none(const AgentGraph& g);
  bool contains(TaskIndex k) const { return slot[static_cast<std::size_t>(k)] >= 0; }
  void add(TaskIndex k);
};

struct RelaxedPricing {
  /// Elementary paths found (adjusted > floor, best first), the upper bound of
  /// this pass (valid for every elementary path), labels, complete: the pass
  /// was neither stopped nor cut by the beam.
  PricingResult result;
  /// Tasks repeated by the recorded paths (the best max_columns closings of
  /// the pass); empty: every recorded path is elementary, or none was recorded.
  std::vector<TaskIndex> repeated;
  bool stopped = false;  ///< the deadline or the label budget stopped the pass
};

/// time_bound: add the time-resource completion bound (labeling_time_bound.hpp)
/// to the count bound; off only to test it (the best path does not depend on it).
RelaxedPricing price_relaxed(const AgentGraph& g, std::span<const double> pi, double floor,
                             int max_columns, const Deadline& deadline, long long label_budget,
                             int beam, const CriticalSet& critical, const CutDuals* cuts = nullptr,
                             bool time_bound = true);

}  // namespace teamtask::exact::detail
