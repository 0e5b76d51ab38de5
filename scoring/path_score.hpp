#pragma once
// The scoring model of docs/spec.md §2, shared by every solver and the CLI: rewards,
// fuel, path scores and earliest feasible times for a fixed order.
// (The checker in verify/ re-derives all of this independently.)

#include <cmath>
#include <optional>
#include <span>
#include <vector>

#include "model/problem.hpp"
#include "model/solution.hpp"

namespace teamtask::scoring {

/// Reward of task j started at time t: value * exp(-discount * (t - start))
/// by default (docs/spec.md §2), the task's score function otherwise (reward_at).
inline double reward(const Task& task, double t) {
  if (task.score.kind != ScoreFunction::Kind::exponential) return reward_at(task, t);
  return task.discount == 0.0 ? task.value
                              : task.value * std::exp(-task.discount * (t - task.start));
}

/// Travel time of agent i over the leg a -> b (distance rule applied).
inline double travel_time(const Problem& problem, AgentIndex i, const Point& a, const Point& b) {
  return problem.distance(a, b) / problem.agent(i).velocity;
}

/// Reward, fuel and score (= reward - fuel) of one agent's path.
struct PathValue {
  double reward = 0.0;
  double fuel = 0.0;
  double score() const { return reward - fuel; }
};

/// Value of `path` executed at `times` by agent i (docs/spec.md §2, moving targets §4);
/// feasibility is not checked.
PathValue evaluate_path(const Problem& problem, AgentIndex i, std::span<const TaskIndex> path,
                        std::span<const double> times);

/// Earliest feasible start times of `path` in this order (docs/spec.md §2: waiting
/// allowed, windows, return deadline, tolerance kTimeTolerance); nullopt when
/// the order is infeasible. For non-increasing rewards these times are optimal.
std::optional<std::vector<double>> earliest_times(const Problem& problem, AgentIndex i,
                                                  std::span<const TaskIndex> path);

/// Objective of a full assignment: sum of the agents' path scores.
double objective(const Problem& problem, const std::vector<AgentPlan>& plans);

}  // namespace teamtask::scoring
