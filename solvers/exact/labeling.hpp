#pragma once
// Labeling algorithms over one agent's elementary paths (at most L_t tasks,
// time windows, return deadline), with task prices pi subtracted: the
// adjusted score of a path is its score minus the sum of pi over its tasks.
//
// - price(): the best adjusted paths (pricing of the column generation, an
//   elementary longest path with time windows) by decremental state-space
//   relaxation (Righini & Salani 2009, labeling_dssr.cpp): passes of a
//   labeling that enforces elementarity on a growing critical set only.
//   Dominance on (critical tasks visited or unreachable, count, finish time,
//   adjusted score) per last task, as in Feillet, Dejax, Gendreau & Gueguen
//   (2004); completion bounds prune labels. The critical set may be carried
//   from one call to the next (CriticalTasks).
// - price_elementary(): one pass with every task critical (the Feillet et al.
//   labeling itself; the test oracle of price()).
// - enumerate(): every task set whose best order reaches a threshold, each with
//   its best order and earliest times (dominance only among labels with the
//   same set and last task, on finish time and score). When g.retime, labels
//   score with the reward envelopes (optimistic), there is no dominance, and
//   each set's column is its best order re-timed exactly (column.hpp).
// Both stop at the deadline or label budget and then say so; price() still
// returns a valid upper bound.

#include <limits>
#include <span>
#include <vector>

#include "solvers/exact/agent_graph.hpp"
#include "solvers/exact/column.hpp"
#include "solvers/exact/deadline.hpp"
#include "solvers/exact/subset_row.hpp"

namespace teamtask::exact {

struct PricingResult {
  std::vector<Column> columns;  ///< paths with adjusted score > floor, best first
  std::vector<double> adjusted;  ///< adjusted score of each column
  /// Upper bound U on the adjusted score of every path of the agent, valid in
  /// the form max(floor, best path) <= max(floor, U); exact when complete.
  double upper_bound = -std::numeric_limits<double>::infinity();
  bool complete = true;  ///< false when the deadline or the label budget stopped it
  bool timed_out = false;  ///< the deadline stopped it
  long long labels = 0;  ///< labels created
  int relaxation_passes = 1;  ///< labeling passes (price(): one per critical set tried)
  int critical_tasks = 0;     ///< tasks of the last critical set
};

/// The critical set of one agent carried from one pricing call to the next
/// (Righini & Salani 2009: a task once found repeated stays critical).
/// price() starts its first pass from these tasks (those still in the graph)
/// and appends every task it makes critical.
struct CriticalTasks {
  std::vector<TaskIndex> tasks;  ///< in the order they became critical
};

/// At most `max_columns` best paths of agent g.agent with adjusted score
/// > floor (floor: e.g. the dual of the agent's convexity row). With beam > 0
/// only the `beam` labels of best completion bound are extended per level (a
/// heuristic: complete = false when labels were left, the bound stays valid).
/// `carried` (may be null: start from an empty critical set) is read and
/// extended; any starting set gives the same best path and a valid bound.
/// `cuts` (may be null): subset-row cut duals; a path's adjusted score then
/// also subtracts sigma_c floor(|P ∩ S_c| / 2) (subset_row.hpp; each label
/// pays sigma_c on its second visit to S_c, docs/exact.md "Subset-row cuts").
PricingResult price(const AgentGraph& g, std::span<const double> pi, double floor,
                    int max_columns, const Deadline& deadline, long long label_budget,
                    int beam = 0, CriticalTasks* carried = nullptr, const CutDuals* cuts = nullptr);

/// The same contract as price(), by one elementary labeling pass (every
/// task critical): slower, kept as the oracle of the relaxation's tests.
PricingResult price_elementary(const AgentGraph& g, std::span<const double> pi, double floor,
                               int max_columns, const Deadline& deadline, long long label_budget,
                               int beam = 0, const CutDuals* cuts = nullptr);

struct EnumerationResult {
  std::vector<Column> columns;  ///< one per task set: best order, exact score
  bool complete = true;         ///< false when stopped by the deadline or budget
  bool timed_out = false;       ///< the deadline stopped it
  long long labels = 0;
};

/// Every task set of agent g.agent whose best order has score > 0 and adjusted
/// score >= threshold (threshold = -infinity with pi = 0: all columns); when
/// g.retime, scores and threshold are the optimistic ones, and every set with
/// an order of true adjusted score >= threshold gets its best true order.
EnumerationResult enumerate(const AgentGraph& g, std::span<const double> pi, double threshold,
                            const Deadline& deadline, long long label_budget);

}  // namespace teamtask::exact
