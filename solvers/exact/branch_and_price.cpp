#include "solvers/exact/branch_and_price.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <queue>

#include "solvers/exact/branching.hpp"
#include "solvers/exact/solution_build.hpp"
#include "solvers/exact/tolerance.hpp"

namespace teamtask::exact::detail {
namespace {

/// A CBC run over the node's columns every this many nodes (primal heuristic).
constexpr long long kHeuristicEvery = 16;
/// Share of the time left a heuristic CBC run may take (and at most kHeuristicSeconds).
constexpr double kHeuristicShare = 0.05;
constexpr double kHeuristicSeconds = 2.0;
/// Nodes allowed when the caller set a work limit but not max_bp_nodes
/// (docs/exact.md "Work limits"): a work-limited run must stop on work, not
/// on the clock, and a tree's labels per node can be few.
constexpr long long kWorkLimitedNodes = 500;

long long node_limit(const Options& o) {
  if (o.max_bp_nodes > 0) return o.max_bp_nodes;
  const bool work_limited = o.max_labels > 0 || o.max_nodes > 0 || o.max_columns > 0 || o.max_cg_rounds > 0;
  return work_limited ? kWorkLimitedNodes : 0;
}

struct Node {
  long long id = 0;
  int depth = 0;
  double bound = 0.0;  ///< valid for the node: the smallest bound of its chain
  Decisions decisions;
  std::shared_ptr<const std::vector<Column>> columns;  ///< the parent's, before filtering
};

/// Best bound first, then the older node (deterministic).
struct WorseNode {
  bool operator()(const Node& a, const Node& b) const {
    return a.bound < b.bound || (a.bound == b.bound && a.id > b.id);
  }
};

/// The columns of the node's master: the stored ones and the incumbent's
/// that respect the decisions.
std::vector<Column> node_columns(const Node& node, const Context& ctx) {
  std::vector<Column> out;
  for (const Column& c : *node.columns) {
    if (admits(node.decisions, c)) out.push_back(c);
  }
  for (const Column& c : ctx.incumbent_columns) {
    if (admits(node.decisions, c)) out.push_back(c);
  }
  return out;
}

/// The solution of an LP solution whose every y_ij is integral (branching.hpp):
/// agent i performs S_i = {j : y_ij > 1/2} by its best-scoring column of that
/// set, re-scored by to_solution; kept when it beats the incumbent. Returns
/// its verified objective.
double take_integral(const Problem& problem, Context& ctx, const RootResult& r) {
  const auto na = static_cast<std::size_t>(problem.num_agents());
  const auto nt = static_cast<std::size_t>(problem.num_tasks());
  std::vector<double> y(na * nt, 0.0);
  for (std::size_t k = 0; k < r.columns.size(); ++k) {
    for (const TaskIndex j : r.columns[k].order) {
      y[static_cast<std::size_t>(r.columns[k].agent) * nt + static_cast<std::size_t>(j)] += r.values[k];
    }
  }
  std::vector<const Column*> best(na, nullptr);
  for (std::size_t k = 0; k < r.columns.size(); ++k) {
    const Column& c = r.columns[k];
    const auto i = static_cast<std::size_t>(c.agent);
    if (r.values[k] <= 0.0) continue;
    std::size_t in_set = 0;
    for (std::size_t j = 0; j < nt; ++j) in_set += y[i * nt + j] > 0.5 ? 1 : 0;
    const bool same_set = in_set == c.order.size() && std::all_of(c.order.begin(), c.order.end(), [&](TaskIndex j) {
                            return y[i * nt + static_cast<std::size_t>(j)] > 0.5;
                          });
    if (same_set && (best[i] == nullptr || c.score > best[i]->score)) best[i] = &c;
  }
  std::vector<Column> chosen;
  for (const Column* c : best) {
    if (c != nullptr) chosen.push_back(*c);
  }
  Solution s = to_solution(problem, chosen, "exact");
  const double objective = s.objective;
  if (objective > ctx.incumbent.objective) {
    ctx.incumbent = std::move(s);
    ctx.incumbent_columns = to_columns(problem, ctx.graphs, ctx.incumbent);
  }
  return objective;
}

}  // namespace

BranchAndPriceResult branch_and_price(const Problem& problem, Context& ctx, const Options& options,
                                      const RootResult& root, const Deadline& deadline) {
  const int na = problem.num_agents();
  const int nt = problem.num_tasks();
  BranchAndPriceResult out;
  std::priority_queue<Node, std::vector<Node>, WorseNode> open;
  std::vector<double> stuck;  // bounds of open nodes no rule can branch
  long long next_id = 0;
  const long long max_nodes = node_limit(options);
  open.push(Node{.id = next_id++, .depth = 0, .bound = root.bound, .decisions = no_decisions(na, nt),
                 .columns = std::make_shared<const std::vector<Column>>(root.columns)});
  // Any penalty gives valid bounds; one above every solution's value makes
  // the artificial columns leave the LP whenever the forced rows can be met.
  const double penalty = 1.0 + 2.0 * std::max(1.0, std::abs(root.bound));
  while (!open.empty()) {
    const double z = ctx.incumbent.objective;
    if (proves_optimal(open.top().bound, z)) {
      open.pop();  // nothing better than the incumbent below it
      continue;
    }
    if (deadline.expired()) {
      ctx.time_limited = true;
      break;
    }
    if ((max_nodes > 0 && out.nodes >= max_nodes) ||
        (options.max_labels > 0 && ctx.labels >= options.max_labels)) {
      ctx.work_limited = true;
      break;
    }
    Node node = open.top();
    open.pop();
    const double t0 = deadline.elapsed();
    // The root node goes on from the root's columns (with every set's best
    // order, RootOptions::keep_better_orders).
    RootOptions ro{.threads = options.threads};
    if (options.max_labels > 0) {
      ro.max_labels = std::max(1LL, options.max_labels - ctx.labels);
      ro.label_budget = std::min(ro.label_budget, ro.max_labels);
    }
    if (options.max_cg_rounds > 0) ro.max_rounds = options.max_cg_rounds;
    ro.max_columns = options.max_columns;
    ro.forced = node.decisions.forced;
    ro.forced_penalty = penalty;
    ro.keep_better_orders = true;
    // Critical tasks found at the root or any earlier node stay critical
    // (docs/exact.md "Pricing: decremental state-space relaxation").
    ro.critical = &ctx.critical;
    // Agent-task decisions make graphs differ: such agents fall into
    // different classes at this node (agent_classes.hpp).
    ro.share_identical_agents = options.share_identical_agents;
    // The root's subset-row cuts hold for every integer solution: every
    // node's master starts with them (no separation below the root).
    ro.cuts = root.cut_duals.cuts;
    const RootResult r = solve_root(problem, restrict_graphs(ctx.graphs, node.decisions), node_columns(node, ctx),
                                    nullptr, deadline, ro);
    ctx.labels += r.labels;
    if (r.work_limited) ctx.work_limited = true;
    if (r.timed_out) ctx.time_limited = true;
    out.time_nodes_s += deadline.elapsed() - t0;
    ++out.nodes;
    out.depth_max = std::max(out.depth_max, node.depth);
    node.bound = std::min(node.bound, r.bound);
    auto columns = std::make_shared<const std::vector<Column>>(r.columns);
    if (proves_optimal(node.bound, ctx.incumbent.objective)) continue;
    // Branching applies to any LP solution; with no artificial column in it
    // and no rule applicable, every y_ij is integral: a solution (branching.hpp).
    const std::optional<Branch> branch =
        r.values.empty() ? std::nullopt : choose_branch(node.decisions, na, r.columns, r.values);
    if (!branch && !r.values.empty() && r.artificial <= kIntegralTolerance) {
      const double value = take_integral(problem, ctx, r);
      if (proves_optimal(node.bound, value)) continue;  // the node's optimum is known
    }
    if (r.timed_out || deadline.expired()) {
      node.columns = columns;
      open.push(std::move(node));  // its bound stays valid
      ctx.time_limited = true;
      break;
    }
    if (out.nodes % kHeuristicEvery == 0 && deadline.remaining() > 0.1) {
      const double t1 = deadline.elapsed();
      improve(problem, ctx, options, r.columns,
              std::min(kHeuristicSeconds, kHeuristicShare * deadline.remaining()), "exact");
      ++out.heuristic_mips;
      out.time_heuristic_s += deadline.elapsed() - t1;
      if (proves_optimal(node.bound, ctx.incumbent.objective)) continue;
    }
    if (!branch) {
      // Integral but not within tolerance of its own bound (an optimistic
      // score above the true one, column.hpp, or pricing cut short by a work
      // limit), an artificial column left in the LP, or no optimal LP: no
      // rule applies, the bound stays open.
      stuck.push_back(node.bound);
      continue;
    }
    ++(branch->rule == BranchRule::task_visit ? out.task_visit_branches : out.agent_task_branches);
    for (const Decisions* d : {&branch->first, &branch->second}) {
      open.push(Node{.id = next_id++, .depth = node.depth + 1, .bound = node.bound, .decisions = *d,
                     .columns = columns});
    }
  }
  const double z = ctx.incumbent.objective;
  double bound = -std::numeric_limits<double>::infinity();
  for (; !open.empty(); open.pop()) {
    if (proves_optimal(open.top().bound, z)) continue;
    bound = std::max(bound, open.top().bound);
    ++out.open_nodes;
  }
  for (const double b : stuck) {
    if (proves_optimal(b, z)) continue;
    bound = std::max(bound, b);
    ++out.open_nodes;
    ++out.stuck_nodes;
  }
  out.closed = out.open_nodes == 0;
  out.bound = out.closed ? z : std::min(bound, root.bound);
  return out;
}

}  // namespace teamtask::exact::detail
