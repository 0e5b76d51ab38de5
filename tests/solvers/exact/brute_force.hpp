#pragma once
// Test oracle for tiny instances, written independently of solvers/,
// scoring/ and timing/: every assignment of tasks to agents (or to nobody),
// every order of each agent's tasks, each order scored at its best times by
// oracle::path_score (oracle_timing.hpp: its own earliest times, vertex
// re-timing for piecewise-linear rewards, rewards and fuel).

#include <vector>

#include "model/problem.hpp"

namespace teamtask::testing {

struct BruteForce {
  double objective = 0.0;                   ///< the optimum of docs/spec.md §2
  std::vector<std::vector<TaskIndex>> paths;  ///< an optimal path per agent
};

/// Exhaustive optimum. Practical up to about 8 tasks; throws std::invalid_argument above 10,
/// std::logic_error when an order has no exact re-timing in the oracle (a
/// nonlinear reward that rises, e.g. gaussian revisit with a peak in the window).
BruteForce brute_force(const Problem& problem);

}  // namespace teamtask::testing
