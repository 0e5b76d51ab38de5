#pragma once
// Moving variants of benchmark instances (docs/spec.md §4): about `fraction`
// of the tasks get a horizontal velocity of 10%..90% of the slowest agent's
// speed (so every agent may serve them), from a seeded stream of its own;
// the rest of the instance is unchanged.

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "model/problem.hpp"

namespace teamtask::bench {

inline Problem with_moving(const Problem& p, double fraction, unsigned seed = 1) {
  if (fraction <= 0.0) return p;
  Problem::Data d = p.data();
  double slowest = std::numeric_limits<double>::infinity();
  for (const Agent& a : d.agents) slowest = std::min(slowest, a.velocity);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (Task& t : d.tasks) {
    if (!(unit(rng) < fraction)) continue;
    const double speed = (0.1 + 0.8 * unit(rng)) * slowest;
    const double heading = 6.283185307179586 * unit(rng);
    t.vel = Point{speed * std::cos(heading), speed * std::sin(heading), 0.0};
  }
  return Problem(std::move(d));
}

}  // namespace teamtask::bench
