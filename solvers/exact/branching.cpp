#include "solvers/exact/branching.hpp"

#include <algorithm>
#include <cmath>

namespace teamtask::exact::detail {
namespace {

/// Distance of v from the nearest of 0 and 1; <= kIntegralTolerance: integral.
double fractionality(double v) { return std::min(std::abs(v), std::abs(1.0 - v)); }

}  // namespace

Decisions no_decisions(int num_agents, int num_tasks) {
  Decisions d;
  d.num_tasks = num_tasks;
  d.forced.assign(static_cast<std::size_t>(num_tasks), 0);
  d.removed.assign(static_cast<std::size_t>(num_agents) * static_cast<std::size_t>(num_tasks), 0);
  return d;
}

std::vector<AgentGraph> restrict_graphs(const std::vector<AgentGraph>& graphs, const Decisions& d) {
  std::vector<AgentGraph> out = graphs;
  for (AgentGraph& g : out) {
    std::vector<TaskIndex> kept;
    for (const TaskIndex j : g.tasks) {
      if (d.is_removed(g.agent, j)) {
        g.usable[static_cast<std::size_t>(j)] = 0;
      } else {
        kept.push_back(j);
      }
    }
    g.tasks = std::move(kept);
  }
  return out;
}

bool admits(const Decisions& d, const Column& c) {
  return std::none_of(c.order.begin(), c.order.end(), [&](TaskIndex j) { return d.is_removed(c.agent, j); });
}

std::optional<Branch> choose_branch(const Decisions& d, int num_agents, const std::vector<Column>& columns,
                                    const std::vector<double>& x) {
  const int nt = d.num_tasks;
  std::vector<double> s(static_cast<std::size_t>(nt), 0.0);
  std::vector<double> y(static_cast<std::size_t>(num_agents) * static_cast<std::size_t>(nt), 0.0);
  for (std::size_t k = 0; k < columns.size() && k < x.size(); ++k) {
    if (x[k] <= 0.0) continue;
    for (const TaskIndex j : columns[k].order) {
      s[static_cast<std::size_t>(j)] += x[k];
      y[static_cast<std::size_t>(columns[k].agent) * static_cast<std::size_t>(nt) + static_cast<std::size_t>(j)] += x[k];
    }
  }
  // Rule 1: the most fractional task visit (a forced task has its decision).
  double best = kIntegralTolerance;
  TaskIndex task = kNone;
  for (TaskIndex j = 0; j < nt; ++j) {
    if (d.forced[static_cast<std::size_t>(j)] != 0) continue;
    const double f = fractionality(s[static_cast<std::size_t>(j)]);
    if (f > best) {
      best = f;
      task = j;
    }
  }
  if (task != kNone) {
    Branch b{.rule = BranchRule::task_visit, .task = task, .first = d, .second = d};
    for (AgentIndex i = 0; i < num_agents; ++i) b.first.remove(i, task);
    b.second.forced[static_cast<std::size_t>(task)] = 1;
    return b;
  }
  // Rule 2: the most fractional agent-task pair whose "only for i" child
  // removes something (the "forbidden for i" child always does: y_ij > 0).
  best = kIntegralTolerance;
  AgentIndex agent = kNone;
  for (AgentIndex i = 0; i < num_agents; ++i) {
    for (TaskIndex j = 0; j < nt; ++j) {
      const double f = fractionality(y[static_cast<std::size_t>(i) * static_cast<std::size_t>(nt) + static_cast<std::size_t>(j)]);
      if (f <= best) continue;
      bool others = false;
      for (AgentIndex k = 0; k < num_agents && !others; ++k) others = k != i && !d.is_removed(k, j);
      if (!others) continue;
      best = f;
      agent = i;
      task = j;
    }
  }
  if (task == kNone) return std::nullopt;
  Branch b{.rule = BranchRule::agent_task, .task = task, .agent = agent, .first = d, .second = d};
  b.first.remove(agent, task);
  for (AgentIndex k = 0; k < num_agents; ++k) {
    if (k != agent) b.second.remove(k, task);
  }
  return b;
}

std::string to_string(BranchRule rule) { return rule == BranchRule::task_visit ? "task visit" : "agent-task"; }

}  // namespace teamtask::exact::detail
