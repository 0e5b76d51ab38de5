#pragma once
// An independent transcription of docs/spec.md §4 for tests: the intercept
// by bisection on "the target is within reach" (never the engine's closed
// form), feasibility of fixed times, and the `path` fuel distance. Only for
// unrounded instances (moving targets refuse rounding).

#include <cmath>
#include <span>
#include <vector>

#include "model/problem.hpp"

namespace teamtask::testing::reference {

inline Point velocity(const Problem& p, TaskIndex j) { return p.task(j).vel.value_or(Point{0, 0, 0}); }

inline Point position(const Problem& p, TaskIndex j, double t) {
  const Point v = velocity(p, j);
  const Point& x = p.task(j).pos;
  return {x.x + t * v.x, x.y + t * v.y, x.z + t * v.z};
}

inline double length(const Point& a, const Point& b) {
  return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) + (a.z - b.z) * (a.z - b.z));
}

inline double speed(const Problem& p, TaskIndex j) { return length(velocity(p, j), {0, 0, 0}); }

/// Earliest time an agent of speed s leaving q at t0 is where target j is.
inline double meet(const Problem& p, double s, const Point& q, double t0, TaskIndex j) {
  auto within = [&](double t) { return length(position(p, j, t), q) <= s * (t - t0); };
  if (within(t0)) return t0;
  double span = 1.0;
  while (!within(t0 + span)) span *= 2.0;
  double lo = t0, hi = t0 + span;
  for (int it = 0; it < 200 && hi - lo > 1e-12 * std::max(1.0, hi); ++it) {
    const double mid = 0.5 * (lo + hi);
    (within(mid) ? hi : lo) = mid;
  }
  return hi;
}

inline double meet_point(double s, const Point& q, double t0, const Point& at) {
  return t0 + length(q, at) / s;
}

/// Do the times respect docs/spec.md §2/§4 for agent i (tolerance 1e-6 plus slack)?
inline bool times_ok(const Problem& p, AgentIndex i, std::span<const TaskIndex> path,
                     std::span<const double> times, double slack = 1e-7) {
  const Agent& a = p.agent(i);
  const double tol = kTimeTolerance + slack;
  double ready = a.avail;
  Point at = a.start;
  for (std::size_t k = 0; k < path.size(); ++k) {
    const Task& t = p.task(path[k]);
    if (times[k] + tol < meet(p, a.velocity, at, ready, path[k])) return false;
    if (times[k] < t.start - tol || times[k] > t.end + tol) return false;
    ready = times[k] + t.duration;
    at = position(p, path[k], ready);
  }
  return !a.return_by || path.empty() || meet_point(a.velocity, at, ready, a.home()) <= *a.return_by + tol;
}

/// `path` fuel distance: legs to each intercept, shadowing up to the start,
/// following during the duration, the return leg when return_by is set.
inline double flown(const Problem& p, AgentIndex i, std::span<const TaskIndex> path, std::span<const double> times) {
  const Agent& a = p.agent(i);
  double total = 0.0;
  double ready = a.avail;
  Point at = a.start;
  for (std::size_t k = 0; k < path.size(); ++k) {
    const TaskIndex j = path[k];
    const double met = meet(p, a.velocity, at, ready, j);
    total += length(at, position(p, j, met)) + speed(p, j) * std::max(0.0, times[k] - met) +
             speed(p, j) * p.task(j).duration;
    ready = times[k] + p.task(j).duration;
    at = position(p, j, ready);
  }
  if (a.return_by && !path.empty()) total += length(at, a.home());
  return total;
}

}  // namespace teamtask::testing::reference
