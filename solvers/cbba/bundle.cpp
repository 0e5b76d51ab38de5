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
  auto keep = [&](TaskIndex j, const scoring::Insertion& ins) {
    if (!ins.feasible()) return;  // windows only shrink: never feasible again
    if (diminishing && !(ins.marginal > 0.0)) return;  // never > 0 again
    out.push_back({.task = j, .position = ins.position, .score = ins.marginal});
  };
  if (d == 0) {
    const AgentIndex i = agent.self();
    for (TaskIndex j = 0; j < problem.num_tasks(); ++j) {
      if (problem.compatible(i, j)) keep(j, path.best_insertion(j));
    }
  } else {
    // The prefix of length d is the prefix of length d-1 plus b_id inserted
    // at a known gap: refresh_after_insert updates each cached best
    // insertion in O(1) (unless its best gap was the one split), exactly
    // equal to a fresh best_insertion.
    const auto prev = static_cast<std::size_t>(d - 1);
    const TaskIndex added = agent.bundle()[prev];
    const int inserted_at = agent.bundle_positions()[prev];
    const std::vector<Candidate>& above = agent.levels[prev];
    out.reserve(above.size());
    for (const Candidate& c : above) {
      if (c.task == added) continue;
      const scoring::Insertion before{.position = c.position, .time = 0.0, .marginal = c.score};
      keep(c.task, path.refresh_after_insert(c.task, before, inserted_at));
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
    int best_position = kNone;
    double best_score = 0.0;
    double best_bid = 0.0;
    for (const Candidate& c : agent.levels[static_cast<std::size_t>(d)]) {
      const double bid = (bid_warping && d > 0) ? std::min(c.score, cap) : c.score;
      if (!(bid > 0.0) || !beats(bid, i, y[c.task], z[c.task])) continue;
      if (best == kNone || c.score > best_score) {
        best = c.task;
        best_position = c.position;
        best_score = c.score;
        best_bid = bid;
      }
    }
    if (best == kNone) break;
    const scoring::Insertion ins = agent.path().gap_insertion(best, best_position);
    assert(ins.feasible() && ins.marginal == best_score);
    assert(agent.path().best_insertion(best).position == best_position);
    agent.push_bundle(best, best_score, best_bid, ins.position, ins.time);
    agent.set_belief(best, i, best_bid);
    ++added;
  }
  return added;
}

}  // namespace teamtask::cbba
