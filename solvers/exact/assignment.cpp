#include "solvers/exact/assignment.hpp"

#include "model/error.hpp"
#include "scoring/path_score.hpp"
#include "solvers/exact/deadline.hpp"
#include "solvers/exact/exact.hpp"
#include "solvers/exact/master.hpp"
#include "solvers/exact/phases.hpp"
#include "solvers/exact/solution_build.hpp"

namespace teamtask::exact {
namespace detail {

std::vector<Column> single_task_columns(const Problem& problem) {
  std::vector<Column> columns;
  for (AgentIndex i = 0; i < problem.num_agents(); ++i) {
    for (TaskIndex j = 0; j < problem.num_tasks(); ++j) {
      if (!problem.compatible(i, j)) continue;
      const TaskIndex path[] = {j};
      const auto times = scoring::earliest_times(problem, i, path);
      if (!times) continue;
      const double score = scoring::evaluate_path(problem, i, path, *times).score();
      if (score <= 0.0) continue;
      columns.push_back({.agent = i, .order = {j}, .times = *times, .score = score});
    }
  }
  return columns;
}

void require_assignment(const Problem& problem, const std::string& method) {
  require_static_targets(problem, method);
  if (problem.max_bundle() != 1) {
    throw UnsupportedError("method '" + method + "' solves only max_bundle = 1 (one task per agent); " +
                           "this instance has max_bundle = " + std::to_string(problem.max_bundle()) +
                           ": use --method exact");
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
