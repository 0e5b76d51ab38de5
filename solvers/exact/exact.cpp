// `exact`: the orchestration of the phases (docs/exact.md).
//   0. incumbent from SGA, improved by the ILS (Options::start);
//   1. full enumeration of every agent's columns when it fits the budget;
//   2. root column generation (pool scan or labeling pricing) -> bound L;
//   3. master MIP over the generated columns -> better incumbent z;
//   4. the columns that could still be in a solution better than z: those with
//      adjusted score >= z - (L - term_i) (Lagrangian argument, see
//      column_generation.hpp), from the pool or by gap-restricted enumeration;
//   5. master MIP over them: its optimum, or z, is the optimum when step 4
//      was complete;
//   6. otherwise (or right after step 3 with Options::branching, steps 1
//      and 4-5 skipped) branch-and-price from the root (branch_and_price.hpp).

#include "solvers/exact/exact.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>

#include "model/error.hpp"
#include "solvers/exact/agent_classes.hpp"
#include "solvers/exact/branch_and_price.hpp"
#include "solvers/exact/column_generation.hpp"
#include "solvers/exact/labeling.hpp"
#include "solvers/exact/master.hpp"
#include "solvers/exact/phases.hpp"
#include "solvers/exact/solution_build.hpp"
#include "solvers/exact/tolerance.hpp"
#include "solvers/ils/ils.hpp"
#include "solvers/sga/sga.hpp"

