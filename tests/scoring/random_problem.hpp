#pragma once
// Small random problems for scoring-engine property tests (std::mt19937 is
// fully specified by the standard, so these are the same everywhere).

#include <random>

#include "model/problem.hpp"

namespace teamtask::testing {

inline Problem random_problem(unsigned seed, int agents, int tasks, int max_bundle,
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
  return Problem(std::move(d));
}

}  // namespace teamtask::testing
