#pragma once
// Small random problems for scoring-engine property tests (std::mt19937 is
// fully specified by the standard, so these are the same everywhere).

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "model/problem.hpp"

namespace teamtask::testing {

inline Problem::Data random_data(unsigned seed, int agents, int tasks, int max_bundle,
                                 FuelModel fuel, bool returns, DistanceRule rule = {}) {
  std::mt19937 rng(seed);
  auto u = [&](double a, double b) {
    return a + (b - a) * static_cast<double>(rng() % 1000000) / 1e6;
  };
  Problem::Data d{.name = "random", .max_bundle = max_bundle, .fuel_model = fuel};
  for (int i = 0; i < agents; ++i) {
    Agent a{.id = i, .type = "uav", .avail = u(0, 50), .start = {u(0, 1000), u(0, 1000), 0},
            .velocity = u(5, 20), .fuel = u(0, 0.05)};
    if (returns) a.return_by = u(400, 900);
    d.agents.push_back(a);
  }
  for (int j = 0; j < tasks; ++j) {
    const double start = u(0, 400);
    d.tasks.push_back(Task{.id = j, .type = "t", .value = u(10, 100), .start = start,
                           .end = start + u(0, 300), .duration = u(0, 30),
                           .pos = {u(0, 1000), u(0, 1000), u(0, 50)}, .discount = u(0, 0.01)});
  }
  d.distance = rule;
  return d;
}

inline Problem random_problem(unsigned seed, int agents, int tasks, int max_bundle,
                              FuelModel fuel, bool returns, DistanceRule rule = {}) {
  return Problem(random_data(seed, agents, tasks, max_bundle, fuel, returns, rule));
}

/// random_problem with a velocity on about `fraction` of the tasks, drawn
/// from a stream of its own (the rest of the instance is random_problem's):
/// speeds in [0.5, 8) m/s in 3-D (agents fly 5..20 m/s, so a few pairs are
/// too slow to serve, docs/spec.md §4). `zero`: the chosen tasks get the
/// velocity (0, 0, 0) instead (static in every respect).
inline Problem random_moving_problem(unsigned seed, int agents, int tasks, int max_bundle,
                                     FuelModel fuel, bool returns, double fraction, bool zero = false) {
  Problem::Data d = random_data(seed, agents, tasks, max_bundle, fuel, returns);
  std::mt19937 rng(seed * 2654435761u + 977u);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (Task& t : d.tasks) {
    if (!(unit(rng) < fraction)) continue;
    const double speed = 0.5 + 7.5 * unit(rng);
    const double heading = 6.283185307179586 * unit(rng);
    const double climb = 0.2 * (unit(rng) - 0.5);
    t.vel = zero ? Point{0, 0, 0}
                 : Point{speed * std::cos(heading), speed * std::sin(heading), speed * climb};
  }
  return Problem(std::move(d));
}

}  // namespace teamtask::testing

namespace teamtask::testing {

/// `p` with a velocity on about `fraction` of its tasks (an own stream from
/// `seed`; everything else unchanged): speed 10%..90% of the slowest agent's,
/// so every agent may serve every moving task (docs/spec.md §4), in a random
/// horizontal direction. `zero`: the chosen tasks get (0, 0, 0) instead.
inline Problem moving_variant(const Problem& p, unsigned seed, double fraction, bool zero = false) {
  Problem::Data d = p.data();
  double slowest = std::numeric_limits<double>::infinity();
  for (const Agent& a : d.agents) slowest = std::min(slowest, a.velocity);
  std::mt19937 rng(seed * 2246822519u + 3266489917u);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (Task& t : d.tasks) {
    if (!(unit(rng) < fraction)) continue;
    const double speed = (0.1 + 0.8 * unit(rng)) * slowest;
    const double heading = 6.283185307179586 * unit(rng);
    t.vel = zero ? Point{0, 0, 0} : Point{speed * std::cos(heading), speed * std::sin(heading), 0};
  }
  return Problem(std::move(d));
}

}  // namespace teamtask::testing