namespace teamtask::exact {

std::vector<std::string> Options::validate() const {
  std::vector<std::string> problems;
  if (!(time_limit_s > 0.0)) problems.emplace_back("time limit must be > 0");
  if (threads < 1) problems.emplace_back("threads must be >= 1");
  if (enumeration_budget < 0) problems.emplace_back("enumeration budget must be >= 0");
  if (gap_enumeration_budget < 0) problems.emplace_back("gap enumeration budget must be >= 0");
  if (max_labels < 0) problems.emplace_back("--max-labels must be >= 0");
  if (max_nodes < 0) problems.emplace_back("--max-nodes must be >= 0");
  if (max_columns < 0) problems.emplace_back("--max-columns must be >= 0");
  if (max_cg_rounds < 0) problems.emplace_back("--max-cg-rounds must be >= 0");
  if (max_bp_nodes < 0) problems.emplace_back("--max-bp-nodes must be >= 0");
  for (const auto& [id, t] : latest_start) {
    if (!std::isfinite(t)) problems.push_back("--latest-start " + std::to_string(id) + ": the time must be finite");
  }
  return problems;
}

std::pair<int, double> parse_latest_start(const std::string& text) {
  const auto bad = [&] {
    return std::invalid_argument("--latest-start: expected ID@T (a non-negative integer id, a finite time), got '" +
                                 text + "'");
  };
  const auto at = text.find('@');
  if (at == std::string::npos || at == 0 || at > 9) throw bad();
  const std::string id = text.substr(0, at), time = text.substr(at + 1);
  if (id.find_first_not_of("0123456789") != std::string::npos) throw bad();
  std::size_t used = 0;
  double t = 0.0;
  try {
    t = std::stod(time, &used);
  } catch (const std::exception&) {
    throw bad();
  }
  if (used != time.size() || !std::isfinite(t)) throw bad();
  return {std::stoi(id), t};
}

namespace {
/// Below this many seconds left the final MIP is not started.
constexpr double kMinMipSeconds = 0.02;
/// Columns kept for the final MIP when the gap enumeration was cut short.
constexpr std::size_t kIncompleteMipColumns = 20'000;
/// Share of the time left for that MIP; branch-and-price gets the rest.
constexpr double kIncompleteMipShare = 0.3;
/// Share of the time limit the start's local search may take at most (it
/// ordinarily stops earlier, on its own iteration rule: docs/ils.md).
constexpr double kIlsTimeShare = 0.2;
/// The full enumeration is tried only when the task sets up to L_t number at
/// most this many per label of budget (windows cut most of them).
constexpr double kPoolSetsPerLabel = 4.0;
}  // namespace

namespace detail {

void keep_best(std::vector<Column>& columns, const std::vector<double>& pi, std::size_t keep,
               const CutDuals& cuts) {
  if (columns.size() <= keep) return;
  std::vector<std::pair<double, std::size_t>> order;
  order.reserve(columns.size());
  for (std::size_t k = 0; k < columns.size(); ++k) {
    double a = columns[k].optimistic;
    for (const TaskIndex j : columns[k].order) a -= pi[static_cast<std::size_t>(j)];
    if (!cuts.empty()) a -= cut_penalty(cuts, columns[k].order);
    order.emplace_back(-a, k);
  }
  std::nth_element(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(keep), order.end());
  order.resize(keep);
  std::sort(order.begin(), order.end(), [](const auto& x, const auto& y) { return x.second < y.second; });
  std::vector<Column> kept;
  kept.reserve(keep);
  for (const auto& entry : order) kept.push_back(std::move(columns[entry.second]));
  columns = std::move(kept);
}

long long labels_left(const Context& ctx, const Options& options, long long budget) {
  if (options.max_labels <= 0) return budget;
  return std::min(budget, std::max(0LL, options.max_labels - ctx.labels));
}

std::size_t column_cap(const Options& options, std::size_t otherwise) {
  if (options.max_columns <= 0) return otherwise;
  return std::min(otherwise, static_cast<std::size_t>(options.max_columns));
}

void check(const Options& options) {
  const std::vector<std::string> problems = options.validate();
  if (!problems.empty()) throw std::invalid_argument("exact options: " + problems.front());
}

Deadline make_deadline(const Options& options) {
  // Keep a margin for building the solution and writing it.
  const double margin = std::min(0.1, 0.05 * options.time_limit_s);
  return Deadline(options.time_limit_s - margin, options.stop);
}

void throw_if_stopped(const Deadline& deadline, const std::string& method) {
  if (deadline.stopped()) {
    throw Interrupted(method + ": stopped by the caller after " + std::to_string(deadline.elapsed()) + " s");
  }
}

/// `start` as the incumbent: its plans that are columns of the model (a path
/// can fall outside it, e.g. past a latest start: see to_columns), re-scored
/// when some were dropped. `dropped` counts them.
Solution as_incumbent(const Problem& problem, const std::vector<AgentGraph>& graphs, Solution start,
                      std::vector<Column>& columns, int& dropped) {
  // The start method's statistics and options are not exact's.
  start.stats = {};
  start.options.clear();
  start.insertions.clear();
  columns = to_columns(problem, graphs, start);
  std::size_t busy = 0;
  for (const AgentPlan& plan : start.plans) busy += plan.path.empty() ? 0 : 1;
  dropped = static_cast<int>(busy - columns.size());
  if (dropped == 0) return start;
  return to_solution(problem, columns, start.method);
}

Context start(const Problem& problem, const Options& options, PrimalStart primal) {
  Context ctx;
  ctx.graphs.reserve(static_cast<std::size_t>(problem.num_agents()));
  for (AgentIndex i = 0; i < problem.num_agents(); ++i) {
    const auto deadline = options.latest_start.find(problem.agent(i).id);
    ctx.graphs.push_back(build_agent_graph(
        problem, i, deadline == options.latest_start.end() ? std::numeric_limits<double>::infinity() : deadline->second));
  }
  // The start solution is a convenience, never part of a proof: SGA's
  // (static and moving targets alike), or the better of SGA's and the ILS's
  // (docs/exact.md "Start solution").
  ctx.incumbent = as_incumbent(problem, ctx.graphs, sga::solve(problem), ctx.incumbent_columns,
                               ctx.incumbent_paths_dropped);
  ctx.start_objective = ctx.incumbent.objective;
  if (primal == PrimalStart::ils) {
    const Solution searched = ils::solve(
        problem, {.time_limit_s = kIlsTimeShare * options.time_limit_s, .stop = options.stop});
    std::vector<Column> columns;
    int dropped = 0;
    Solution candidate = as_incumbent(problem, ctx.graphs, searched, columns, dropped);
    ctx.ils_objective = candidate.objective;
    ctx.ils_time_limited = searched.status == Status::not_converged;
    if (candidate.objective > ctx.incumbent.objective) {
      ctx.incumbent = std::move(candidate);
      ctx.incumbent_columns = std::move(columns);
      ctx.incumbent_paths_dropped = dropped;
    }
  }
  return ctx;
}

bool enumerate_pool(Context& ctx, const Options& options, const Deadline& deadline) {
  // Identical agents have the same columns: one enumeration per class.
  const std::vector<std::vector<AgentIndex>> classes = agent_classes(ctx.graphs, options.share_identical_agents);
  // Hopeless when the number of task sets dwarfs the budget: skip the attempt.
  double sets = 0.0;
  for (const std::vector<AgentIndex>& members : classes) {
    const AgentGraph& g = ctx.graphs[static_cast<std::size_t>(members.front())];
    double binom = 1.0;
    const auto n = static_cast<double>(g.tasks.size());
    for (int k = 1; k <= g.max_bundle && k <= static_cast<int>(g.tasks.size()); ++k) {
      binom *= (n - k + 1) / k;
      sets += binom;
    }
  }
  if (sets > kPoolSetsPerLabel * static_cast<double>(options.enumeration_budget)) return false;
  const Deadline share = deadline.share(0.3);
  long long left = labels_left(ctx, options, options.enumeration_budget);
  if (left <= 0) return false;
  ctx.pool.assign(ctx.graphs.size(), {});
  const std::vector<double> zero(ctx.graphs.empty() ? 0 : static_cast<std::size_t>(ctx.graphs[0].num_tasks), 0.0);
  for (const std::vector<AgentIndex>& members : classes) {
    const auto first = static_cast<std::size_t>(members.front());
    EnumerationResult r = enumerate(ctx.graphs[first], zero, -std::numeric_limits<double>::infinity(),
                                    share, left);
    ctx.labels += r.labels;
    left -= r.labels;
    if (r.timed_out) ctx.time_limited = true;
    if (!r.complete || left <= 0) {
      ctx.pool.clear();
      return false;
    }
    for (std::size_t m = 1; m < members.size(); ++m) {
      std::vector<Column>& mine = ctx.pool[static_cast<std::size_t>(members[m])];
      mine.reserve(r.columns.size());
      for (const Column& c : r.columns) mine.push_back(for_member(c, members[m]));
    }
    ctx.pool[first] = std::move(r.columns);
  }
  ctx.have_pool = true;
  return true;
}

RootResult root(const Problem& problem, Context& ctx, const Options& options,
                const Deadline& deadline) {
  RootOptions ro{.threads = options.threads};
  ro.label_budget = std::max(1LL, labels_left(ctx, options, ro.label_budget));
  if (options.max_labels > 0) ro.max_labels = std::max(1LL, options.max_labels - ctx.labels);
  if (options.max_cg_rounds > 0) ro.max_rounds = options.max_cg_rounds;
  ro.max_columns = options.max_columns;
  ro.critical = &ctx.critical;
  ro.share_identical_agents = options.share_identical_agents;
  ro.separate_cuts = options.cuts == Cuts::subset_row;
  ro.cut_target = ctx.incumbent.objective;
  RootResult r = solve_root(problem, ctx.graphs, ctx.incumbent_columns,
                            ctx.have_pool ? &ctx.pool : nullptr, deadline, ro);
  ctx.labels += r.labels;
  if (r.lp_status != 0 && !std::isfinite(r.bound)) {
    throw InternalError("column generation: Clp stopped the first restricted master LP with "
                        "status " + std::to_string(r.lp_status) +
                        " (not optimal): no bound can be claimed");
  }
  if (r.work_limited || (options.max_labels > 0 && ctx.labels >= options.max_labels)) {
    ctx.work_limited = true;
  }
  if (r.timed_out) ctx.time_limited = true;
  return r;
}

void improve(const Problem& problem, Context& ctx, const Options& options,
             const std::vector<Column>& columns, double seconds, const std::string& method) {
  std::vector<Column> all = ctx.incumbent_columns;
  std::vector<int> start(all.size());
  for (std::size_t k = 0; k < all.size(); ++k) start[k] = static_cast<int>(k);
  all.insert(all.end(), columns.begin(), columns.end());
  const MipResult mip = solve_master_mip(problem.num_tasks(), problem.num_agents(), all,
                                         {.seconds = seconds, .max_nodes = options.max_nodes,
                                          .start = start});
  ctx.last_mip = mip;
  ctx.last_mip_valid = true;
  ctx.mip_nodes += mip.nodes;
  if (mip.node_limited) ctx.work_limited = true;
  if (mip.time_limited) ctx.mip_time_limited = true;
  // Any verified improvement is kept: the MIP's bound is certified against
  // its own objective (tolerance.hpp), so the incumbent must not lag behind it.
  if (mip.objective > ctx.incumbent.objective) {
    std::vector<Column> chosen;
    for (const int k : mip.chosen) chosen.push_back(all[static_cast<std::size_t>(k)]);
    Solution s = to_solution(problem, chosen, method);
    if (s.objective > ctx.incumbent.objective) {
      ctx.incumbent = std::move(s);
      ctx.incumbent_columns = to_columns(problem, ctx.graphs, ctx.incumbent);
    }
  }
}

void record_limits(Solution& out, const Options& options, const Context& ctx) {
  out.stats.extra["work_limited"] = ctx.work_limited ? 1.0 : 0.0;
  out.stats.extra["incumbent_paths_dropped"] = ctx.incumbent_paths_dropped;
  out.stats.extra["start_objective"] = ctx.start_objective;
  if (ctx.ils_objective) {
    out.stats.extra["ils_objective"] = *ctx.ils_objective;
    out.stats.extra["ils_time_limited"] = ctx.ils_time_limited ? 1.0 : 0.0;
  }
  out.stats.extra["time_limited"] = ctx.time_limited || ctx.mip_time_limited ? 1.0 : 0.0;
  out.options["time_limit_s"] = std::to_string(options.time_limit_s);
  out.options["threads"] = std::to_string(options.threads);
  if (options.max_labels > 0) out.options["max_labels"] = std::to_string(options.max_labels);
  if (options.max_nodes > 0) out.options["max_nodes"] = std::to_string(options.max_nodes);
  if (options.max_columns > 0) out.options["max_columns"] = std::to_string(options.max_columns);
  if (options.max_cg_rounds > 0) out.options["max_cg_rounds"] = std::to_string(options.max_cg_rounds);
  if (options.max_bp_nodes > 0) out.options["max_bp_nodes"] = std::to_string(options.max_bp_nodes);
  if (options.branching) out.options["branching"] = "true";
  if (!options.share_identical_agents) out.options["separate_agents"] = "true";
  if (options.cuts == Cuts::subset_row) out.options["cuts"] = "subset-row";
  out.options["start"] = ctx.ils_objective ? "ils" : "sga";  // what ran (lp-bound: always SGA)
}

}  // namespace detail

Solution solve(const Problem& problem, const Options& options) {
  require_exact_moving(problem, "exact");
  require_exact_scores(problem, "exact");
  detail::check(options);
  const Deadline deadline = detail::make_deadline(options);
  detail::Context ctx = detail::start(problem, options, options.start);

  if (!options.branching) detail::enumerate_pool(ctx, options, deadline);
  detail::throw_if_stopped(deadline, "exact");
  const double t_pool = deadline.elapsed();
  const RootResult root = detail::root(problem, ctx, options, deadline.share(0.5));
  detail::throw_if_stopped(deadline, "exact");
  const double t_root = deadline.elapsed();
  require_consistent(root.bound, ctx.incumbent.objective, "exact: the Lagrangian bound");
  if (deadline.remaining() > kMinMipSeconds) {
    std::vector<Column> first = root.columns;
    detail::keep_best(first, root.pi, detail::column_cap(options, first.size()), root.cut_duals);
    detail::improve(problem, ctx, options, first, deadline.share(0.2).remaining(), "exact");
  } else {
    ctx.time_limited = true;
  }
  detail::throw_if_stopped(deadline, "exact");
  const double t_mip = deadline.elapsed();

  // `bound`: the best proved upper bound on the optimum so far.
  double bound = root.bound;
  double t_gap = t_mip;
  long long gap_columns = 0;
  const double z = ctx.incumbent.objective;
  if (!proves_optimal(bound, z) && deadline.expired()) ctx.time_limited = true;
  detail::BranchAndPriceResult bp;
  bool ran_bp = false;
  double t_bp = t_mip;
  if (!proves_optimal(bound, z) && !deadline.expired() && options.branching) {
    t_gap = t_bp = deadline.elapsed();
    bp = detail::branch_and_price(problem, ctx, options, root, deadline);
    ran_bp = true;
  } else if (!proves_optimal(bound, z) && !deadline.expired()) {
    // Columns that can still appear in a solution better than z: agent i's
    // with adjusted score >= thr_i. Identical agents (agent_classes.hpp)
    // have the same columns: one enumeration per class at its smallest
    // thr_i, filtered for the other members.
    std::vector<Column> candidates;
    bool complete = true;
    const Deadline share = deadline.share(0.6);
    const auto threshold = [&](AgentIndex i) {
      return z - (root.bound - root.term[static_cast<std::size_t>(i)]) - objective_tolerance(root.bound);
    };
    // The reduced cost of the bound's duals, cuts included: with cuts, the
    // enumeration below runs on pi alone (a cut penalty depends on the task
    // set only, so it yields a superset) and this filters it.
    const auto adjusted = [&](const Column& c) {
      double a = c.optimistic;
      for (const TaskIndex j : c.order) a -= root.pi[static_cast<std::size_t>(j)];
      if (!root.cut_duals.empty()) a -= cut_penalty(root.cut_duals, c.order);
      return a;
    };
    for (const std::vector<AgentIndex>& members : agent_classes(ctx.graphs, options.share_identical_agents)) {
      if (!complete) break;
      if (ctx.have_pool) {
        for (const AgentIndex i : members) {
          const double thr = threshold(i);
          for (const Column& c : ctx.pool[static_cast<std::size_t>(i)]) {
            if (adjusted(c) >= thr) candidates.push_back(c);
          }
        }
        continue;
      }
      const long long budget = detail::labels_left(ctx, options, options.gap_enumeration_budget);
      if (budget <= 0) {
        complete = false;
        ctx.work_limited = true;
        break;
      }
      double lowest = std::numeric_limits<double>::infinity();
      for (const AgentIndex i : members) lowest = std::min(lowest, threshold(i));
      EnumerationResult r =
          enumerate(ctx.graphs[static_cast<std::size_t>(members.front())], root.pi, lowest, share, budget);
      ctx.labels += r.labels;
      complete = r.complete;
      if (r.timed_out) ctx.time_limited = true;
      if (!r.complete && r.labels >= budget && budget < options.gap_enumeration_budget) {
        ctx.work_limited = true;  // stopped by max_labels, not by its own budget
      }
      for (const AgentIndex i : members) {
        const double thr = threshold(i);
        for (const Column& c : r.columns) {
          if ((thr == lowest && root.cut_duals.empty()) || adjusted(c) >= thr) candidates.push_back(for_member(c, i));
        }
      }
    }
    const std::size_t cap = detail::column_cap(options, std::numeric_limits<std::size_t>::max());
    if (complete && candidates.size() > cap) {
      complete = false;  // the master would be too large: no proof from it
      ctx.work_limited = true;
    }
    if (!complete) {
      // Still useful for a better incumbent: the most promising columns and
      // what the root generated.
      detail::keep_best(candidates, root.pi, std::min(kIncompleteMipColumns, cap), root.cut_duals);
      candidates.insert(candidates.end(), root.columns.begin(), root.columns.end());
      detail::keep_best(candidates, root.pi, cap, root.cut_duals);
    }
    gap_columns = static_cast<long long>(candidates.size());
    t_gap = deadline.elapsed();
    if (deadline.remaining() > kMinMipSeconds) {
      // Incomplete: a share of the time for a better incumbent, the rest for
      // branch-and-price (docs/exact.md "Branch-and-price").
      detail::improve(problem, ctx, options, candidates,
                      complete ? deadline.remaining() : deadline.share(kIncompleteMipShare).remaining(), "exact");
      // Every solution better than z uses candidate columns only when the
      // enumeration was complete: then the MIP's proved bound bounds the
      // optimum (the MIP holds z's columns, so its bound is >= z).
      if (complete) {
        require_consistent(ctx.last_mip.bound, ctx.incumbent.objective,
                           "exact: CBC's bound over the complete gap columns");
        bound = std::min(bound, ctx.last_mip.bound);
      }
    } else {
      ctx.time_limited = true;
    }
    if (!complete && !deadline.expired()) {
      t_bp = deadline.elapsed();
      bp = detail::branch_and_price(problem, ctx, options, root, deadline);
      ran_bp = true;
    }
  }
  if (ran_bp) {
    // Closed: every node pruned against the incumbent or solved to it.
    bound = std::min(bound, bp.closed ? ctx.incumbent.objective : bp.bound);
  }

  detail::throw_if_stopped(deadline, "exact");
  Solution out = ctx.incumbent;
  out.method = "exact";
  require_consistent(bound, out.objective, "exact: the proved bound");
  if (proves_optimal(bound, out.objective)) {
    out.status = Status::optimal;
    out.bound = out.objective;  // certified within objective_tolerance (tolerance.hpp)
  } else {
    out.status = Status::feasible;
    out.bound = bound;
  }
  out.stats.runtime_s = deadline.elapsed();
  out.stats.extra["time_enumeration_s"] = t_pool;
  out.stats.extra["time_root_s"] = t_root - t_pool;
  out.stats.extra["time_first_mip_s"] = t_mip - t_root;
  out.stats.extra["time_gap_enumeration_s"] = t_gap - t_mip;
  out.stats.extra["time_final_mip_s"] = (ran_bp ? t_bp : deadline.elapsed()) - t_gap;
  if (ran_bp) {
    out.stats.extra["time_bp_s"] = deadline.elapsed() - t_bp;
    out.stats.extra["time_bp_nodes_s"] = bp.time_nodes_s;
    out.stats.extra["time_bp_heuristic_s"] = bp.time_heuristic_s;
    out.stats.extra["bp_nodes"] = static_cast<double>(bp.nodes);
    out.stats.extra["bp_open_nodes"] = static_cast<double>(bp.open_nodes);
    out.stats.extra["bp_stuck_nodes"] = static_cast<double>(bp.stuck_nodes);
    out.stats.extra["bp_depth_max"] = bp.depth_max;
    out.stats.extra["bp_task_visit_branches"] = static_cast<double>(bp.task_visit_branches);
    out.stats.extra["bp_agent_task_branches"] = static_cast<double>(bp.agent_task_branches);
    out.stats.extra["bp_heuristic_mips"] = static_cast<double>(bp.heuristic_mips);
  }
  out.stats.extra["lp_bound"] = root.bound;
  if (options.cuts != Cuts::none) {
    out.stats.extra["cuts_added"] = root.cuts_added;
    out.stats.extra["cut_rounds"] = root.cut_rounds;
    // The root bound before the first cuts (= lp_bound when none were found).
    out.stats.extra["lp_bound_before_cuts"] =
        std::isfinite(root.bound_before_cuts) ? root.bound_before_cuts : root.bound;
  }
  out.stats.extra["cg_rounds"] = root.rounds;
  out.stats.extra["cg_pricing_passes"] = static_cast<double>(root.passes);
  out.stats.extra["root_columns"] = static_cast<double>(root.columns.size());
  out.stats.extra["gap_columns"] = static_cast<double>(gap_columns);
  out.stats.extra["labels"] = static_cast<double>(ctx.labels);
  out.stats.extra["mip_nodes"] = static_cast<double>(ctx.mip_nodes);
  out.stats.extra["full_enumeration"] = ctx.have_pool ? 1.0 : 0.0;
  detail::record_limits(out, options, ctx);
  return out;
}

}  // namespace teamtask::exact
