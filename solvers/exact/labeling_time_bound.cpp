// The time-resource completion bound (labeling_time_bound.hpp; docs/exact.md
// "Completion bound: time knapsack"): items, weights and horizon, built once
// per labeling pass.

#include "solvers/exact/labeling_time_bound.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

namespace teamtask::exact::detail {

namespace {

/// Smallest direct leg into m from a task j != m of the graph that can
/// directly precede m on a feasible path (j started at its earliest start
/// on any path, the leg, m's window and the way home), +infinity when no
/// task can. The leg into a task of a completion is the direct leg from its
/// predecessor (a task: the label's last one or an earlier task of the
/// completion), whatever the triangle inequality, so no slack enters.
/// Moving graphs: 0 (legs touching a moving task are intercepts, not the
/// tables; waiting and shadowing only add time).
double smallest_leg_in(const AgentGraph& g, TaskIndex m) {
  if (g.moving) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (const TaskIndex j : g.tasks) {
    if (j == m) continue;
    const double leg = g.tt(j, m);
    if (leg >= best) continue;
    const double t = std::max(g.start_time[m], g.earliest[static_cast<std::size_t>(j)] + g.duration[j] + leg);
    if (late(t, g.end_time[m])) continue;
    if (g.has_return && late(t + g.duration[m] + g.home_bound(m), g.return_by)) continue;
    best = leg;
  }
  return best;
}

/// The latest time a task of a feasible path can finish: its start is at
/// most its window end (+ the tolerance), and with a return deadline the
/// agent still has the direct way home from it (moving task: >= 0) to fly.
/// Plus an allowance for the rounding of the labeling's sums (a few ulps
/// per addition of the largest time involved; moving graphs also the
/// intercept margin per leg, docs/exact.md "Moving targets").
double latest_finish(const AgentGraph& g) {
  double latest = -std::numeric_limits<double>::infinity();
  double home = std::numeric_limits<double>::infinity();
  for (const TaskIndex m : g.tasks) {
    latest = std::max(latest, g.end_time[m] + kTimeTolerance + g.duration[m]);
    const bool moves = g.moving && g.problem->moves(m);
    home = std::min(home, moves ? 0.0 : g.travel_home[static_cast<std::size_t>(m)]);
  }
  if (g.has_return && std::isfinite(home)) latest = std::min(latest, g.return_by + kTimeTolerance - home);
  const double scale = std::max(1.0, std::abs(latest)) + std::abs(g.avail);
  const double additions = 3.0 * g.max_bundle + 4.0;
  double allowance = additions * 4.0 * std::numeric_limits<double>::epsilon() * scale;
  if (g.moving) allowance += g.max_bundle * g.margin;
  return latest + allowance;
}

}  // namespace

TimeKnapsack::TimeKnapsack(const AgentGraph& g, std::span<const double> pi) {
  if (g.tasks.empty()) return;
  horizon_ = latest_finish(g);
  for (const TaskIndex m : g.tasks) {
    // The count bound's static gain (labeling_price.cpp): reward at m's
    // earliest start on any path, the least fuel into m, its price.
    const double fuel = g.path_fuel ? g.min_in_fuel[m] : g.task_fuel[m];
    const double gain = g.reward(m, g.earliest[static_cast<std::size_t>(m)]) - fuel - pi[m];
    if (!(gain > 0.0)) continue;
    const double leg = smallest_leg_in(g, m);
    if (!std::isfinite(leg)) continue;  // never after another task
    items_.push_back({gain, leg + g.duration[m], m});
  }
  // Best gain / weight first (weight 0: first of all).
  const auto ratio = [](const Item& i) {
    return i.weight > 0.0 ? i.gain / i.weight : std::numeric_limits<double>::infinity();
  };
  std::sort(items_.begin(), items_.end(), [&](const Item& a, const Item& b) {
    const double ra = ratio(a);
    const double rb = ratio(b);
    return ra > rb || (ra == rb && a.task < b.task);
  });
  for (const Item& item : items_) heaviest_.push_back(item.weight);
  std::sort(heaviest_.begin(), heaviest_.end(), std::greater<>());
  for (std::size_t k = 1; k < heaviest_.size(); ++k) heaviest_[k] += heaviest_[k - 1];
}

}  // namespace teamtask::exact::detail
