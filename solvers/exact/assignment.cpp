#include "solvers/exact/assignment.hpp"

#include <optional>

#include "model/error.hpp"
#include "model/motion.hpp"
#include "scoring/path_score.hpp"
#include "solvers/exact/agent_graph.hpp"
#include "solvers/exact/deadline.hpp"
#include "solvers/exact/exact.hpp"
#include "solvers/exact/master.hpp"
#include "solvers/exact/phases.hpp"
#include "solvers/exact/solution_build.hpp"
#include "timing/best_time.hpp"
#include "timing/retime.hpp"

namespace teamtask::exact {
namespace detail {

namespace {

/// The best start time of moving task j (rising reward, constant fuel) as
/// agent i's only task: the closed form on [lo, hi], lo = max(start, the
/// intercept from the agent's start at avail), hi = min(end, the latest
/// departure for home by return_by - duration). Every time in between is
/// feasible: the way home from p_j(f) at f arrives later for a later f
/// (FIFO), and the constant model's fuel does not depend on the time
/// (docs/exact.md "Moving targets"). nullopt when infeasible.
std::optional<std::vector<double>> best_moving_time(const Problem& problem, AgentIndex i, TaskIndex j) {
  const Agent& a = problem.agent(i);
  const Task& t = problem.task(j);
  const double lo = std::max(t.start, arrival_time(problem, i, a.start, a.avail, j));
  if (lo > t.end + kTimeTolerance) return std::nullopt;
  double hi = t.end;
  if (a.return_by) {
    const double latest = latest_departure(problem, i, j, a.home(), *a.return_by) - t.duration;
    if (lo > latest + kTimeTolerance) return std::nullopt;
    hi = std::min(hi, latest);
  }
  hi = std::max(lo, hi);
  return std::vector<double>{timing::best_time(t, lo, hi, timing::TimingSolver::closed_form).time};
}

}  // namespace

std::vector<Column> single_task_columns(const Problem& problem) {
  std::vector<Column> columns;
  for (AgentIndex i = 0; i < problem.num_agents(); ++i) {
    for (TaskIndex j = 0; j < problem.num_tasks(); ++j) {
      if (!problem.compatible(i, j)) continue;
      const TaskIndex path[] = {j};
      std::optional<std::vector<double>> times;
      if (problem.reward_non_increasing(j)) {
        times = scoring::earliest_times(problem, i, path);
      } else if (problem.moves(j)) {
        times = best_moving_time(problem, i, j);
      } else if (const auto chain = timing::make_chain(problem, i, path)) {
        // The best time in [earliest arrival, min(end, latest return)]:
        // exact by the closed form (require_assignment checked it exists).
        const timing::TimedReward best = timing::best_time(problem.task(j), chain->lower[0], chain->upper[0],
                                                           timing::TimingSolver::closed_form);
        times = std::vector<double>{best.time};
      }
      if (!times) continue;
      const double score = scoring::evaluate_path(problem, i, path, *times).score();
      if (score <= 0.0) continue;
      columns.push_back({.agent = i, .order = {j}, .times = *times, .score = score, .optimistic = score});
    }
  }
  return columns;
}

void require_assignment(const Problem& problem, const std::string& method) {
  require_moving_fuel(problem, method);
  if (problem.max_bundle() != 1) {
    throw UnsupportedError("max_bundle", "method '" + method + "' solves only max_bundle = 1 (one task per agent); " +
                           "this instance has max_bundle = " + std::to_string(problem.max_bundle()) +
                           ": use --method exact");
  }
  for (TaskIndex j = 0; j < problem.num_tasks(); ++j) {
    const Task& t = problem.task(j);
    bool used = false;
    for (AgentIndex i = 0; i < problem.num_agents() && !used; ++i) used = problem.compatible(i, j);
    if (used && !timing::has_closed_form(t)) {
      throw UnsupportedError(problem.task_path(j) + ".score", "method '" + method + "' does not support task " + std::to_string(t.id) + "'s " +
                             describe_score(t) + " score: its best start time has no exact closed form; " +
                             "accepted: rewards non-increasing in their windows (any kind), piecewise-linear " +
                             "rewards (linear, piecewise, triangular revisit) and gaussian revisit with one " +
                             "peak; use sga, cbba or cnp for this instance");
    }
  }
}

}  // namespace detail

Solution assignment_cbc(const Problem& problem, const Options& options) {
  detail::require_assignment(problem, "assignment");
  detail::check(options);
  const Deadline deadline = detail::make_deadline(options);
  const std::vector<Column> columns = detail::single_task_columns(problem);
  const MipResult mip = solve_master_mip(problem.num_tasks(), problem.num_agents(), columns,
                                         {.seconds = deadline.remaining()});
  std::vector<Column> chosen;
  for (const int k : mip.chosen) chosen.push_back(columns[static_cast<std::size_t>(k)]);
  Solution s = detail::to_solution(problem, chosen, "assignment");
  s.status = mip.optimal ? Status::optimal : Status::feasible;
  s.bound = mip.optimal ? s.objective : std::max(mip.bound, s.objective);
  s.stats.runtime_s = deadline.elapsed();
  s.stats.extra["columns"] = static_cast<double>(columns.size());
  s.options["solver"] = "cbc";
  return s;
}

Solution assignment(const Problem& problem, const Options& options) {
  if (have_flow_assignment()) {
    detail::require_assignment(problem, "assignment");
    detail::check(options);
    return assignment_flow(problem);
  }
  return assignment_cbc(problem, options);
}

#ifndef TEAMTASK_HAVE_LEMON
bool have_flow_assignment() { return false; }
Solution assignment_flow(const Problem&) {
  throw UnsupportedError("assignment by min-cost flow needs LEMON, which was not found at build time");
}
#endif

}  // namespace teamtask::exact
