// The objective of docs/spec.md §2, written from docs/spec.md alone (no shared code with
// scoring/): S_i = sum of the rewards c_j(t_j) (reward.cpp; by default
// value_j * exp(-discount_j * (t_j - start_j))) minus the fuel cost;
// objective = sum over agents of S_i.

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
  for (std::size_t k = 0; k < record.path.size(); ++k) {
    const Task& task = problem.task(problem.task_index(record.path[k]));
    reward += detail::reward(task, record.times[k]);
    switch (problem.fuel_model()) {
      case FuelModel::constant:
        flown += problem.distance(agent.start, task.pos);  // whatever the order
        break;
      case FuelModel::path:
        flown += problem.distance(at, task.pos);
        break;
    }
    at = task.pos;
  }
  if (problem.fuel_model() == FuelModel::path && agent.return_by && !record.path.empty()) {
    flown += problem.distance(at, agent.home());
  }
  return reward - agent.fuel * flown;
}

}  // namespace detail

double recompute_objective(const Problem& problem, const SolutionRecord& solution) {
  require_static_targets(problem, "verify");  // names the first moving task's path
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
