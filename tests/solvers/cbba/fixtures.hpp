#pragma once
// Hand-made problems for the CBBA unit tests.
//
// line_problem(): agent 0 at the origin (v = 1 m/s, fuel 0) and tasks 0..3 at
// x = 10, 20, 30, 40 m with values 100, 90, 80, 70, no discount, window
// [0, 1000], no duration: agent 0 scores c = value, builds the bundle
// [0, 1, 2, 3] in that order and flies it at t = 10, 20, 30, 40. Agents 1..
// start 5000 m away (every task out of reach) and only serve as winners.

#include <functional>
#include <utility>
#include <vector>

#include "model/problem.hpp"

namespace teamtask::cbba::testing {

/// The problem above with `agents` agents (>= 1), L_t = `max_bundle`, the
/// given network edges by agent id (empty: full network), and `edit`
/// applied to the data before validation.
Problem line_problem(int agents = 2, int max_bundle = 4,
                     std::vector<std::pair<int, int>> edges = {},
                     const std::function<void(Problem::Data&)>& edit = {});

}  // namespace teamtask::cbba::testing
