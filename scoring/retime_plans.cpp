#include "scoring/retime_plans.hpp"

#include <algorithm>

#include "scoring/path_score.hpp"
#include "timing/retime.hpp"

namespace teamtask::scoring {

double retime_plans(const Problem& problem, std::vector<AgentPlan>& plans) {
  double gained = 0.0;
  for (AgentIndex i = 0; i < static_cast<AgentIndex>(plans.size()); ++i) {
    AgentPlan& plan = plans[i];
    if (plan.path.empty()) continue;
    const auto best = timing::retime_path(problem, i, plan.path, timing::RetimeMethod::automatic, plan.times);
    if (!best) continue;
    // With the `path` fuel model and a moving target the fuel depends on the
    // times (docs/spec.md §4) and the re-timing maximises the reward only:
    // keep its times only when the full score rises.
    const bool fuel_moves = problem.fuel_model() == FuelModel::path &&
                            std::any_of(plan.path.begin(), plan.path.end(), [&](TaskIndex j) { return problem.moves(j); });
    if (fuel_moves) {
      const double now = evaluate_path(problem, i, plan.path, plan.times).score();
      const double then = evaluate_path(problem, i, plan.path, best->times).score();
      if (then > now) {
        gained += then - now;
        plan.times = best->times;
      }
      continue;
    }
    const double now = evaluate_path(problem, i, plan.path, plan.times).reward;
    if (best->reward > now) {
      gained += best->reward - now;
      plan.times = best->times;
    }
  }
  return gained;
}

}  // namespace teamtask::scoring
