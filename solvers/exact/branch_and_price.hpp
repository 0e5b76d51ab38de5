#pragma once
// Internal: branch-and-price over the set-packing master (docs/exact.md
// "Branch-and-price"; Barnhart, Johnson, Nemhauser, Savelsbergh & Vance 1998,
// "Branch-and-price: column generation for solving huge integer programs").
// Every node runs column generation (solve_root) on the agents' graphs
// restricted by its decisions (branching.hpp) from its parent's columns that
// respect them; its bound is the smallest Lagrangian bound of its chain, valid
// however the pricing was cut short. Best-bound order; a node whose bound is
// within objective_tolerance of the incumbent is pruned; an integral LP
// solution becomes an incumbent only through to_solution (re-scored).

#include "solvers/exact/column_generation.hpp"
#include "solvers/exact/deadline.hpp"
#include "solvers/exact/phases.hpp"

namespace teamtask::exact::detail {

struct BranchAndPriceResult {
  /// The tree is closed: every node pruned or integral within tolerance of
  /// the incumbent, so the incumbent is optimal (within objective_tolerance).
  bool closed = false;
  /// When not closed: a proved upper bound on the optimum, the largest bound
  /// of the open (and unbranchable) nodes, never above the root's bound.
  double bound = 0.0;
  long long nodes = 0;          ///< nodes whose LP was solved (the root included)
  long long open_nodes = 0;     ///< nodes left open at the stop
  long long stuck_nodes = 0;    ///< open nodes no rule could branch (see .cpp)
  int depth_max = 0;
  long long task_visit_branches = 0;
  long long agent_task_branches = 0;
  long long heuristic_mips = 0;  ///< CBC runs over a node's columns
  double time_nodes_s = 0.0;     ///< column generation at the nodes
  double time_heuristic_s = 0.0;  ///< CBC at the nodes
};

/// Branch-and-price from the root's column generation `root` (its columns,
/// bound and LP solution); improves ctx.incumbent, counts labels in ctx and
/// sets ctx's limit flags. Stops at the deadline, options.max_bp_nodes or
/// options.max_labels (then closed = false).
BranchAndPriceResult branch_and_price(const Problem& problem, Context& ctx, const Options& options,
                                      const RootResult& root, const Deadline& deadline);

}  // namespace teamtask::exact::detail
