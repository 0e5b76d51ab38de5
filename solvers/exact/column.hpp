#pragma once
// A column of the set-packing master: one agent's task set in its best order,
// with the earliest start times of that order and its exact path score.

#include <vector>

#include "model/problem.hpp"

namespace teamtask::exact {

struct Column {
  AgentIndex agent = kNone;
  std::vector<TaskIndex> order;  ///< best execution order of the set
  std::vector<double> times;     ///< earliest start times of `order`
  double score = 0.0;            ///< path score S_i of `order` (SPEC 2)
};

/// Tolerance of the solver's objective comparisons (absolute, scaled by max(1, |z|)).
inline constexpr double kObjectiveTolerance = 1e-6;

}  // namespace teamtask::exact
