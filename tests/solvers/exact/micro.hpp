#pragma once
// Seeded micro-instances (1-2 agents, 2-5 tasks) built to sit on the
// tolerance edges of docs/scoring.md: points on a line, windows of width 0 at
// the arrival time along reference routes (several per agent: alternatives
// that exclude each other), shifted by 0, +-0.5e-6, +-1e-6, +-(1e-6 +- 1e-9),
// +-2e-6 s; distances floored or rounded to k decimals (which break the
// triangle inequality; k = 6 puts the break at the 1e-6 s tolerance); values
// whose route sums tie to 1e-5 (1.0 against 0.6 + 0.400005); zero durations;
// return deadlines at a reference route's return time (same shifts).

#include <cstdint>

#include "model/problem.hpp"

namespace teamtask::testing {

struct MicroOptions {
  bool discounted = false;  ///< draw discounts > 0 (else every reward is its value)
};

/// A micro-instance from `seed` (deterministic); its name says what was drawn.
Problem micro_problem(std::uint64_t seed, const MicroOptions& options);

}  // namespace teamtask::testing
