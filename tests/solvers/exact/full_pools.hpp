#pragma once
// Every agent's graph and full column pool (all its columns, enumerated at
// zero duals) of a small instance: the reference the column-generation
// tests compare a pricing with.

#include <limits>
#include <stdexcept>
#include <vector>

#include "solvers/exact/column_generation.hpp"
#include "solvers/exact/labeling.hpp"

namespace teamtask::testing {

struct FullPools {
  std::vector<exact::AgentGraph> graphs;
  std::vector<std::vector<exact::Column>> pool;  ///< [agent]
};

inline FullPools full_pools(const Problem& p, const exact::Deadline& deadline) {
  FullPools out;
  const std::vector<double> zero(static_cast<std::size_t>(p.num_tasks()), 0.0);
  for (AgentIndex i = 0; i < p.num_agents(); ++i) {
    out.graphs.push_back(exact::build_agent_graph(p, i));
    exact::EnumerationResult all =
        exact::enumerate(out.graphs.back(), zero, -std::numeric_limits<double>::infinity(), deadline, 5'000'000);
    if (!all.complete) throw std::runtime_error(p.name() + ": the full enumeration did not complete");
    out.pool.push_back(std::move(all.columns));
  }
  return out;
}

}  // namespace teamtask::testing
