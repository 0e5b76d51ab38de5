#pragma once
// Internal: the branching decisions of branch-and-price (branch_and_price.hpp,
// docs/exact.md "Branch-and-price"). A node is the set-packing master
// restricted by decisions that keep the pricing problem an elementary
// longest path on modified agent graphs (tasks removed from graphs) or that
// turn a task row into an equality:
//   1. task visit: the LP covers task j fractionally (0 < s_j < 1, s_j the
//      sum of x over columns containing j): "j not visited" removes j from
//      every agent's graph; "j visited" makes j's row == 1;
//   2. agent-task: every s_j is integral but agent i covers j fractionally
//      (0 < y_ij < 1, y_ij the sum of x over i's columns containing j):
//      "j forbidden for i" removes j from i's graph; "j only for i" removes j
//      from every other agent's graph.
// Completeness: when every y_ij is 0 or 1 the LP solution is integral in
// task sets: an agent with some y_ij = 1 has a total of at most 1 over its
// columns, so all its positive columns contain j, hence all of them have the
// set S_i = {j : y_ij = 1} (only orders may differ, RootOptions::
// keep_better_orders), and the best of them is a solution at least as good
// as the LP's (so arc branching is never needed). Each child adds a decision
// the parent did not have (a removal or an equality), from finitely many, so
// the tree is finite.

#include <optional>
#include <string>
#include <vector>

#include "solvers/exact/agent_graph.hpp"
#include "solvers/exact/column.hpp"

namespace teamtask::exact::detail {

/// The decisions of one node.
struct Decisions {
  std::vector<char> forced;   ///< per task: row == 1
  std::vector<char> removed;  ///< agent * num_tasks + task: task removed from the agent's graph
  int num_tasks = 0;
  bool is_removed(AgentIndex i, TaskIndex j) const {
    return removed[static_cast<std::size_t>(i) * static_cast<std::size_t>(num_tasks) + static_cast<std::size_t>(j)] != 0;
  }
  void remove(AgentIndex i, TaskIndex j) {
    removed[static_cast<std::size_t>(i) * static_cast<std::size_t>(num_tasks) + static_cast<std::size_t>(j)] = 1;
  }
};

/// No decision (the root).
Decisions no_decisions(int num_agents, int num_tasks);

/// The agents' graphs with the removed tasks taken out of `tasks` and `usable`
/// (every other table stays: its lower bounds stay valid on fewer tasks).
std::vector<AgentGraph> restrict_graphs(const std::vector<AgentGraph>& graphs, const Decisions& d);

/// Does column c respect the removals (forced rows never exclude a column)?
bool admits(const Decisions& d, const Column& c);

enum class BranchRule { task_visit, agent_task };

/// A branching: the rule, its task (and agent), and the two children.
struct Branch {
  BranchRule rule = BranchRule::task_visit;
  TaskIndex task = kNone;
  AgentIndex agent = kNone;  ///< agent_task only
  Decisions first;   ///< "j not visited" / "j forbidden for i"
  Decisions second;  ///< "j visited" / "j only for i"
};

/// Values within this of 0 or 1 count as integral.
inline constexpr double kIntegralTolerance = 1e-6;

/// The branching for the LP solution x of `columns` at a node with decisions
/// d: rule 1 on the most fractional unforced task, else rule 2 on the most
/// fractional (agent, task) whose children both add a decision (ties: lowest
/// index). nullopt when every s_j of an unforced task and every such y_ij is
/// integral.
std::optional<Branch> choose_branch(const Decisions& d, int num_agents, const std::vector<Column>& columns,
                                    const std::vector<double>& x);

/// "task visit" / "agent-task", for stats and tests.
std::string to_string(BranchRule rule);

}  // namespace teamtask::exact::detail
