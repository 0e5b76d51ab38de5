#pragma once
// Random tiny instances for the oracle tests: hand-built Problem::Data with
// every feature of docs/spec.md §2 (windows, durations, discounts, both fuel models,
// types, return deadlines with a separate end depot, distance rounding).

#include <cstdint>
#include <string>

#include "instances/generate.hpp"
#include "model/problem.hpp"
#include "model/solution.hpp"

namespace teamtask::testing {

struct TinyOptions {
  int max_agents = 3;
  int max_tasks = 7;
  int max_bundle = 0;  ///< 0: random in 1..4
  FuelModel fuel = FuelModel::constant;
};

/// A random instance from `seed` (deterministic).
Problem tiny_problem(std::uint64_t seed, const TinyOptions& options);

/// m copies of tiny_problem(seed)'s first agent (ids 10, 13, 16, ...),
/// rewards without discount (so that the compact MILP applies): a team of
/// identical agents (docs/exact.md "Identical agents").
Problem::Data identical_team(std::uint64_t seed, int m, int max_tasks,
                             FuelModel fuel = FuelModel::constant);

/// A family instance (instances::generate) of the given size.
Problem family_problem(instances::Family family, int agents, int tasks, std::uint64_t seed,
                       FuelModel fuel, int max_bundle = 0);

/// Score functions for the tasks of an instance.
enum class ScoreMix {
  linear_rising,       ///< linear, negative slope: the reward grows over the window
  linear_falling,      ///< linear, positive slope (non-increasing, may reach 0)
  triangular_one,      ///< triangular revisit, one peak near the window
  triangular_two,      ///< triangular revisit, two peaks
  piecewise,           ///< piecewise through 4 random points (not concave in general)
  mixed,               ///< each task one of the above or exponential with discount 0
  non_increasing,      ///< each task a non-increasing kind (linear, exponential, piecewise, revisit)
  gaussian,            ///< gaussian revisit with two peaks (not accepted by exact)
};
const char* to_string(ScoreMix mix);

/// `problem` with every task's score drawn from `mix` (deterministic in seed).
Problem with_scores(const Problem& problem, ScoreMix mix, std::uint64_t seed);

/// verify::check on the solution's record: empty when it holds, else the violation.
std::string violation(const Problem& problem, const Solution& solution);

}  // namespace teamtask::testing
