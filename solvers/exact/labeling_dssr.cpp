// price(): the pricing of the column generation by decremental state-space
// relaxation (Righini & Salani 2009, Networks 51(3)). Theta starts empty, or
// from the tasks carried from the agent's earlier calls (CriticalTasks);
// each pass (labeling_price.cpp) enforces elementarity on Theta only, so
// labels carry few bits and dominate far more. When recorded paths repeat
// tasks, those join Theta and the pass is repeated; when every recorded path
// is elementary, the best is the best elementary path. Only elementary paths are
// columns. Every pass's best recorded value bounds every elementary path
// (labeling_relaxed.hpp), so a pass stopped by the deadline or the label
// budget still gives a valid upper bound (docs/exact.md "Pricing: decremental
// state-space relaxation").
//
// price_elementary(): one pass with Theta = every task, the elementary
// labeling of Feillet et al. (2004) (the pricing before the relaxation; kept
// as a test oracle).

#include <algorithm>
#include <limits>
#include <map>

#include "solvers/exact/labeling.hpp"
#include "solvers/exact/labeling_relaxed.hpp"

namespace teamtask::exact {

namespace {

/// Keeps the `max_columns` best distinct elementary paths over all passes.
class ColumnMerge {
 public:
  explicit ColumnMerge(int max_columns) : max_columns_(std::max(1, max_columns)) {}
  void add(PricingResult& r) {
    for (std::size_t c = 0; c < r.columns.size(); ++c) {
      auto [it, fresh] = best_.try_emplace(r.columns[c].order, r.adjusted[c], r.columns[c]);
      if (!fresh && r.adjusted[c] > it->second.first) it->second = {r.adjusted[c], r.columns[c]};
    }
  }
  void into(PricingResult& out) {
    std::vector<std::pair<double, const Column*>> all;
    for (const auto& [order, entry] : best_) all.emplace_back(entry.first, &entry.second);
    // Ties: the map's (lexicographic order) sequence, so the result is deterministic.
    std::stable_sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    if (static_cast<int>(all.size()) > max_columns_) all.resize(static_cast<std::size_t>(max_columns_));
    for (const auto& [adjusted, column] : all) {
      out.columns.push_back(*column);
      out.adjusted.push_back(adjusted);
    }
  }

 private:
  int max_columns_;
  std::map<std::vector<TaskIndex>, std::pair<double, Column>> best_;
};

}  // namespace

PricingResult price(const AgentGraph& g, std::span<const double> pi, double floor,
                    int max_columns, const Deadline& deadline, long long label_budget, int beam,
                    CriticalTasks* carried, const CutDuals* cuts) {
  detail::CriticalSet critical = detail::CriticalSet::none(g);
  if (carried != nullptr) {
    // Tasks a branching decision removed from the graph take no bit here
    // and stay carried for later calls.
    for (const TaskIndex k : carried->tasks) {
      if (g.usable[static_cast<std::size_t>(k)] != 0) critical.add(k);
    }
  }
  ColumnMerge merge(max_columns);
  PricingResult out;
  out.upper_bound = std::numeric_limits<double>::infinity();
  out.relaxation_passes = 0;
  for (;;) {
    detail::RelaxedPricing pass = detail::price_relaxed(g, pi, floor, max_columns, deadline,
                                                        label_budget - out.labels, beam, critical, cuts);
    ++out.relaxation_passes;
    out.labels += pass.result.labels;
    out.timed_out = out.timed_out || pass.result.timed_out;
    // Each pass's bound holds for every elementary path: keep the smallest.
    out.upper_bound = std::min(out.upper_bound, pass.result.upper_bound);
    merge.add(pass.result);
    if (pass.stopped) {
      out.complete = false;
      break;
    }
    if (pass.repeated.empty()) {
      // Every recorded path of the pass is elementary, so its best is the
      // best elementary path (or no path beats the floor).
      out.complete = pass.result.complete;
      break;
    }
    for (const TaskIndex k : pass.repeated) {
      // A repeated task is in the graph and was not critical, so not carried.
      if (carried != nullptr && !critical.contains(k)) carried->tasks.push_back(k);
      critical.add(k);
    }
    if (out.labels >= label_budget) {
      out.complete = false;  // the budget is spent: the bound of the passes so far
      break;
    }
  }
  out.critical_tasks = critical.size;
  merge.into(out);
  return out;
}

PricingResult price_elementary(const AgentGraph& g, std::span<const double> pi, double floor,
                               int max_columns, const Deadline& deadline, long long label_budget,
                               int beam, const CutDuals* cuts) {
  const detail::CriticalSet critical = detail::CriticalSet::all(g);
  PricingResult r =
      detail::price_relaxed(g, pi, floor, max_columns, deadline, label_budget, beam, critical, cuts).result;
  r.critical_tasks = critical.size;
  return r;
}

}  // namespace teamtask::exact
