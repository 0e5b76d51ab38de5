#include "brute_force.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include "timing/retime.hpp"

namespace teamtask::testing {
namespace {

constexpr double kSlack = 1e-6;  // SPEC 2 tolerance on time inequalities

/// Score of agent i doing `order` at its best start times, or nullopt when infeasible.
std::optional<double> order_score(const Problem& p, AgentIndex i, const std::vector<TaskIndex>& order) {
  const Agent& a = p.agent(i);
  double clock = a.avail;
  Point here = a.start;
  double fuel = 0.0;
  std::vector<double> lower;  // earliest start times (SPEC 2)
  for (const TaskIndex j : order) {
    const Task& t = p.task(j);
    const double leg = p.distance(here, t.pos);
    const double begin = std::max(t.start, clock + leg / a.velocity);
    if (begin > t.end + kSlack) return std::nullopt;
    fuel += a.fuel * (p.fuel_model() == FuelModel::constant ? p.distance(a.start, t.pos) : leg);
    lower.push_back(begin);
    clock = begin + t.duration;
    here = t.pos;
  }
  if (a.return_by && !order.empty()) {
    const double back = p.distance(here, a.home());
    if (clock + back / a.velocity > *a.return_by + kSlack) return std::nullopt;
    if (p.fuel_model() == FuelModel::path) fuel += a.fuel * back;
  }
  const auto r = timing::retime_path(p, i, order, timing::RetimeMethod::automatic);
  if (!r) throw std::logic_error("brute_force: retime_path calls a feasible order infeasible");
  if (!r->proved) throw std::logic_error("brute_force: retime_path cannot prove the best times of a path");
  // The times must be feasible (tolerance scaled by the path length) and no
  // earlier than the earliest ones; the reward is recomputed from them.
  clock = a.avail;
  here = a.start;
  double reward = 0.0;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const Task& t = p.task(order[k]);
    const double tau = r->times[k];
    const double slack = kSlack * static_cast<double>(k + 2);
    if (tau < lower[k] - slack || tau < clock + p.distance(here, t.pos) / a.velocity - slack ||
        tau < t.start - slack || tau > t.end + slack) {
      throw std::logic_error("brute_force: retime_path returned infeasible times");
    }
    reward += reward_at(t, tau);
    clock = tau + t.duration;
    here = t.pos;
  }
  if (a.return_by && !order.empty() &&
      clock + p.distance(here, a.home()) / a.velocity > *a.return_by + kSlack * static_cast<double>(order.size() + 2)) {
    throw std::logic_error("brute_force: retime_path times miss the return deadline");
  }
  return reward - fuel;
}

}  // namespace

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
        if (const auto s = order_score(p, i, tasks); s && *s > best[i][mask]) {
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
