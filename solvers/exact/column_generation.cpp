#include "solvers/exact/column_generation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <thread>

#include "solvers/exact/agent_classes.hpp"
#include "solvers/exact/labeling.hpp"
#include "solvers/exact/master.hpp"
#include "solvers/exact/tolerance.hpp"

namespace teamtask::exact {
namespace {

/// Reduced costs below this count as zero.
constexpr double kReducedCostTolerance = 1e-7;

/// The pricing of one class (agent_classes.hpp), by its representative.
struct AgentPricing {
  std::vector<Column> columns;   ///< the representative's, adjusted score > its mu + tolerance
  std::vector<double> adjusted;  ///< adjusted score (score - pi) of each column
  double upper = -std::numeric_limits<double>::infinity();
  long long labels = 0;
  long long passes = 0;
};

AgentPricing price_pool(const std::vector<Column>& pool, const std::vector<double>& pi, const CutDuals& cuts,
                        double mu, int max_columns) {
  AgentPricing out;
  std::vector<std::pair<double, int>> found;
  for (int k = 0; k < static_cast<int>(pool.size()); ++k) {
    const Column& c = pool[static_cast<std::size_t>(k)];
    double a = c.optimistic;
    for (const TaskIndex j : c.order) a -= pi[static_cast<std::size_t>(j)];
    if (!cuts.empty()) a -= cut_penalty(cuts, c.order);
    out.upper = std::max(out.upper, a);
    if (a > mu + kReducedCostTolerance) found.emplace_back(a, k);
  }
  const auto cut = std::min<std::size_t>(found.size(), static_cast<std::size_t>(max_columns));
  std::partial_sort(found.begin(), found.begin() + static_cast<std::ptrdiff_t>(cut), found.end(),
                    [](const auto& x, const auto& y) {
                      return x.first > y.first || (x.first == y.first && x.second < y.second);
                    });
  for (std::size_t r = 0; r < cut; ++r) {
    out.columns.push_back(pool[static_cast<std::size_t>(found[r].second)]);
    out.adjusted.push_back(found[r].first);
  }
  return out;
}

/// Runs f(c) for every class c of agents, on up to `threads` threads.
template <class F>
void for_classes(int count, int threads, F&& f) {
  if (threads <= 1 || count <= 1) {
    for (int i = 0; i < count; ++i) f(i);
    return;
  }
  std::vector<std::thread> workers;
  const int n = std::min(threads, count);
  for (int w = 0; w < n; ++w) {
    workers.emplace_back([&, w] {
      for (int i = w; i < count; i += n) f(i);
    });
  }
  for (std::thread& t : workers) t.join();
}

/// The rule of RootOptions::elementary_tasks.
bool prefers_elementary(const AgentGraph& g, int elementary_tasks) {
  const auto n = static_cast<long long>(g.tasks.size());
  return n <= elementary_tasks && 3LL * g.max_bundle >= n;
}

/// The critical set of a class: its members' carried sets, merged in
/// member order (each task once; any starting set is exact, docs/exact.md
/// "Carried critical set").
CriticalTasks class_critical(const std::vector<CriticalTasks>& critical, const std::vector<AgentIndex>& members) {
  CriticalTasks out = critical[static_cast<std::size_t>(members.front())];
  for (std::size_t m = 1; m < members.size(); ++m) {
    for (const TaskIndex k : critical[static_cast<std::size_t>(members[m])].tasks) {
      if (std::find(out.tasks.begin(), out.tasks.end(), k) == out.tasks.end()) out.tasks.push_back(k);
    }
  }
  return out;
}

/// The member with the smallest mu_i (ties: the first): the floor of the
/// class's pricing that lets every member's improving column through.
AgentIndex representative(const std::vector<AgentIndex>& members, const std::vector<double>& mu) {
  AgentIndex best = members.front();
  for (const AgentIndex i : members) {
    if (mu[static_cast<std::size_t>(i)] < mu[static_cast<std::size_t>(best)]) best = i;
  }
  return best;
}

std::pair<int, std::vector<TaskIndex>> key_of(const Column& c) {
  std::vector<TaskIndex> set = c.order;
  std::sort(set.begin(), set.end());
  return {c.agent, set};
}

}  // namespace

RootResult solve_root(const Problem& problem, const std::vector<AgentGraph>& graphs,
                      const std::vector<Column>& initial,
                      const std::vector<std::vector<Column>>* pool, const Deadline& deadline,
                      const RootOptions& options) {
  const int na = problem.num_agents();
  const int nt = problem.num_tasks();
  RootResult result;
  result.bound = std::numeric_limits<double>::infinity();
  MasterLp lp(nt, na);
  std::map<std::pair<int, std::vector<TaskIndex>>, double> known;  // -> best optimistic score
  const auto is_new = [&](const Column& c) {
    const auto [it, added] = known.emplace(key_of(c), c.optimistic);
    if (added) return true;
    if (!options.keep_better_orders || c.optimistic <= it->second + kReducedCostTolerance) return false;
    it->second = c.optimistic;
    return true;
  };
  std::vector<Column> fresh;
  for (const Column& c : initial) {
    if (is_new(c)) fresh.push_back(c);
  }
  for (std::size_t j = 0; j < options.forced.size(); ++j) {
    if (options.forced[j] != 0) lp.force_task(static_cast<int>(j), options.forced_penalty);
  }
  lp.add(fresh);
  lp.add_cuts(options.cuts);
  lp.set_iteration_limit(options.lp_iteration_limit);
  // Each agent's critical set lives as long as the caller's, or this call.
  std::vector<CriticalTasks> own;
  std::vector<CriticalTasks>& critical = options.critical != nullptr ? *options.critical : own;
  critical.resize(static_cast<std::size_t>(na));
  // Agents with identical graphs at this node are priced once per round
  // (agent_classes.hpp); one class per agent when sharing is off.
  const std::vector<std::vector<AgentIndex>> classes = agent_classes(graphs, options.share_identical_agents);
  const int nc = static_cast<int>(classes.size());
  std::vector<int> class_of(static_cast<std::size_t>(na), 0);
  for (int c = 0; c < nc; ++c) {
    for (const AgentIndex i : classes[static_cast<std::size_t>(c)]) class_of[static_cast<std::size_t>(i)] = c;
  }
  // Heuristic (beam) pricing while it finds columns, exact pricing otherwise.
  bool heuristic = options.beam > 0 && pool == nullptr;
  bool ended = false;  // left the loop by a break, not by max_rounds
  for (result.rounds = 0; result.rounds < options.max_rounds; ++result.rounds) {
    if (result.rounds > 0 && options.max_labels > 0 && pool == nullptr &&
        (options.max_labels - result.labels) / nc < 1) {
      result.work_limited = true;  // not one label left per class
      ended = true;
      break;
    }
    if (!lp.solve()) {
      // Duals of a non-optimal LP are not used for a bound (docs/exact.md).
      result.lp_status = lp.status();
      ended = true;
      break;
    }
    result.lp_value = lp.objective();
    result.values = lp.values();
    result.artificial = lp.artificial_sum();
    const std::vector<double> pi = lp.task_duals();
    const std::vector<double> mu = lp.agent_duals();
    const CutDuals sigma = lp.cut_duals();
    const CutDuals* cuts = sigma.empty() ? nullptr : &sigma;
    std::vector<AgentPricing> priced(static_cast<std::size_t>(nc));
    // Each class's pricing may use an equal share of what max_labels leaves
    // at the round's start (the same for any number of threads); the first
    // round prices with at least one label per class, so there is a bound.
    const long long budget =
        options.max_labels > 0
            ? std::max(1LL, std::min(options.label_budget, (options.max_labels - result.labels) / nc))
            : options.label_budget;
    std::vector<char> complete(static_cast<std::size_t>(nc), 1);
    std::vector<char> timed_out(static_cast<std::size_t>(nc), 0);
    for_classes(nc, options.threads, [&](int c) {
      const auto uc = static_cast<std::size_t>(c);
      const std::vector<AgentIndex>& members = classes[uc];
      // The floor is the smallest mu_i of the class: a column whose reduced
      // cost is positive for some member is above it.
      const auto ur = static_cast<std::size_t>(representative(members, mu));
      if (pool != nullptr) {
        priced[uc] = price_pool((*pool)[ur], pi, sigma, mu[ur], options.columns_per_agent);
        return;
      }
      // The class's critical set is read and written by its pricing only.
      // Beam (heuristic) calls start from it; exact calls start from an
      // empty set, as a call without memory, and add what they find: from
      // the carried set an exact call needed more labels on OPTW c103 and,
      // cut short, left a weaker bound (docs/exact.md "Carried critical set").
      const int beam = heuristic ? options.beam : 0;
      CriticalTasks carried = class_critical(critical, members);
      CriticalTasks found;
      PricingResult r =
          prefers_elementary(graphs[ur], options.elementary_tasks)
              ? price_elementary(graphs[ur], pi, mu[ur], options.columns_per_agent, deadline, budget, beam, cuts)
              : price(graphs[ur], pi, mu[ur], options.columns_per_agent, deadline, budget, beam,
                      beam > 0 ? &carried : &found, cuts);
      for (const TaskIndex k : found.tasks) {
        if (std::find(carried.tasks.begin(), carried.tasks.end(), k) == carried.tasks.end()) {
          carried.tasks.push_back(k);
        }
      }
      for (const AgentIndex i : members) critical[static_cast<std::size_t>(i)] = carried;
      complete[uc] = r.complete ? 1 : 0;
      timed_out[uc] = r.timed_out ? 1 : 0;
      priced[uc].upper = r.upper_bound;
      priced[uc].labels = r.labels;
      priced[uc].passes = r.relaxation_passes;
      for (std::size_t k = 0; k < r.columns.size(); ++k) {
        if (r.adjusted[k] > mu[ur] + kReducedCostTolerance) {
          priced[uc].columns.push_back(std::move(r.columns[k]));
          priced[uc].adjusted.push_back(r.adjusted[k]);
        }
      }
    });
    // U of a class bounds every member's best path in the form
    // max(mu_r, best) <= max(mu_r, U) (labeling.hpp, mu_r the floor); with
    // mu_i >= mu_r that gives max(mu_i, best) <= max(mu_i, U): each member
    // adds its own max(mu_i, U) (docs/exact.md "Identical agents").
    double bound = 0.0;
    std::vector<double> term(static_cast<std::size_t>(na));
    for (int j = 0; j < nt; ++j) bound += pi[static_cast<std::size_t>(j)];
    // Each cut's right side is 1: its dual enters once (docs/exact.md "Subset-row cuts").
    for (const double s : sigma.sigma) bound += s;
    for (int i = 0; i < na; ++i) {
      const auto ui = static_cast<std::size_t>(i);
      term[ui] = std::max(mu[ui], priced[static_cast<std::size_t>(class_of[ui])].upper);
      bound += term[ui];
    }
    bool all_complete = true;
    for (int c = 0; c < nc; ++c) {
      const auto uc = static_cast<std::size_t>(c);
      result.labels += priced[uc].labels;
      result.passes += priced[uc].passes;
      all_complete = all_complete && complete[uc] != 0;
      if (timed_out[uc] != 0) result.timed_out = true;
    }
    if (bound < result.bound) {
      result.bound = bound;
      result.pi = pi;
      result.term = term;
      result.cut_duals = sigma;
    }
    // Each member takes the class's columns of positive reduced cost for it.
    fresh.clear();
    for (int i = 0; i < na; ++i) {
      const auto ui = static_cast<std::size_t>(i);
      const AgentPricing& p = priced[static_cast<std::size_t>(class_of[ui])];
      for (std::size_t k = 0; k < p.columns.size(); ++k) {
        if (!(p.adjusted[k] > mu[ui] + kReducedCostTolerance)) continue;
        Column c = for_member(p.columns[k], i);
        if (is_new(c)) fresh.push_back(std::move(c));
      }
    }
    lp.add(fresh);
    if (fresh.empty() && heuristic && !deadline.expired()) {
      heuristic = false;  // let the exact pricing prove it (or find more)
      continue;
    }
    if (fresh.empty() && all_complete && options.separate_cuts && !deadline.expired() &&
        result.cut_rounds < options.max_cut_rounds && lp.cuts().size() < static_cast<std::size_t>(options.max_cuts) &&
        !(std::isfinite(options.cut_target) && proves_optimal(result.bound, options.cut_target))) {
      // Converged: cut the LP solution off and go on (Jepsen et al. 2008).
      SeparationOptions so = options.separation;
      so.max_cuts = std::min(so.max_cuts, options.max_cuts - static_cast<int>(lp.cuts().size()));
      const std::vector<SubsetRowCut> found = separate_subset_rows(nt, lp.columns(), result.values, lp.cuts(), so);
      if (!found.empty()) {
        if (result.cut_rounds == 0) result.bound_before_cuts = result.bound;
        lp.add_cuts(found);
        result.cuts_added += static_cast<int>(found.size());
        ++result.cut_rounds;
        heuristic = options.beam > 0 && pool == nullptr;
        continue;
      }
    }
    if (fresh.empty()) {
      result.converged = all_complete;
      ++result.rounds;
      ended = true;
      break;
    }
    heuristic = options.beam > 0 && pool == nullptr;
    if (deadline.expired()) {
      result.timed_out = true;
      ++result.rounds;
      ended = true;
      break;
    }
    if ((options.max_labels > 0 && result.labels >= options.max_labels) ||
        (options.max_columns > 0 && lp.size() >= options.max_columns)) {
      result.work_limited = true;
      ++result.rounds;
      ended = true;
      break;
    }
  }
  if (!ended) result.work_limited = true;  // max_rounds
  result.columns = lp.columns();
  if (result.cut_duals.cuts.size() < lp.cuts().size()) {
    // Cuts added after the best bound's round: their dual there was 0.
    result.cut_duals.cuts = lp.cuts();
    result.cut_duals.sigma.resize(lp.cuts().size(), 0.0);
  }
  if (!result.values.empty() || (result.lp_status == 0 && result.rounds > 0)) {
    result.values.resize(result.columns.size(), 0.0);
  }
  return result;
}

}  // namespace teamtask::exact
