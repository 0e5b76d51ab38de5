// The path audit of `verify --timing` (docs/timing.md, "The audit"): for
// every path, the reward at its times as given against the best times of the
// same order, computed here from docs/spec.md §2 alone (no code shared with timing/
// or scoring/). The best times are
//  - the earliest times, proved optimal, when every reward of the order is
//    non-increasing on its window (docs/spec.md §2);
//  - otherwise the best grid point of a dynamic programme over `samples`
//    evenly spaced times per position (a feasible schedule, so a lower bound
//    of the optimum; never below the given times, which are kept when better).

#include <algorithm>
#include <cmath>
#include <vector>

#include "verify/detail.hpp"
#include "verify/timing.hpp"

namespace teamtask::verify {
namespace {
using detail::travel;

/// The feasible range [lo_k, hi_k] of every position of an order, in exact
/// arithmetic (no tolerance), and the separations gap_k = duration_k +
/// travel(k, k+1): t_{k+1} >= t_k + gap_k. A leg that involves a moving
/// target (docs/spec.md §4) has no constant separation: next(k, t) is the
/// earliest start of k+1 after k starts at t (non-decreasing in t, FIFO),
/// and hi_k is found by bisection on it.
struct Chain {
  const Agent* agent = nullptr;
  std::vector<const Task*> tasks;
  std::vector<double> lo, hi, gap;
  std::vector<char> moving_leg;  ///< per k < m-1: the leg k -> k+1 involves a moving target
  bool feasible = true;  ///< false: the order fits only within the time tolerance

