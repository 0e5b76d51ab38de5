// Registration of `exact`, `lp-bound` and `assignment` (docs/methods.md).

#include <algorithm>
#include <limits>

#include "solvers/exact/agent_graph.hpp"
#include "solvers/exact/assignment.hpp"
#include "solvers/exact/exact.hpp"
#include "solvers/method.hpp"

namespace teamtask::methods {
namespace {

/// exact and lp-bound: a wall-clock limit and the deterministic work limits
/// (docs/exact.md "Work limits").
struct ExactOptions {
  double time_limit_s = 60.0;
  int threads = 1;
  long long max_labels = 0;
  int max_nodes = 0;
  long long max_columns = 0;
  int max_cg_rounds = 0;
  long long max_bp_nodes = 0;
  bool branching = false;
  bool separate_agents = false;
  std::string cuts = "subset-row";
  std::string start = "ils";
  std::vector<std::string> latest_start;
};

struct AssignmentOptions {
  double time_limit_s = 60.0;
  int threads = 1;
};

constexpr const char* kLatestStartHelp =
    "ID@T: agent ID starts no service after T; the status and bound are those of the "
    "instance with these deadlines (docs/exact.md \"Latest starts\"); repeatable";

/// `branch_and_price`: with exact's --max-bp-nodes and --branching (not lp-bound's).
std::shared_ptr<const OptionSet<ExactOptions>> exact_option_set(bool branch_and_price) {
  auto set = std::make_shared<OptionSet<ExactOptions>>();
  add_time_limit(*set);
  add_threads(*set);
  constexpr long long kIntMax = std::numeric_limits<int>::max();
  constexpr long long kLongMax = std::numeric_limits<long long>::max();
  set->integer("max-labels", &ExactOptions::max_labels, 0, kLongMax,
               "Labels of all labeling phases together, a deterministic work limit (0: none; "
               "docs/exact.md)");
  set->integer("max-nodes", &ExactOptions::max_nodes, 0, kIntMax,
               "CBC branch-and-bound nodes per master MIP (0: none)");
  set->integer("max-columns", &ExactOptions::max_columns, 0, kLongMax,
               "Columns of the restricted master LP and of each master MIP (0: none)");
  set->integer("max-cg-rounds", &ExactOptions::max_cg_rounds, 0, kIntMax,
               "Column-generation rounds (0: none)");
  set->flag("separate-agents", &ExactOptions::separate_agents,
            "Price and enumerate every agent alone, also identical ones (default: once per class of identical agents; docs/exact.md \"Identical agents\")");
  if (!branch_and_price) {
    set->list("latest-start", &ExactOptions::latest_start,
              [](const std::string& item) { (void)exact::parse_latest_start(item); }, kLatestStartHelp);
    return set;
  }
  set->integer("max-bp-nodes", &ExactOptions::max_bp_nodes, 0, kLongMax,
               "Branch-and-price nodes, a deterministic work limit (0: none; docs/exact.md)");
  set->flag("branching", &ExactOptions::branching,
            "Branch-and-price right after the root (no column enumeration; docs/exact.md "
            "\"Branch-and-price\")");
  set->choice("cuts", &ExactOptions::cuts, {"none", "subset-row"},
              "Cutting planes at the root: none, or subset-row cuts over task triples, kept in "
              "branch-and-price (docs/exact.md \"Subset-row cuts\")");
  set->choice("start", &ExactOptions::start, {"ils", "sga"},
              "Start incumbent: the better of SGA's and the ILS's (docs/ils.md), or SGA's alone "
              "(docs/exact.md \"Start solution\")");
  set->list("latest-start", &ExactOptions::latest_start,
            [](const std::string& item) { (void)exact::parse_latest_start(item); }, kLatestStartHelp);
  return set;
}

exact::Options to_exact(const ExactOptions& o, const RunContext& context) {
  exact::Options out{.time_limit_s = o.time_limit_s,
                     .threads = o.threads,
                     .max_labels = o.max_labels,
                     .max_nodes = o.max_nodes,
                     .max_columns = o.max_columns,
                     .max_cg_rounds = o.max_cg_rounds,
                     .max_bp_nodes = o.max_bp_nodes,
                     .branching = o.branching,
                     .start = o.start == "sga" ? exact::PrimalStart::sga : exact::PrimalStart::ils,
                     .stop = context.stop,
                     .share_identical_agents = !o.separate_agents,
                     .cuts = o.cuts == "subset-row" ? exact::Cuts::subset_row : exact::Cuts::none};
  for (const std::string& item : o.latest_start) {
    const auto [id, t] = exact::parse_latest_start(item);
    auto [it, fresh] = out.latest_start.emplace(id, t);
    if (!fresh) it->second = std::min(it->second, t);
  }
  return out;
}

Accepts exact_accepts() {
  return {.moving_targets = true,
          .fuel_models = "constant, path (path: static targets only)",
          .score_kinds =
              "per agent, rewards that never increase in their windows (any kind) or piecewise "
              "linear rewards (docs/exact.md \"Score kinds\"); an agent that may serve a moving "
              "target: rewards that never increase (docs/exact.md \"Moving targets\")",
          .check = [](const Problem& problem, const std::string& method) {
            exact::require_exact_moving(problem, method);
            exact::require_exact_scores(problem, method);
          }};
}

}  // namespace

std::vector<Method> register_exact() {
  const auto exact_set = exact_option_set(true);
  const auto lp_bound_set = exact_option_set(false);
  auto assignment_set = std::make_shared<OptionSet<AssignmentOptions>>();
  add_time_limit(*assignment_set);
  add_threads(*assignment_set);
  Accepts assignment_accepts{
      .moving_targets = true,
      .fuel_models = "constant, path (path: static targets only)",
      .score_kinds = "rewards non-increasing in their windows, piecewise linear, or gaussian "
                     "revisit with one peak; max_bundle = 1 only",
      .check = exact::detail::require_assignment};
  return {
      make_method<ExactOptions>(
          "exact",
          "proved optimum (column generation + CBC set packing); 'feasible' with a proved bound "
          "at a work limit or the time limit (docs/exact.md)",
          exact_accepts(), exact_set,
          [](const Problem& p, const ExactOptions& o, const RunContext& context) {
            return exact::solve(p, to_exact(o, context));
          }),
      make_method<ExactOptions>(
          "lp-bound",
          "upper bound from the LP relaxation of the column formulation (status bound_only) with "
          "a feasible solution",
          exact_accepts(), lp_bound_set,
          [](const Problem& p, const ExactOptions& o, const RunContext& context) {
            return exact::lp_bound(p, to_exact(o, context));
          }),
      make_method<AssignmentOptions>(
          "assignment", "optimal assignment for max_bundle = 1 by min-cost flow (LEMON)",
          assignment_accepts, assignment_set,
          [](const Problem& p, const AssignmentOptions& o, const RunContext& context) {
            throw_if_stopped(context, "assignment");
            return exact::assignment(p, {.time_limit_s = o.time_limit_s, .threads = o.threads});
          }),
  };
}

}  // namespace teamtask::methods
