#pragma once
// Random tiny instances for the oracle tests: hand-built Problem::Data with
// every feature of SPEC 2 (windows, durations, discounts, both fuel models,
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

/// A family instance (instances::generate) of the given size.
Problem family_problem(instances::Family family, int agents, int tasks, std::uint64_t seed,
                       FuelModel fuel, int max_bundle = 0);

/// verify::check on the solution's record: empty when it holds, else the violation.
std::string violation(const Problem& problem, const Solution& solution);

}  // namespace teamtask::testing
