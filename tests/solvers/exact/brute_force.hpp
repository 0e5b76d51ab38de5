#pragma once
// Test oracle for tiny instances, written independently of solvers/exact and
// scoring/: every assignment of tasks to agents (or to nobody), every order of
// each agent's tasks, earliest start times per order (SPEC 2).

#include <vector>

#include "model/problem.hpp"

namespace teamtask::testing {

struct BruteForce {
  double objective = 0.0;                   ///< the optimum of SPEC 2
  std::vector<std::vector<TaskIndex>> paths;  ///< an optimal path per agent
};

/// Exhaustive optimum. Practical up to about 8 tasks; throws std::invalid_argument above 10.
BruteForce brute_force(const Problem& problem);

}  // namespace teamtask::testing
