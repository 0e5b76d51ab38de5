#include "solvers/exact/solution_build.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "scoring/path_score.hpp"
#include "solvers/exact/labeling_detail.hpp"

namespace teamtask::exact::detail {

Solution to_solution(const Problem& problem, const std::vector<Column>& chosen,
                     const std::string& method) {
  Solution s{.instance = problem.name(), .method = method};
  s.plans.resize(static_cast<std::size_t>(problem.num_agents()));
  for (const Column& c : chosen) {
    AgentPlan& plan = s.plans[static_cast<std::size_t>(c.agent)];
    plan.path = c.order;
    const bool earliest = std::all_of(c.order.begin(), c.order.end(),
                                      [&](TaskIndex j) { return problem.reward_non_increasing(j); });
    if (earliest) {
      auto times = scoring::earliest_times(problem, c.agent, c.order);
      plan.times = times ? *times : c.times;
    } else {
      plan.times = c.times;  // re-timed (retime_column / best time of a single task)
    }
  }
  s.objective = scoring::objective(problem, s.plans);
  return s;
}

namespace {

/// The labeling's (envelope) score of `order`, or -infinity when the labeling
/// would not build it.
double optimistic_score(const AgentGraph& g, const std::vector<TaskIndex>& order) {
  const std::vector<double> zero(static_cast<std::size_t>(g.num_tasks), 0.0);
  Label at;
  for (std::size_t k = 0; k < order.size(); ++k) {
    Label next;
    if (!extend(g, zero, k == 0 ? nullptr : &at, kNone, order[k], next)) {
      return -std::numeric_limits<double>::infinity();
    }
    at = next;
  }
  if (order.empty() || !can_close(g, at)) return -std::numeric_limits<double>::infinity();
  return at.score - closing_fuel(g, at);
}

}  // namespace

bool feasible_at_earliest_times(const AgentGraph& g, const std::vector<TaskIndex>& order) {
  double t = g.avail;
  double tau = 0.0;  // start time of prev
  TaskIndex prev = kNone;
  for (const TaskIndex j : order) {
    const auto uj = static_cast<std::size_t>(j);
    double arrive = 0.0;
    if (g.moving) {
      arrive = g.arrival(prev, tau, t, j);
    } else {
      arrive = prev == kNone ? t + g.travel_from_start[uj] : t + g.tt(prev, j);
    }
    const double start = std::max(g.start_time[uj], arrive);
    if (late(start, g.end_time[uj])) return false;
    t = start + g.duration[uj];
    tau = start;
    prev = j;
  }
  if (g.moving && g.has_return && prev != kNone) return !late(g.home_arrival(prev, tau, t), g.return_by);
  return !(g.has_return && prev != kNone &&
           late(t + g.travel_home[static_cast<std::size_t>(prev)], g.return_by));
}

std::vector<Column> to_columns(const Problem& problem, const std::vector<AgentGraph>& graphs,
                               const Solution& solution) {
  std::vector<Column> out;
  for (AgentIndex i = 0; i < static_cast<AgentIndex>(solution.plans.size()); ++i) {
    const AgentPlan& p = solution.plans[static_cast<std::size_t>(i)];
    if (p.path.empty()) continue;
    const AgentGraph& graph = graphs[static_cast<std::size_t>(i)];
    // The optimum exact proves is over orders feasible at their earliest
    // times, the tolerance applied once per window end and return deadline
    // (docs/exact.md, "Tolerances"). A heuristic path whose fixed times use
    // the checker's per-inequality tolerance several times in a row may fall
    // outside that set: it is no column of the model, so it is left out.
    if (!feasible_at_earliest_times(graph, p.path)) continue;
    Column c{.agent = i,
             .order = p.path,
             .times = p.times,
             .score = scoring::evaluate_path(problem, i, p.path, p.times).score()};
    c.optimistic = c.score;
    const AgentGraph& g = graph;
    if (g.retime) {
      c.optimistic = std::max(c.score, optimistic_score(g, c.order));
      Column best = c;
      retime_column(g, best);
      if (best.score > c.score) c = std::move(best);
    }
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace teamtask::exact::detail
