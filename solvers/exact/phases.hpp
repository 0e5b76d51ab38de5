#pragma once
// Internal: the phases shared by `exact` and `lp-bound` (exact.cpp).

#include <optional>
#include <string>
#include <vector>

#include "model/solution.hpp"
#include "solvers/exact/agent_graph.hpp"
#include "solvers/exact/column_generation.hpp"
#include "solvers/exact/deadline.hpp"
#include "solvers/exact/exact.hpp"
#include "solvers/exact/master.hpp"

namespace teamtask::exact::detail {

/// Solver state of one solve: the incumbent, per-agent graphs, the pool.
struct Context {
  Solution incumbent;                      ///< best solution so far (SGA first)
  std::vector<Column> incumbent_columns;   ///< its non-empty plans as columns
  std::vector<AgentGraph> graphs;          ///< per agent index
  std::vector<std::vector<Column>> pool;   ///< all columns per agent, when have_pool
  bool have_pool = false;
  long long labels = 0;                    ///< labels created so far
  /// Per agent: the pricing's critical set, carried through the root's
  /// rounds and every branch-and-price node (RootOptions::critical).
  std::vector<CriticalTasks> critical;
  MipResult last_mip;                      ///< result of the last improve()
  bool last_mip_valid = false;
  long long mip_nodes = 0;                 ///< CBC nodes over all improve() calls
  bool work_limited = false;               ///< a work limit (Options) cut a phase short
  bool mip_time_limited = false;           ///< CBC or its root LP stopped at the clock
  bool time_limited = false;               ///< the clock cut a labeling phase short
  int incumbent_paths_dropped = 0;         ///< start paths outside the model (to_columns)
  double start_objective = 0.0;            ///< SGA's, as a start (its paths in the model)
  std::optional<double> ils_objective;     ///< the ILS's, as a start, when it ran
  bool ils_time_limited = false;           ///< the ILS stopped on its share of the time
};

/// `budget`, or less when options.max_labels leaves fewer labels.
long long labels_left(const Context& ctx, const Options& options, long long budget);
/// `otherwise`, or options.max_columns when smaller and set.
std::size_t column_cap(const Options& options, std::size_t otherwise);
/// The work-limit and time-limit flags and the options into `out`.
void record_limits(Solution& out, const Options& options, const Context& ctx);
/// Keeps the `keep` columns of best adjusted score (score - pi - cut
/// penalty, subset_row.hpp), in their order.
void keep_best(std::vector<Column>& columns, const std::vector<double>& pi, std::size_t keep,
               const CutDuals& cuts = {});
/// Throws std::invalid_argument when the options are not valid.
void check(const Options& options);
/// The solve's deadline (time limit minus a margin for output).
Deadline make_deadline(const Options& options);
/// Throws Interrupted when the caller's stop flag (Options::stop) is set.
void throw_if_stopped(const Deadline& deadline, const std::string& method);
/// The start incumbent (SGA's, or with PrimalStart::ils the better of SGA's
/// and the ILS's) and the per-agent graphs.
Context start(const Problem& problem, const Options& options, PrimalStart primal);
/// Enumerates every column of every agent within options.enumeration_budget
/// labels and 30% of the time left; false (and no pool) when it does not fit.
bool enumerate_pool(Context& ctx, const Options& options, const Deadline& deadline);
/// Root column generation (pool pricing when ctx has a pool).
RootResult root(const Problem& problem, Context& ctx, const Options& options,
                const Deadline& deadline);
/// Master MIP over the incumbent's columns plus `columns` (CBC node limit
/// options.max_nodes, wall-clock `seconds`); keeps any verified better solution.
void improve(const Problem& problem, Context& ctx, const Options& options,
             const std::vector<Column>& columns, double seconds, const std::string& method);

}  // namespace teamtask::exact::detail
