#pragma once
// The set-packing master over columns (one agent's task set each):
//   max sum_k score_k x_k
//   s.t. sum_{k contains j} x_k <= 1   for every task j
//        sum_{k of agent i} x_k <= 1   for every agent i
//        sum_k floor(|k ∩ S_c| / 2) x_k <= 1   for every subset-row cut c (LP only)
// as an LP over Clp (column generation) and as a MIP over CBC. Small adapters
// of our own: the rest of the solver never sees COIN pointers or logs.

#include <memory>
#include <vector>

#include "solvers/exact/column.hpp"
#include "solvers/exact/subset_row.hpp"

namespace teamtask::exact {

/// The restricted master LP; columns are appended, the basis is kept warm.
class MasterLp {
 public:
  MasterLp(int num_tasks, int num_agents);
  ~MasterLp();
  MasterLp(const MasterLp&) = delete;
  MasterLp& operator=(const MasterLp&) = delete;

  /// Makes task j's row an equality (== 1, a branch-and-price decision,
  /// branching.hpp) with an artificial column of score -penalty on that row
  /// only, so the restricted master stays feasible (big-M phase I). Call
  /// before the first add(). The row's dual is then not clipped (free sign).
  void force_task(int task, double penalty);
  /// Sum of the artificial columns' values after solve() (0 without forced rows).
  double artificial_sum() const;
  /// Appends subset-row cut rows (subset_row.hpp) over the columns so far;
  /// columns added later get their coefficients too.
  void add_cuts(const std::vector<SubsetRowCut>& cuts);
  const std::vector<SubsetRowCut>& cuts() const { return cuts_; }
  /// Appends a column (x_k in [0, 1]).
  void add(const Column& column);
  /// Appends columns in one batch.
  void add(const std::vector<Column>& columns);
  /// Re-optimises; false when Clp did not reach optimality (then status()
  /// says why, and objective and duals prove nothing).
  bool solve();
  /// Clp's status of the last solve(): 0 optimal, 1 infeasible, 2 unbounded,
  /// 3 iteration limit, 4 errors.
  int status() const;
  /// Caps Clp's simplex iterations per solve() (0: no cap).
  void set_iteration_limit(int iterations);
  int size() const { return static_cast<int>(columns_.size()); }
  const std::vector<Column>& columns() const { return columns_; }
  /// Value of the LP (maximisation) after solve().
  double objective() const;
  /// Duals of the task rows (>= 0, clipped; forced rows unclipped) after solve().
  std::vector<double> task_duals() const;
  /// Duals of the agent rows (>= 0, clipped) after solve().
  std::vector<double> agent_duals() const;
  /// Duals sigma_c of the cut rows (>= 0, clipped) after solve(), with the cuts.
  CutDuals cut_duals() const;
  /// x_k after solve().
  std::vector<double> values() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int num_tasks_;
  int num_agents_;
  std::vector<Column> columns_;
  std::vector<SubsetRowCut> cuts_;  ///< rows num_tasks + num_agents + c
  std::vector<char> forced_;  ///< per task: row == 1 (force_task)
  int artificial_ = 0;        ///< artificial columns, Clp's first columns
};

/// Result of the master MIP.
struct MipResult {
  std::vector<int> chosen;  ///< indices of the columns with x_k = 1
  double objective = 0.0;   ///< value of `chosen`
  /// Proved upper bound on the MIP over these columns: max(CBC's best
  /// possible value, objective + tol) (nodes pruned by the cutoff increment).
  double bound = 0.0;
  /// CBC proved optimality and bound <= objective + tol(objective).
  bool optimal = false;
  long long nodes = 0;      ///< branch-and-bound nodes CBC processed
  bool node_limited = false;  ///< MipOptions::max_nodes stopped CBC
  bool time_limited = false;  ///< the wall clock stopped the root LP or CBC
  double solve_seconds = 0.0;  ///< wall time of root LP + CBC (after building the master)
};

struct MipOptions {
  double seconds = 60.0;        ///< wall-clock limit (safety net)
  int max_nodes = 0;            ///< CBC node limit, a deterministic work limit (0: none)
  std::vector<int> start;       ///< a feasible set of column indices to start from
};

/// Solves the set-packing MIP over `columns` with CbcModel::branchAndBound over
/// OsiClpSolverInterface, clique and probing cuts, logs silenced. Re-entrant.
MipResult solve_master_mip(int num_tasks, int num_agents, const std::vector<Column>& columns,
                           const MipOptions& options);

}  // namespace teamtask::exact
