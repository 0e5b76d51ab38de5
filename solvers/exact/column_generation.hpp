#pragma once
// Root column generation over the set-packing master (master.hpp): Clp
// solves the restricted master, each agent's pricing (labeling.hpp, or a
// scan of a fully enumerated column pool) returns its best columns for the
// duals. Every round yields the Lagrangian bound
//   L(pi, mu) = sum_j pi_j + sum_i max(mu_i, U_i(pi))
// where U_i(pi) bounds agent i's best score minus pi over its tasks: for any
// pi, mu >= 0 and any conflict-free solution x, value(x) <= L(pi, mu), so the
// bound holds even when pricing was cut short (U_i from open labels); with
// exact pricing at convergence it equals the LP optimum. With subset-row
// cuts in the master (subset_row.hpp) and their duals sigma >= 0,
//   L(pi, mu, sigma) = sum_j pi_j + sum_c sigma_c + sum_i max(mu_i, U_i(pi, sigma))
// where U_i also subtracts each path's cut penalty (docs/exact.md "Subset-row cuts").

#include <limits>
#include <vector>

#include "model/problem.hpp"
#include "solvers/exact/agent_graph.hpp"
#include "solvers/exact/column.hpp"
#include "solvers/exact/deadline.hpp"
#include "solvers/exact/labeling.hpp"
#include "solvers/exact/subset_row.hpp"

namespace teamtask::exact {

struct RootOptions {
  int columns_per_agent = 8;          ///< columns added per agent and round
  long long label_budget = 20'000'000;  ///< labels per pricing call (docs/exact.md "Work limits")
  int threads = 1;                     ///< classes of agents priced in parallel (results do not depend on it)
  int max_rounds = 10'000;             ///< safety cap on rounds
  /// Beam width of the heuristic pricing tried before the exact one (0: none).
  int beam = 300;
  /// Labels of all pricing calls together (0: no cap), a deterministic work
  /// limit: once reached, generation stops after the round (bound still valid).
  long long max_labels = 0;
  /// Columns of the restricted master (0: no cap): generation stops once it
  /// holds this many.
  long long max_columns = 0;
  /// Clp simplex iterations per master solve (0: no cap). A master LP that
  /// stops short of optimality stops the generation (see RootResult::lp_status).
  int lp_iteration_limit = 0;
  /// Branch-and-price (branching.hpp): per task, is its row an equality
  /// (== 1)? Empty: none. Each forced row gets an artificial column of score
  /// -forced_penalty (MasterLp::force_task); the bound stays valid for any
  /// penalty, duals of forced rows have either sign.
  std::vector<char> forced;
  double forced_penalty = 1.0;
  /// Also add a column whose (agent, task set) is already in the master when
  /// its optimistic score is higher (a better order; the incumbent's columns
  /// keep their heuristic orders, and a pricing pass may record a set in a
  /// worse order when the best order's label was dominated). On (the
  /// default, the root and every branch-and-price node): a converged LP
  /// holds every set's best order and its bound equals its LP value. Off:
  /// one column per (agent, set), the first seen; a pricing column refused
  /// as known can then end the generation with U_i above mu_i, a valid
  /// bound above the LP optimum.
  bool keep_better_orders = true;
  /// Per agent index: the pricing's critical set, carried from round to
  /// round and from call to call (labeling.hpp CriticalTasks; the caller
  /// keeps it across branch-and-price nodes). Null: solve_root carries one
  /// of its own between its rounds.
  std::vector<CriticalTasks>* critical = nullptr;
  /// Agents whose graph has at most this many usable tasks N_i and long
  /// routes (3 L_t >= N_i) are priced by the elementary labeling
  /// (price_elementary), the others by the relaxation (price): on small
  /// graphs with routes that long the relaxation's paths repeat tasks so
  /// often that its passes cost more than they save; from about 50 tasks
  /// with wide windows (OPTW, 50 customers) the relaxation wins again
  /// (measured, docs/exact.md "Pricing: decremental state-space
  /// relaxation"). 0: the relaxation for every agent.
  int elementary_tasks = 40;
  /// Agents whose graphs are identical (agent_classes.hpp: tasks, legs,
  /// scores, windows, L_t, start, home, speed, fuel) are priced once per
  /// round as one class, by the member with the smallest mu_i, and every
  /// member takes the columns of positive reduced cost for it; labels,
  /// label shares, critical sets and threads are then per class
  /// (docs/exact.md "Identical agents"). Off: every agent priced alone.
  bool share_identical_agents = true;
  /// Subset-row cuts in the master from the start (branch-and-price nodes:
  /// the root's cuts, valid for every integer solution).
  std::vector<SubsetRowCut> cuts;
  /// Separate subset-row cuts whenever the generation converges (exact
  /// pricing, no improving column), then go on generating; off: the LP
  /// bound of the plain set packing (docs/exact.md "Subset-row cuts").
  bool separate_cuts = false;
  SeparationOptions separation;     ///< violation threshold, cuts per round
  int max_cuts = 150;               ///< cuts in the master at most (separation stops there)
  int max_cut_rounds = 10;          ///< separation rounds that added cuts, at most
  /// A known solution's value (exact: the incumbent z): no separation once
  /// the bound proves it optimal (tolerance.hpp), nothing left to cut.
  double cut_target = -std::numeric_limits<double>::infinity();
};

struct RootResult {
  std::vector<Column> columns;   ///< every column of the restricted master
  double lp_value = 0.0;         ///< last restricted master LP value
  double bound = 0.0;            ///< best Lagrangian bound L found
  std::vector<double> pi;        ///< task duals of the best bound
  std::vector<double> term;      ///< per agent max(mu_i, U_i) of the best bound
  bool converged = false;        ///< exact pricing found no improving column
  int rounds = 0;
  long long labels = 0;          ///< labels created by pricing
  long long passes = 0;          ///< labeling passes of the pricing (relaxation passes)
  /// Clp's status of the last master solve; non-zero: that LP was not
  /// optimal, the generation stopped there and its duals were not used
  /// (bound from the rounds before; +infinity when there were none).
  int lp_status = 0;
  bool work_limited = false;     ///< max_rounds, max_labels or max_columns stopped it
  bool timed_out = false;        ///< the deadline stopped it (or a pricing call)
  /// x of `columns` in the last optimal master LP (0 for columns added after
  /// it); empty when no master LP was optimal. Used for branching.
  std::vector<double> values;
  double artificial = 0.0;       ///< artificial columns' total value in that LP
  /// The master's cuts (RootOptions::cuts first) and, in `sigma`, their
  /// duals of the best bound (0 for cuts added after it).
  CutDuals cut_duals;
  int cuts_added = 0;            ///< cuts separated by this call
  int cut_rounds = 0;            ///< separation rounds that added cuts
  /// The best bound when the first cuts were separated (+infinity: none were).
  double bound_before_cuts = std::numeric_limits<double>::infinity();
};

/// Column generation from `initial` columns. `pool`, when given, holds every
/// column of each agent (by agent index) and replaces the labeling. Stops at
/// convergence, a work limit, a non-optimal master LP or the deadline; the
/// bound is valid in every case (+infinity when no master LP was optimal).
RootResult solve_root(const Problem& problem, const std::vector<AgentGraph>& graphs,
                      const std::vector<Column>& initial,
                      const std::vector<std::vector<Column>>* pool, const Deadline& deadline,
                      const RootOptions& options);

}  // namespace teamtask::exact
