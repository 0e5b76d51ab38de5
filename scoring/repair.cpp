#include "scoring/repair.hpp"

#include "model/motion.hpp"
#include "scoring/path_score.hpp"
#include "timing/retime.hpp"

namespace teamtask::scoring {

bool times_feasible(const Problem& problem, AgentIndex i, const AgentPlan& plan) {
  const Agent& a = problem.agent(i);
  double ready = a.avail;
  Point at = a.start;
  for (std::size_t k = 0; k < plan.path.size(); ++k) {
    const TaskIndex j = plan.path[k];
    const Task& t = problem.task(j);
    const double time = plan.times[k];
    // Static: ready + d(at, j) / v; moving: the intercept (docs/spec.md §4).
    if (time + kTimeTolerance < arrival_time(problem, i, at, ready, j)) return false;
    if (time < t.start - kTimeTolerance || time > t.end + kTimeTolerance) return false;
    ready = time + t.duration;
    at = departure_point(problem, j, time);
  }
  return !a.return_by || plan.path.empty() ||
         ready + travel_time(problem, i, at, a.home()) <= *a.return_by + kTimeTolerance;
}

AgentPlan repair_plan(const Problem& problem, AgentIndex i, AgentPlan plan) {
  if (times_feasible(problem, i, plan)) return plan;
  while (!plan.path.empty()) {
    if (auto times = earliest_times(problem, i, plan.path)) {
      plan.times = std::move(*times);
      // Rewards that may rise: the order's best times, not its earliest
      // (timing/retime.hpp; the same times when rewards never increase).
      if (!problem.rewards_non_increasing()) {
        if (auto best = timing::retime_path(problem, i, plan.path, timing::RetimeMethod::automatic, plan.times)) {
          plan.times = std::move(best->times);
        }
      }
      return plan;
    }
    plan.path.pop_back();
  }
  plan.times.clear();
  return plan;
}

int resolve_conflicts(const Problem& problem, std::vector<AgentPlan>& plans,
                      const std::function<double(AgentIndex, TaskIndex)>& bid, int* repairs) {
  std::vector<AgentIndex> keeper(problem.num_tasks(), kNone);
  for (AgentIndex i = 0; i < static_cast<AgentIndex>(plans.size()); ++i) {
    for (const TaskIndex j : plans[i].path) {
      const AgentIndex k = keeper[j];
      if (k == kNone || bid(i, j) > bid(k, j)) keeper[j] = i;  // ties stay with the lower index
    }
  }
  int dropped = 0;
  for (AgentIndex i = 0; i < static_cast<AgentIndex>(plans.size()); ++i) {
    AgentPlan kept;
    for (std::size_t k = 0; k < plans[i].path.size(); ++k) {
      if (keeper[plans[i].path[k]] == i) {
        kept.path.push_back(plans[i].path[k]);
        kept.times.push_back(plans[i].times[k]);
      } else {
        ++dropped;
      }
    }
    if (kept.path.size() == plans[i].path.size()) continue;
    plans[i] = repair_plan(problem, i, kept);
    if (repairs != nullptr && plans[i] != kept) ++*repairs;
  }
  return dropped;
}

}  // namespace teamtask::scoring
