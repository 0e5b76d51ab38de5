#pragma once
// Proved optima and upper bounds of docs/spec.md §2, see docs/exact.md.
//
// Formulation: set packing over columns, a column being one agent's task set
// (<= L_t compatible tasks) executed in its best order at its best times
// (earliest for non-increasing rewards, else re-timed exactly), scored exactly.
// Score kinds: see require_exact_scores (agent_graph.hpp) and
// docs/exact.md "Score kinds". Columns come from a full enumeration when it is small, else
// from column generation with labeling pricing followed by an enumeration of
// the columns whose reduced cost leaves them a chance to beat the incumbent;
// the master MIP is solved by CBC. When that enumeration does not complete,
// branch-and-price (branch_and_price.hpp) takes over.

#include <atomic>
#include <map>

#include "model/problem.hpp"
#include "model/solution.hpp"

namespace teamtask::exact {

/// Where the incumbent comes from before any column is priced (docs/exact.md
/// "Start solution"); it only prunes, never proves.
enum class PrimalStart {
  sga,  ///< SGA's solution
  ils,  ///< the better of SGA's and the ILS's (docs/ils.md) from it
};

/// Cutting planes added to the root master (`--cuts`, docs/exact.md "Subset-row cuts").
enum class Cuts {
  none,        ///< the plain set-packing LP
  subset_row,  ///< subset-row cuts over task triples (Jepsen et al. 2008)
};

struct Options {
  double time_limit_s = 60.0;  ///< wall-clock limit of the whole solve (s), > 0
  int threads = 1;             ///< pricing threads (results do not depend on it), >= 1
  /// Labels allowed for the full enumeration of all columns (all agents), whose
  /// pool then replaces the labeling pricing; above it (and with 0) the solver
  /// prices columns by labeling. Pricing is faster beyond tiny instances.
  long long enumeration_budget = 50'000;
  /// Labels allowed per agent (per class of identical agents) when
  /// enumerating the columns within the gap.
  long long gap_enumeration_budget = 4'000'000;
  /// Deterministic work limits (docs/exact.md, "Work limits"; 0: none). A
  /// run stopped by one of them gives the same status, bound and objective on
  /// every machine and under any load; time_limit_s stays as a safety net.
  long long max_labels = 0;   ///< labels of all labeling phases together
  int max_nodes = 0;          ///< CBC branch-and-bound nodes per master MIP
  long long max_columns = 0;  ///< columns of the restricted master LP and of each master MIP
  int max_cg_rounds = 0;      ///< column-generation rounds (per node of branch-and-price)
  /// Branch-and-price nodes (docs/exact.md "Branch-and-price"; 0: none), a
  /// deterministic work limit.
  long long max_bp_nodes = 0;
  /// Branch-and-price only: no full or gap-restricted enumeration, the tree
  /// runs right after the root and its master MIP (`--branching`). Otherwise
  /// branch-and-price runs when the gap-restricted enumeration does not complete.
  bool branching = false;
  /// The start incumbent (`--start`); lp-bound always starts from SGA's.
  PrimalStart start = PrimalStart::ils;
  /// When set (by another thread), every deadline check sees an expired
  /// deadline and the solve throws teamtask::Interrupted between phases
  /// (methods::SolveContext::stop). A running CBC master MIP is not cut short.
  const std::atomic<bool>* stop = nullptr;
  /// `--latest-start ID@T`: agent ID starts no service after T (by agent id).
  /// The status and bound are then those of the instance with these
  /// deadlines — the mission's clairvoyant bound gives a failing UAV its
  /// failure time (docs/scenario.md "The clairvoyant bound").
  std::map<int, double> latest_start;
  /// Agents with identical graphs (same start, home, speed, fuel, windows,
  /// L_t, latest start; agent_classes.hpp) are priced and enumerated once
  /// per class instead of once per agent: the same optima and valid bounds,
  /// less work on TOP/TOPTW teams (docs/exact.md "Identical agents").
  /// Off: every agent separately (`--separate-agents`).
  bool share_identical_agents = true;
  /// Subset-row cuts separated at the root once its generation converges,
  /// kept in every branch-and-price node's master (`--cuts`; default on,
  /// measured in docs/exact.md "Subset-row cuts"; none: the run of before).
  Cuts cuts = Cuts::subset_row;
  /// Problems with the options (empty: valid).
  std::vector<std::string> validate() const;
};

/// `exact`: status `optimal` with bound = objective (the proved bound is
/// within objective_tolerance of it, tolerance.hpp), or, when a work limit or
/// the time limit stops it, `feasible` with the best solution found (at least
/// SGA's) and the best proved bound. stats.extra: columns, labels, cg_rounds,
/// lp_bound, mip_nodes, work_limited, time_limited. Throws InternalError
/// when a proved bound lies below the verified objective (never clamps).
/// Throws UnsupportedError for moving targets or score kinds it cannot solve
/// exactly (require_exact_scores), std::invalid_argument for bad options.
Solution solve(const Problem& problem, const Options& options = {});

/// Parses "ID@T" (a non-negative integer id, a finite time). Throws
/// std::invalid_argument naming --latest-start.
std::pair<int, double> parse_latest_start(const std::string& text);

/// `lp-bound`: status `bound_only`; bound = the LP relaxation of the column
/// formulation (Lagrangian bound when pricing is cut short by the time limit),
/// objective = the better of SGA and the master MIP over the generated columns.
Solution lp_bound(const Problem& problem, const Options& options = {});

/// `assignment` (L_t = 1 only): the optimal assignment by min-cost flow
/// (LEMON NetworkSimplex) when LEMON is available, else by the CBC master.
/// Status `optimal`. Throws UnsupportedError when max_bundle != 1, targets move, or a
/// task's best time has no closed form (gaussian revisit with several peaks).
Solution assignment(const Problem& problem, const Options& options = {});

/// The L_t = 1 optimum by LEMON's NetworkSimplex (min-cost flow). Throws
/// UnsupportedError when max_bundle != 1 or LEMON was not found at build time.
Solution assignment_flow(const Problem& problem);
/// The L_t = 1 optimum by the CBC set-packing master over single-task columns.
Solution assignment_cbc(const Problem& problem, const Options& options = {});
/// Was LEMON found at build time?
bool have_flow_assignment();

}  // namespace teamtask::exact
