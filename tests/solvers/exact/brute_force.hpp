#pragma once
// Test oracle for tiny instances, written independently of solvers/exact and
// scoring/: every assignment of tasks to agents (or to nobody), every order of
// each agent's tasks; per order, feasibility and fuel computed here, the best
// start times by timing::retime_path (automatic: earliest times when every
// reward is non-increasing, else the exact dynamic programme), which must be
// proved optimal and feasible (checked here), rewards by reward_at.

#include <vector>

#include "model/problem.hpp"

namespace teamtask::testing {

struct BruteForce {
  double objective = 0.0;                   ///< the optimum of SPEC 2
  std::vector<std::vector<TaskIndex>> paths;  ///< an optimal path per agent
};

/// Exhaustive optimum. Practical up to about 8 tasks; throws std::invalid_argument above 10,
/// std::logic_error when a path cannot be re-timed provably (e.g. gaussian revisit).
BruteForce brute_force(const Problem& problem);

}  // namespace teamtask::testing