  /// Earliest arrival at position k+1 when position k starts at t.
  double next(const Problem& problem, std::size_t k, double t) const {
    if (moving_leg[k] == 0) return t + gap[k];
    const double leave = t + tasks[k]->duration;
    const Point from = detail::where(*tasks[k], leave);
    const Task& to = *tasks[k + 1];
    return detail::moving(to) ? detail::meet(*agent, from, leave, to) : leave + travel(problem, *agent, from, to.pos);
  }
};

/// The largest t in [lo, hi] with arrive(t) <= limit (arrive non-decreasing),
/// or lo - 1 when even lo arrives too late.
template <class Arrive>
double latest_with(double lo, double hi, double limit, const Arrive& arrive) {
  if (!(arrive(lo) <= limit)) return lo - 1.0;
  if (arrive(hi) <= limit) return hi;
  for (int it = 0; it < 200 && lo < hi; ++it) {
    const double mid = lo + (hi - lo) / 2.0;
    if (mid <= lo || mid >= hi) break;
    (arrive(mid) <= limit ? lo : hi) = mid;
  }
  return lo;
}

Chain make_chain(const Problem& problem, const Agent& agent, const AgentRecord& a) {
  Chain c;
  c.agent = &agent;
  const std::size_t m = a.path.size();
  for (const int id : a.path) c.tasks.push_back(&problem.task(problem.task_index(id)));
  c.lo.resize(m);
  c.hi.resize(m);
  c.gap.resize(m, 0.0);
  c.moving_leg.resize(m, 0);
  for (std::size_t k = 0; k + 1 < m; ++k) {
    c.moving_leg[k] = detail::moving(*c.tasks[k]) || detail::moving(*c.tasks[k + 1]) ? 1 : 0;
    if (c.moving_leg[k] == 0) {
      c.gap[k] = c.tasks[k]->duration + travel(problem, agent, c.tasks[k]->pos, c.tasks[k + 1]->pos);
    }
  }
  for (std::size_t k = 0; k < m; ++k) {
    double ready = 0.0;
    if (k > 0) {
      ready = c.next(problem, k - 1, c.lo[k - 1]);
    } else if (detail::moving(*c.tasks[0])) {
      ready = detail::meet(agent, agent.start, agent.avail, *c.tasks[0]);
    } else {
      ready = agent.avail + travel(problem, agent, agent.start, c.tasks[0]->pos);
    }
    c.lo[k] = std::max(c.tasks[k]->start, ready);
  }
  for (std::size_t k = m; k-- > 0;) {
    double latest = c.tasks[k]->end;
    if (k + 1 < m) {
      if (c.moving_leg[k] == 0) {
        latest = std::min(latest, c.hi[k + 1] - c.gap[k]);
      } else if (c.lo[k] <= latest) {
        latest = latest_with(c.lo[k], latest, c.hi[k + 1], [&](double t) { return c.next(problem, k, t); });
      }
    } else if (agent.return_by) {
      const Task& last = *c.tasks[k];
      if (!detail::moving(last)) {
        latest = std::min(latest, *agent.return_by - last.duration - travel(problem, agent, last.pos, agent.home()));
      } else if (c.lo[k] <= latest) {
        latest = latest_with(c.lo[k], latest, *agent.return_by, [&](double t) {
          const double leave = t + last.duration;
          return leave + travel(problem, agent, detail::where(last, leave), agent.home());
        });
      }
    }
    c.hi[k] = latest;
  }
  for (std::size_t k = 0; k < m; ++k) c.feasible = c.feasible && c.lo[k] <= c.hi[k];
  return c;
}

/// The best total reward over schedules whose position k starts at one of
/// `samples` + 1 evenly spaced times of [lo_k, hi_k].
double grid_optimum(const Problem& problem, const Chain& c, int samples) {
  const std::size_t m = c.tasks.size();
  const auto points = static_cast<std::size_t>(samples) + 1;
  auto at = [&](std::size_t k, std::size_t s) {
    if (s + 1 == points) return c.hi[k];
    return c.lo[k] + (c.hi[k] - c.lo[k]) * static_cast<double>(s) / static_cast<double>(samples);
  };
  std::vector<double> best(points);  // best reward of positions 0..k with k at point s
  for (std::size_t s = 0; s < points; ++s) best[s] = detail::reward(*c.tasks[0], at(0, s));
  std::vector<double> next(points);
  for (std::size_t k = 1; k < m; ++k) {
    // Running maximum over the points of k-1 from which point s of k is
    // reached (arrival is non-decreasing in the start, FIFO); point 0 of k-1
    // always reaches it (lo_k >= next(k-1, lo_{k-1})).
    std::size_t r = 0;
    double prefix = best[0];
    for (std::size_t s = 0; s < points; ++s) {
      const double t = at(k, s);
      while (r + 1 < points && c.next(problem, k - 1, at(k - 1, r + 1)) <= t) prefix = std::max(prefix, best[++r]);
      next[s] = detail::reward(*c.tasks[k], t) + prefix;
    }
    best.swap(next);
  }
  return *std::max_element(best.begin(), best.end());
}

}  // namespace

PathAudit audit_paths(const Problem& problem, const SolutionRecord& solution,
                      const TimingAuditOptions& options) {
  PathAudit audit;
  for (const AgentRecord& a : solution.agents) {
    if (a.path.empty()) continue;
    const Agent& agent = problem.agent(problem.agent_index(a.id));
    const Chain chain = make_chain(problem, agent, a);
    double given = 0.0;
    for (std::size_t k = 0; k < a.path.size(); ++k) given += detail::reward(*chain.tasks[k], a.times[k]);
    double best = given;
    bool proved = false;
    if (chain.feasible) {
      proved = std::all_of(chain.tasks.begin(), chain.tasks.end(),
                           [](const Task* t) { return reward_non_increasing(*t); });
      double optimum = 0.0;
      if (proved) {
        for (std::size_t k = 0; k < a.path.size(); ++k) optimum += detail::reward(*chain.tasks[k], chain.lo[k]);
      } else {
        optimum = grid_optimum(problem, chain, std::max(2, options.samples));
      }
      if (proved && given > optimum + options.tolerance * std::max(1.0, std::fabs(optimum)) &&
          !audit.violation) {
        audit.violation = Violation{
            ViolationKind::path_above_optimum,
            detail::subject(a.id) + ": reward " + detail::num(given) + " at the given times exceeds " +
                "the proved optimum " + detail::num(optimum) + " of its order (earliest times; every " +
                "reward non-increasing)"};
      }
      best = std::max(given, optimum);
    }
    ++audit.paths;
    if (proved) ++audit.proved;
    audit.given += given;
    audit.best += best;
    // Gains within the tolerance are rounding, not a better schedule.
    const double gain = best - given;
    if (gain > options.tolerance * std::max(1.0, std::fabs(best)) && gain > audit.worst_gain) {
      audit.worst_gain = gain;
      audit.worst_agent = a.id;
    }
  }
  return audit;
}

}  // namespace teamtask::verify
