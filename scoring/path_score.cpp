#include "scoring/path_score.hpp"

#include <cassert>
#include <limits>

#include "model/motion.hpp"

namespace teamtask::scoring {

PathValue evaluate_path(const Problem& problem, AgentIndex i, std::span<const TaskIndex> path,
                        std::span<const double> times) {
  assert(path.size() == times.size());
  const Agent& agent = problem.agent(i);
  PathValue value;
  Point at = agent.start;    // where the agent leaves for the next task
  double ready = agent.avail;  // and when (docs/spec.md §4: it leaves at once)
  for (std::size_t k = 0; k < path.size(); ++k) {
    const TaskIndex j = path[k];
    const Task& task = problem.task(j);
    value.reward += reward(task, times[k]);
    if (problem.fuel_model() == FuelModel::constant) {
      value.fuel += agent.fuel * problem.distance(agent.start, task.pos);
    } else if (!problem.moves(j)) {
      value.fuel += agent.fuel * problem.distance(at, task.pos);
    } else {  // leg to the intercept, shadowing, following (docs/spec.md §4)
      value.fuel += agent.fuel * (flown_to(problem, i, at, ready, j, times[k]) + follow_distance(problem, j));
    }
    at = departure_point(problem, j, times[k]);
    ready = times[k] + task.duration;
  }
  if (problem.fuel_model() == FuelModel::path && agent.return_by && !path.empty()) {
    value.fuel += agent.fuel * problem.distance(at, agent.home());
  }
  return value;
}

std::optional<std::vector<double>> earliest_times(const Problem& problem, AgentIndex i,
                                                  std::span<const TaskIndex> path) {
  const Agent& agent = problem.agent(i);
  std::vector<double> times;
  times.reserve(path.size());
  double ready = agent.avail;  // time the agent is free at `at`
  Point at = agent.start;
  for (const TaskIndex j : path) {
    const Task& task = problem.task(j);
    // arrival_time is ready + d(at, j) / v for a static task, the intercept otherwise.
    const double t = std::max(task.start, arrival_time(problem, i, at, ready, j));
    if (t > task.end + kTimeTolerance) return std::nullopt;
    times.push_back(t);
    ready = t + task.duration;
    at = departure_point(problem, j, t);
  }
  if (agent.return_by && !path.empty() &&
      ready + travel_time(problem, i, at, agent.home()) > *agent.return_by + kTimeTolerance) {
    return std::nullopt;
  }
  return times;
}

double objective(const Problem& problem, const std::vector<AgentPlan>& plans) {
  double total = 0.0;
  for (AgentIndex i = 0; i < static_cast<AgentIndex>(plans.size()); ++i) {
    total += evaluate_path(problem, i, plans[i].path, plans[i].times).score();
  }
  return total;
}

}  // namespace teamtask::scoring
