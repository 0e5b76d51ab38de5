#include "solvers/cbba/bundle.hpp"

#include <algorithm>
#include <cassert>

#include "solvers/cbba/bid_rule.hpp"

namespace teamtask::cbba {

void compute_level(const Problem& problem, AgentState& agent, int d) {
  assert(static_cast<int>(agent.bundle().size()) == d);
  const bool diminishing = problem.fuel_model() == FuelModel::constant;
  const scoring::PathState& path = agent.path();
  std::vector<Candidate>& out = agent.levels[static_cast<std::size_t>(d)];
  out.clear();
  auto consider = [&](TaskIndex j) {
    const scoring::Insertion ins = path.best_insertion(j);
    if (!ins.feasible()) return;  // windows only shrink: never feasible again
    if (diminishing && !(ins.marginal > 0.0)) return;  // never > 0 again
    out.push_back({.task = j, .score = ins.marginal});
  };
  if (d == 0) {
    const AgentIndex i = agent.self();
    for (TaskIndex j = 0; j < problem.num_tasks(); ++j) {
      if (problem.compatible(i, j)) consider(j);
    }
  } else {
    const TaskIndex added = agent.bundle()[static_cast<std::size_t>(d - 1)];
    for (const Candidate& c : agent.levels[static_cast<std::size_t>(d - 1)]) {
      if (c.task != added) consider(c.task);
    }
  }
  agent.valid_levels = d + 1;
}

int build_bundle(const Problem& problem, AgentState& agent, bool bid_warping) {
  const AgentIndex i = agent.self();
  const int max_bundle = problem.max_bundle();
  const std::vector<AgentIndex>& z = agent.z();
  const std::vector<double>& y = agent.y();
  int added = 0;
  while (static_cast<int>(agent.bundle().size()) < max_bundle) {
    const int d = static_cast<int>(agent.bundle().size());
    if (agent.valid_levels <= d) compute_level(problem, agent, d);
    const double cap = (bid_warping && d > 0) ? agent.bundle_bids().back() : 0.0;
    // eq. 2.4: highest c_ij among winnable tasks, lowest task on ties
    // (candidates are in ascending task order, so '>' keeps the first).
    TaskIndex best = kNone;
    double best_score = 0.0;
    double best_bid = 0.0;
    for (const Candidate& c : agent.levels[static_cast<std::size_t>(d)]) {
      const double bid = (bid_warping && d > 0) ? std::min(c.score, cap) : c.score;
      if (!(bid > 0.0) || !beats(bid, i, y[c.task], z[c.task])) continue;
      if (best == kNone || c.score > best_score) {
        best = c.task;
        best_score = c.score;
        best_bid = bid;
      }
    }
    if (best == kNone) break;
    const scoring::Insertion ins = agent.path().best_insertion(best);
    assert(ins.feasible() && ins.marginal == best_score);
    agent.push_bundle(best, best_score, best_bid, ins.position, ins.time);
    agent.set_belief(best, i, best_bid);
    ++added;
  }
  return added;
}

}  // namespace teamtask::cbba
