#include "solvers/cbba/bundle.hpp"

#include <algorithm>
#include <cassert>
#include <limits>
#include <span>

#include "solvers/cbba/bid_rule.hpp"

namespace teamtask::cbba {

namespace {

/// One feasible gap of a task: its position and marginal score.
struct Gap {
  int position;
  double score;
};

/// docs/spec.md §3 order of insertions: higher marginal first, smallest position on ties.
bool ahead(const Gap& a, const Gap& b) {
  return a.score > b.score || (a.score == b.score && a.position < b.position);
}

/// Stores the best two of `gaps` (sorted, `count` of them, all certain) into
/// c; `complete`: no feasible gap other than those `count`.
void store(Candidate& c, const Gap* gaps, int count, bool complete) {
  c.position = gaps[0].position;
  c.score = gaps[0].score;
  if (count >= 2) {
    c.second_position = gaps[1].position;
    c.second_score = gaps[1].score;
    c.complete = complete;
  } else {
    c.second_position = kNone;
    c.second_score = 0.0;
    c.complete = complete;
  }
}

/// Inserts g into the sorted array gaps[0..count) (room for one more).
void insert_sorted(Gap* gaps, int& count, const Gap& g) {
  int n = count++;
  while (n > 0 && ahead(g, gaps[n - 1])) {
    gaps[n] = gaps[n - 1];
    --n;
  }
  gaps[n] = g;
}

/// Scans every gap of the path: the best two feasible ones of task c.task.
/// Returns false when no gap is feasible.
bool scan(const scoring::PathState& path, Candidate& c) {
  Gap top[3];
  int count = 0;
  bool complete = true;
  for (int n = 0; n <= path.size(); ++n) {
    const scoring::Insertion here = path.gap_insertion(c.task, n);
    if (!here.feasible()) continue;
    insert_sorted(top, count, {here.position, here.marginal});
    if (count == 3) {
      count = 2;
      complete = false;
    }
  }
  if (count == 0) return false;
  store(c, top, count, complete);
  return true;
}

/// The best (and, when known, second) insertion of c.task into the prefix
/// after the insert of one task at gap `split`: the gaps other than the split
/// one are unchanged (times never move; shifted by one after it), the split
/// one is replaced by gaps split and split + 1. Exactly what a fresh scan of
/// all gaps gives for the best; only falls back to a scan when the unchanged
/// gaps' best is no longer known. Returns false when no gap is feasible.
bool refresh(const scoring::PathState& path, const bool (&fits)[2], Candidate& c, int split) {
  Gap merged[4];
  int count = 0;
  auto keep_old = [&](int position, double score) {
    if (position == kNone || position == split) return;
    merged[count++] = {position > split ? position + 1 : position, score};
  };
  keep_old(c.position, c.score);
  keep_old(c.second_position, c.second_score);
  const bool complete = c.complete;
  const int known = count;  // best gaps of the unchanged ones, in order
  if (known == 0 && !complete) return scan(path, c);
  // Unknown unchanged gaps rank after merged[known - 1]: what ranks ahead of
  // it (or is it) is certain.
  const Gap last_known = known > 0 ? merged[known - 1] : Gap{kNone, 0.0};
  for (int k = 0; k < 2; ++k) {
    if (!fits[k]) continue;
    const scoring::Insertion here = path.gap_insertion(c.task, split + k);
    if (here.feasible()) insert_sorted(merged, count, {here.position, here.marginal});
  }
  if (count == 0) return false;
  int certain = count;
  if (!complete) {
    certain = 0;
    while (merged[certain].position != last_known.position) ++certain;
    ++certain;
  }
  store(c, merged, std::min(certain, 2), complete && count <= 2);
  return true;
}

/// A task no gap of the prefix can take (kept only when legs may break the
/// triangle inequality): no best, nothing unknown below it.
Candidate infeasible(TaskIndex j) {
  return Candidate{.task = j,
                   .position = kNone,
                   .score = -std::numeric_limits<double>::infinity(),
                   .second_position = kNone,
                   .second_score = 0.0,
                   .complete = true};
}

}  // namespace

bool legs_obey_triangle_inequality(const Problem& problem) {
  return problem.data().distance.round == Rounding::none;
}

int bundle_capacity(const Problem& problem) { return std::min(problem.max_bundle(), problem.num_tasks()); }

void compute_level(const Problem& problem, AgentState& agent, int d) {
  assert(static_cast<int>(agent.bundle().size()) == d);
  // With the triangle inequality an infeasible task never becomes feasible
  // again (windows only shrink) and, under the constant model, a score <= 0
  // never becomes > 0 again, so both are dropped for good. Without it (rounded
  // legs) neither holds: every compatible task is kept at every level, the
  // infeasible ones as `infeasible(j)` (refresh then looks at the new gaps).
  const bool keep_all = !legs_obey_triangle_inequality(problem);
  const bool diminishing = problem.fuel_model() == FuelModel::constant;
  const scoring::PathState& path = agent.path();
  std::vector<Candidate>& out = agent.levels[static_cast<std::size_t>(d)];
  out.clear();
  auto worth_keeping = [&](const Candidate& c) { return keep_all || !diminishing || c.score > 0.0; };
  if (d == 0) {
    const AgentIndex i = agent.self();
    for (TaskIndex j = 0; j < problem.num_tasks(); ++j) {
      if (!problem.compatible(i, j)) continue;
      Candidate c{.task = j, .position = kNone, .score = 0.0};
      if (scan(path, c)) {
        if (worth_keeping(c)) out.push_back(c);
      } else if (keep_all) {
        out.push_back(infeasible(j));
      }
    }
  } else {
    // The prefix of length d is the prefix of length d-1 plus b_id inserted
    // at a known gap: refresh updates each cached best insertion from the
    // two new gaps and the cached runner-up, exactly equal to a fresh
    // best_insertion (asserted in debug builds).
    const auto prev = static_cast<std::size_t>(d - 1);
    const TaskIndex added = agent.bundle()[prev];
    const int inserted_at = agent.bundle_positions()[prev];
    const std::vector<Candidate>& above = agent.levels[prev];
    out.reserve(above.size());
    for (const Candidate& old : above) {
      if (old.task == added) continue;
      const bool fits[2] = {path.may_fit(old.task, inserted_at),
                            path.may_fit(old.task, inserted_at + 1)};
      Candidate c = old;
      if (!fits[0] && !fits[1] && old.position != inserted_at && old.second_position != inserted_at) {
        // Neither new gap can take the task and the cached gaps survive:
        // same insertions, shifted past the split gap.
        if (c.position > inserted_at) ++c.position;
        if (c.second_position > inserted_at) ++c.second_position;
        out.push_back(c);
        continue;
      }
      if (!refresh(path, fits, c, inserted_at)) {
        if (keep_all) out.push_back(infeasible(old.task));
        continue;
      }
      assert(path.best_insertion(c.task).position == c.position &&
             path.best_insertion(c.task).marginal == c.score);
      if (worth_keeping(c)) out.push_back(c);
    }
  }
  agent.valid_levels = d + 1;
}

namespace {

/// build_bundle with the lazy cache (`constant` fuel, lazy_bids.hpp).
int build_lazily(const Problem& problem, AgentState& agent, bool bid_warping) {
  LazyBids& bids = *agent.lazy_bids;
  if (!bids.started()) bids.start(agent.path());
  const AgentIndex i = agent.self();
  const int max_bundle = bundle_capacity(problem);
  int added = 0;
  while (static_cast<int>(agent.bundle().size()) < max_bundle) {
    const bool capped = bid_warping && !agent.bundle().empty();
    const LazyBids::BidRule rule{.capped = capped, .cap = capped ? agent.bundle_bids().back() : 0.0};
    const LazyBids::Pick pick = bids.select(agent.path(), agent.z(), agent.y(), rule);
    if (pick.task == kNone) break;
    const scoring::Insertion ins = agent.path().gap_insertion(pick.task, pick.position);
    assert(ins.feasible() && ins.marginal == pick.score);
    assert(agent.path().best_insertion(pick.task).position == pick.position);
    bids.take(pick.task);
    agent.push_bundle(pick.task, pick.score, pick.bid, ins.position, ins.time);
    agent.set_belief(pick.task, i, pick.bid);
    ++added;
  }
  return added;
}

}  // namespace

int build_bundle(const Problem& problem, AgentState& agent, bool bid_warping) {
  if (agent.lazy_bids) return build_lazily(problem, agent, bid_warping);
  const AgentIndex i = agent.self();
  const int max_bundle = bundle_capacity(problem);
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
