// The objective of docs/spec.md §2, written from docs/spec.md alone (no shared code with
// scoring/): S_i = sum of the rewards c_j(t_j) (reward.cpp; by default
// value_j * exp(-discount_j * (t_j - start_j))) minus the fuel cost;
// objective = sum over agents of S_i.

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "model/error.hpp"
#include "verify/detail.hpp"

namespace teamtask::verify {
namespace detail {

double path_score(const Problem& problem, AgentIndex i, const AgentRecord& record) {
  const Agent& agent = problem.agent(i);
  double reward = 0.0;
  double flown = 0.0;  // metres charged at agent.fuel per metre
  Point at = agent.start;
  double leave = agent.avail;
  for (std::size_t k = 0; k < record.path.size(); ++k) {
    const Task& task = problem.task(problem.task_index(record.path[k]));
    const double t = record.times[k];
    reward += detail::reward(task, t);
    switch (problem.fuel_model()) {
      case FuelModel::constant:
        flown += problem.distance(agent.start, task.pos);  // whatever the order; listed position
        break;
      case FuelModel::path:
        if (!moving(task)) {
          flown += problem.distance(at, task.pos);
        } else {
          // docs/spec.md §4: the leg to the earliest intercept, the shadowing
          // until the start, the following during the duration.
          const double first = meet(agent, at, leave, task);
          const Point p = where(task, first);
          const double dx = p.x - at.x, dy = p.y - at.y, dz = p.z - at.z;
          flown += std::sqrt(dx * dx + dy * dy + dz * dz) + speed(task) * (std::max(0.0, t - first) + task.duration);
        }
        break;
    }
    leave = t + task.duration;
    at = where(task, leave);
  }
  if (problem.fuel_model() == FuelModel::path && agent.return_by && !record.path.empty()) {
    flown += problem.distance(at, agent.home());
  }
  return reward - agent.fuel * flown;
}

}  // namespace detail

double recompute_objective(const Problem& problem, const SolutionRecord& solution) {
  double total = 0.0;
  for (const AgentRecord& a : solution.agents) {
    const AgentIndex i = problem.agent_index(a.id);
    if (i == kNone) {
      throw std::invalid_argument("recompute_objective: agent " + std::to_string(a.id) +
                                  " is not in the instance");
    }
    if (a.path.size() != a.times.size()) {
      throw std::invalid_argument("recompute_objective: agent " + std::to_string(a.id) +
                                  " has " + std::to_string(a.path.size()) + " tasks but " +
                                  std::to_string(a.times.size()) + " times");
    }
    for (const int id : a.path) {
      if (problem.task_index(id) == kNone) {
        throw std::invalid_argument("recompute_objective: task " + std::to_string(id) +
                                    " in the path of agent " + std::to_string(a.id) +
                                    " is not in the instance");
      }
    }
    total += detail::path_score(problem, i, a);
  }
  return total;
}

}  // namespace teamtask::verify
