#include "solvers/exact/solution_build.hpp"

#include <algorithm>
#include <cmath>

#include "scoring/path_score.hpp"

namespace teamtask::exact::detail {

Solution to_solution(const Problem& problem, const std::vector<Column>& chosen,
                     const std::string& method) {
  Solution s{.instance = problem.name(), .method = method};
  s.plans.resize(static_cast<std::size_t>(problem.num_agents()));
  for (const Column& c : chosen) {
    AgentPlan& plan = s.plans[static_cast<std::size_t>(c.agent)];
    plan.path = c.order;
    auto times = scoring::earliest_times(problem, c.agent, c.order);
    plan.times = times ? *times : c.times;
  }
  s.objective = scoring::objective(problem, s.plans);
  return s;
}

std::vector<Column> to_columns(const Problem& problem, const Solution& solution) {
  std::vector<Column> out;
  for (AgentIndex i = 0; i < static_cast<AgentIndex>(solution.plans.size()); ++i) {
    const AgentPlan& p = solution.plans[static_cast<std::size_t>(i)];
    if (p.path.empty()) continue;
    out.push_back({.agent = i,
                   .order = p.path,
                   .times = p.times,
                   .score = scoring::evaluate_path(problem, i, p.path, p.times).score()});
  }
  return out;
}

double tolerance(double z) { return std::max(1.0, std::abs(z)) * kObjectiveTolerance; }

}  // namespace teamtask::exact::detail
