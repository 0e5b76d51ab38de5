#include "solvers/cbba/release.hpp"

namespace teamtask::cbba {

int release_outbid(AgentState& agent) {
  const AgentIndex i = agent.self();
  const std::vector<TaskIndex>& bundle = agent.bundle();
  const int size = static_cast<int>(bundle.size());
  int first_lost = size;
  for (int n = 0; n < size; ++n) {
    if (agent.z()[bundle[n]] != i) {
      first_lost = n;
      break;
    }
  }
  if (first_lost == size) return 0;
  for (int n = first_lost + 1; n < size; ++n) {
    const TaskIndex j = bundle[n];
    if (agent.z()[j] == i) agent.set_belief(j, kNone, 0.0);  // eq. 2.7
  }
  agent.truncate_bundle(first_lost);  // eq. 2.8
  return size - first_lost;
}

}  // namespace teamtask::cbba

#include <algorithm>

#include "solvers/cbba/bid_rule.hpp"

namespace teamtask::cbba {

namespace {

/// The first bundle depth that a belief changed since `since` made stale
/// (levels cache; `size` when none).
int first_stale_in_levels(const AgentState& agent, long long since, bool bid_warping) {
  const AgentIndex i = agent.self();
  const int size = static_cast<int>(agent.bundle().size());
  const std::vector<TaskIndex>& bundle = agent.bundle();
  int first_stale = size;
  for (long long e = std::max(since, agent.log_begin()); e < agent.events(); ++e) {
    const TaskIndex j = agent.logged(e);
    if (agent.z()[j] == i) continue;  // in the bundle
    const AgentIndex zj = agent.z()[j];
    const double yj = agent.y()[j];
    for (int n = 0; n < first_stale; ++n) {
      const std::vector<Candidate>& level = agent.levels[static_cast<std::size_t>(n)];
      const auto it = std::lower_bound(level.begin(), level.end(), j,
                                       [](const Candidate& c, TaskIndex t) { return c.task < t; });
      // Not possible at depth n: nor at any deeper one (each level is
      // computed from the tasks of the level above only).
      if (it == level.end() || it->task != j) break;
      const double c = it->score;
      const double chosen = agent.bundle_scores()[static_cast<std::size_t>(n)];
      if (!(c > chosen || (c == chosen && j < bundle[static_cast<std::size_t>(n)]))) continue;
      const double bid = (bid_warping && n > 0)
                             ? std::min(c, agent.bundle_bids()[static_cast<std::size_t>(n - 1)])
                             : c;
      if (bid > 0.0 && beats(bid, i, yj, zj)) {
        first_stale = n;
        break;
      }
    }
    if (first_stale == 0) break;
  }
  return first_stale;
}

/// The same with the lazy cache: its records give c_ij exactly at the depths
/// they were computed for and an upper bound at deeper ones; only a bound
/// that could still beat the choice at depth n is made exact, on the prefix
/// path of length n.
int first_stale_lazily(AgentState& agent, long long since, bool bid_warping) {
  const AgentIndex i = agent.self();
  const int size = static_cast<int>(agent.bundle().size());
  const std::vector<TaskIndex>& bundle = agent.bundle();
  const LazyBids& bids = *agent.lazy_bids;
  std::vector<LazyBids::Record> history;
  int first_stale = size;
  for (long long e = std::max(since, agent.log_begin()); e < agent.events(); ++e) {
    const TaskIndex j = agent.logged(e);
    if (agent.z()[j] == i) continue;  // in the bundle
    const AgentIndex zj = agent.z()[j];
    const double yj = agent.y()[j];
    // Its largest bound does not win (the usual case: another agent's
    // higher bid just arrived): no depth can make it the pick.
    const double top = bids.bound0(j);
    if (!(top > 0.0 && beats(top, i, yj, zj))) continue;
    bids.history(j, history);
    std::size_t r = 0;
    for (int n = 0; n < first_stale && !history.empty(); ++n) {
      while (r + 1 < history.size() && history[r + 1].depth <= n) ++r;
      const LazyBids::Record& rec = history[r];
      // Not possible at depth n: nor at any deeper one.
      if (!rec.alive()) break;
      const double chosen = agent.bundle_scores()[static_cast<std::size_t>(n)];
      const bool capped = bid_warping && n > 0;
      const LazyBids::BidRule rule{
          .capped = capped, .cap = capped ? agent.bundle_bids()[static_cast<std::size_t>(n - 1)] : 0.0};
      double c = rec.score;
      if (rec.depth != n) {
        // An upper bound: decide on it when it already rules j out.
        if (!may_exceed(c, chosen)) continue;
        const double bound_bid = rule.bid(c);
        if (!(bound_bid > 0.0 && beats(bound_bid, i, yj, zj))) continue;
        const scoring::Insertion exact = agent.prefix_path(n).best_insertion(j);
        if (!exact.feasible() || !(exact.marginal > 0.0)) break;
        c = exact.marginal;
      }
      if (!(c > chosen || (c == chosen && j < bundle[static_cast<std::size_t>(n)]))) continue;
      const double bid = rule.bid(c);
      if (bid > 0.0 && beats(bid, i, yj, zj)) {
        first_stale = n;
        break;
      }
    }
    if (first_stale == 0) break;
  }
  return first_stale;
}

}  // namespace

int release_stale(AgentState& agent, long long since, bool bid_warping) {
  const int size = static_cast<int>(agent.bundle().size());
  if (size == 0) return 0;
  const int first_stale = agent.lazy_bids ? first_stale_lazily(agent, since, bid_warping)
                                          : first_stale_in_levels(agent, since, bid_warping);
  if (first_stale == size) return 0;
  const std::vector<TaskIndex>& bundle = agent.bundle();
  for (int n = first_stale; n < size; ++n) agent.set_belief(bundle[static_cast<std::size_t>(n)], kNone, 0.0);
  agent.truncate_bundle(first_stale);
  return size - first_stale;
}

}  // namespace teamtask::cbba
