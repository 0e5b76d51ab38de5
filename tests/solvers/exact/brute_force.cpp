#include "brute_force.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "oracle_timing.hpp"

namespace teamtask::testing {

BruteForce brute_force(const Problem& p) {
  const int n = p.num_tasks();
  const int m = p.num_agents();
  if (n > 10) throw std::invalid_argument("brute_force: more than 10 tasks");
  const int subsets = 1 << n;
  // best[i][mask]: best score of agent i doing exactly the tasks of mask.
  std::vector<std::vector<double>> best(static_cast<std::size_t>(m),
                                        std::vector<double>(static_cast<std::size_t>(subsets),
                                                            -std::numeric_limits<double>::infinity()));
  std::vector<std::vector<std::vector<TaskIndex>>> order(
      static_cast<std::size_t>(m), std::vector<std::vector<TaskIndex>>(static_cast<std::size_t>(subsets)));
  for (AgentIndex i = 0; i < m; ++i) {
    for (int mask = 0; mask < subsets; ++mask) {
      std::vector<TaskIndex> tasks;
      bool ok = true;
      for (TaskIndex j = 0; j < n; ++j) {
        if ((mask >> j) & 1) {
          if (!p.compatible(i, j)) ok = false;
          tasks.push_back(j);
        }
      }
      if (!ok || static_cast<int>(tasks.size()) > p.max_bundle()) continue;
      do {
        if (const auto s = oracle::path_score(p, i, tasks); s && *s > best[i][mask]) {
          best[i][mask] = *s;
          order[i][mask] = tasks;
        }
      } while (std::next_permutation(tasks.begin(), tasks.end()));
    }
  }
  // Every assignment of tasks to agents or nobody: code[j] in 0..m (m = nobody).
  BruteForce result;
  result.paths.assign(static_cast<std::size_t>(m), {});
  result.objective = 0.0;
  std::vector<int> code(static_cast<std::size_t>(n), 0);
  while (true) {
    std::vector<int> masks(static_cast<std::size_t>(m), 0);
    for (TaskIndex j = 0; j < n; ++j) {
      if (code[j] < m) masks[code[j]] |= 1 << j;
    }
    double total = 0.0;
    for (AgentIndex i = 0; i < m && std::isfinite(total); ++i) total += best[i][masks[i]];
    if (std::isfinite(total) && total > result.objective) {
      result.objective = total;
      for (AgentIndex i = 0; i < m; ++i) result.paths[i] = order[i][masks[i]];
    }
    int k = 0;
    while (k < n && ++code[k] > m) code[k++] = 0;
    if (k == n) break;
  }
  return result;
}

}  // namespace teamtask::testing
