#pragma once
// A column of the set-packing master: one agent's task set in its best order,
// with the optimal start times of that order and its exact path score.
//
// Two scores (docs/exact.md, "Score kinds"): `score` is the true path score
// (master MIP, incumbents, solutions); `optimistic` >= score is the score
// under the labeling's rewards (the LP master, pricing, Lagrangian bounds and
// reduced-cost thresholds). They are equal when every task the agent may
// perform has a non-increasing reward.

#include <vector>

#include "model/problem.hpp"

namespace teamtask::exact {

struct Column {
  AgentIndex agent = kNone;
  std::vector<TaskIndex> order;  ///< best execution order of the set
  std::vector<double> times;     ///< start times of `order`: earliest, or re-timed (dp)
  double score = 0.0;            ///< path score S_i of `order` at `times` (docs/spec.md §2)
  double optimistic = 0.0;       ///< >= score: the labeling's (envelope) score of the set
};

}  // namespace teamtask::exact
