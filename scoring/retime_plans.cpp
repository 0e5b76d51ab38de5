#include "scoring/retime_plans.hpp"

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
    const double now = evaluate_path(problem, i, plan.path, plan.times).reward;
    if (best->reward > now) {
      gained += best->reward - now;
      plan.times = best->times;
    }
  }
  return gained;
}

}  // namespace teamtask::scoring
