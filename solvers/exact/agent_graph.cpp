#include "solvers/exact/agent_graph.hpp"

#include <cmath>
#include <limits>

namespace teamtask::exact {

double AgentGraph::reward(TaskIndex k, double t) const {
  return discount[k] == 0.0 ? value[k] : value[k] * std::exp(-discount[k] * (t - start_time[k]));
}

namespace {

constexpr int kTriangleTestLimit = 400;

bool triangle_holds(const AgentGraph& g, const std::vector<TaskIndex>& tasks) {
  if (g.num_tasks > kTriangleTestLimit) return false;
  for (const TaskIndex m : tasks) {
    for (const TaskIndex k : tasks) {  // origin = agent start
      if (k != m && g.travel_from_start[m] + g.duration[m] + g.tt(m, k) <
                        g.travel_from_start[k] - kTimeTolerance) {
        return false;
      }
    }
    for (const TaskIndex j : tasks) {
      if (j == m) continue;
      const double via = g.tt(j, m) + g.duration[m];
      for (const TaskIndex k : tasks) {
        if (k == m || k == j) continue;
        if (via + g.tt(m, k) < g.tt(j, k) - kTimeTolerance) return false;
      }
      if (g.has_return && via + g.travel_home[m] < g.travel_home[j] - kTimeTolerance) return false;
    }
  }
  return true;
}

}  // namespace

AgentGraph build_agent_graph(const Problem& problem, AgentIndex i) {
  const Agent& agent = problem.agent(i);
  const int n = problem.num_tasks();
  const auto nn = static_cast<std::size_t>(n);
  AgentGraph g;
  g.agent = i;
  g.max_bundle = problem.max_bundle();
  g.num_tasks = n;
  g.avail = agent.avail;
  g.has_return = agent.return_by.has_value();
  g.return_by = agent.return_by.value_or(0.0);
  g.path_fuel = problem.fuel_model() == FuelModel::path;
  g.usable.assign(nn, 0);
  g.start_time.resize(nn);
  g.end_time.resize(nn);
  g.duration.resize(nn);
  g.value.resize(nn);
  g.discount.resize(nn);
  g.travel_from_start.resize(nn);
  g.travel_home.assign(nn, 0.0);
  g.travel.assign(nn * nn, 0.0);
  g.task_fuel.resize(nn);
  g.home_fuel.assign(nn, 0.0);
  g.min_in_travel.assign(nn, 0.0);
  g.min_in_fuel.assign(nn, 0.0);
  if (g.path_fuel) g.leg_fuel.assign(nn * nn, 0.0);
  const double inv_v = 1.0 / agent.velocity;
  const Point home = agent.home();
  for (TaskIndex j = 0; j < n; ++j) {
    const Task& t = problem.task(j);
    g.start_time[j] = t.start;
    g.end_time[j] = t.end;
    g.duration[j] = t.duration;
    g.value[j] = t.value;
    g.discount[j] = t.discount;
    const double d0 = problem.distance(agent.start, t.pos);
    g.travel_from_start[j] = d0 * inv_v;
    g.task_fuel[j] = agent.fuel * d0;
    if (g.has_return) {
      const double dh = problem.distance(t.pos, home);
      g.travel_home[j] = dh * inv_v;
      if (g.path_fuel) g.home_fuel[j] = agent.fuel * dh;
    }
    for (TaskIndex k = 0; k < n; ++k) {
      if (k == j) continue;
      const double d = problem.distance(t.pos, problem.task(k).pos);
      g.travel[static_cast<std::size_t>(j) * nn + k] = d * inv_v;
      if (g.path_fuel) g.leg_fuel[static_cast<std::size_t>(j) * nn + k] = agent.fuel * d;
    }
  }
  std::vector<TaskIndex> compatible;
  for (TaskIndex j = 0; j < n; ++j) {
    if (problem.compatible(i, j)) compatible.push_back(j);
  }
  for (const TaskIndex k : compatible) {
    double best_t = std::numeric_limits<double>::infinity();
    double best_f = std::numeric_limits<double>::infinity();
    for (const TaskIndex m : compatible) {
      if (m == k) continue;
      best_t = std::min(best_t, g.tt(m, k));
      best_f = std::min(best_f, g.leg(m, k));
    }
    g.min_in_travel[k] = std::isfinite(best_t) ? best_t : 0.0;
    g.min_in_fuel[k] = std::isfinite(best_f) ? best_f : 0.0;
  }
  g.triangle = triangle_holds(g, compatible);
  double min_start = std::numeric_limits<double>::infinity();
  for (const TaskIndex m : compatible) min_start = std::min(min_start, g.travel_from_start[m]);
  // A task is usable when some path could contain it. Without the triangle
  // inequality only safe lower bounds on its start time are used.
  for (const TaskIndex j : compatible) {
    const double direct = g.avail + g.travel_from_start[j];
    const double arrive =
        g.triangle ? direct : std::min(direct, g.avail + min_start + g.min_in_travel[j]);
    const double t = std::max(g.start_time[j], arrive);
    if (t > g.end_time[j] + kTimeTolerance) continue;
    const double back = g.triangle ? g.travel_home[j] : 0.0;
    if (g.has_return && t + g.duration[j] + back > g.return_by + kTimeTolerance) continue;
    g.usable[j] = 1;
    g.tasks.push_back(j);
  }
  return g;
}

}  // namespace teamtask::exact
