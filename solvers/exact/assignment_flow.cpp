// The L_t = 1 optimum as a min-cost flow (LEMON NetworkSimplex, which
// compiles under C++20): source -> agent (cap 1) -> task (cap 1, cost -score)
// -> sink, plus a source -> sink bypass for idle agents.

#include <chrono>

#include <lemon/network_simplex.h>
#include <lemon/smart_graph.h>

#include "solvers/exact/assignment.hpp"
#include "solvers/exact/exact.hpp"
#include "solvers/exact/solution_build.hpp"

namespace teamtask::exact {

bool have_flow_assignment() { return true; }

Solution assignment_flow(const Problem& problem) {
  detail::require_assignment(problem, "assignment");
  const auto started = std::chrono::steady_clock::now();
  const std::vector<Column> columns = detail::single_task_columns(problem);
  using Graph = lemon::SmartDigraph;
  Graph graph;
  const Graph::Node source = graph.addNode();
  const Graph::Node sink = graph.addNode();
  std::vector<Graph::Node> agents, tasks;
  for (int i = 0; i < problem.num_agents(); ++i) agents.push_back(graph.addNode());
  for (int j = 0; j < problem.num_tasks(); ++j) tasks.push_back(graph.addNode());
  Graph::ArcMap<int> capacity(graph);
  Graph::ArcMap<double> cost(graph);
  auto arc = [&](Graph::Node a, Graph::Node b, int cap, double c) {
    const Graph::Arc e = graph.addArc(a, b);
    capacity[e] = cap;
    cost[e] = c;
    return e;
  };
  for (const Graph::Node a : agents) arc(source, a, 1, 0.0);
  for (const Graph::Node t : tasks) arc(t, sink, 1, 0.0);
  arc(source, sink, problem.num_agents(), 0.0);
  std::vector<Graph::Arc> column_arcs;
  for (const Column& c : columns) {
    column_arcs.push_back(arc(agents[static_cast<std::size_t>(c.agent)],
                              tasks[static_cast<std::size_t>(c.order.front())], 1, -c.score));
  }
  lemon::NetworkSimplex<Graph, int, double> flow(graph);
  flow.upperMap(capacity).costMap(cost).stSupply(source, sink, problem.num_agents());
  const auto status = flow.run();
  std::vector<Column> chosen;
  if (status == lemon::NetworkSimplex<Graph, int, double>::OPTIMAL) {
    for (std::size_t k = 0; k < columns.size(); ++k) {
      if (flow.flow(column_arcs[k]) > 0) chosen.push_back(columns[k]);
    }
  }
  Solution s = detail::to_solution(problem, chosen, "assignment");
  s.status = Status::optimal;
  s.bound = s.objective;
  s.stats.runtime_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  s.stats.extra["columns"] = static_cast<double>(columns.size());
  s.options["solver"] = "lemon-network-simplex";
  return s;
}

}  // namespace teamtask::exact
