#include "moving_oracle.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>

#include "oracle_timing.hpp"

namespace teamtask::testing::moving {
namespace {

constexpr double kTol = 1e-6;

Point at(const Task& t, double time) {
  if (!t.vel) return t.pos;
  return {t.pos.x + time * t.vel->x, t.pos.y + time * t.vel->y, t.pos.z + time * t.vel->z};
}

double dist(const Point& a, const Point& b) {
  return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) + (a.z - b.z) * (a.z - b.z));
}

/// Smallest t in [lo, +inf) with f(t) >= 0 for an increasing f with f(lo) <= 0.
double first_root(const std::function<double(double)>& f, double lo) {
  if (f(lo) >= 0.0) return lo;
  double step = 1.0;
  while (f(lo + step) < 0.0) step *= 2.0;
  double a = lo, b = lo + step;
  for (int k = 0; k < 200 && b - a > 0.0; ++k) {
    const double m = 0.5 * (a + b);
    if (m <= a || m >= b) break;
    (f(m) >= 0.0 ? b : a) = m;
  }
  return b;
}

Point home(const Agent& a) { return a.return_to ? *a.return_to : a.start; }

double home_time(const Problem& p, const Agent& a, TaskIndex last, double tau) {
  const Task& t = p.task(last);
  return tau + t.duration + dist(at(t, tau + t.duration), home(a)) / a.velocity;
}

}  // namespace

bool may_serve(const Problem& p, AgentIndex i, TaskIndex j) {
  const Task& t = p.task(j);
  const double v2 = t.vel ? t.vel->x * t.vel->x + t.vel->y * t.vel->y + t.vel->z * t.vel->z : 0.0;
  const double s = p.agent(i).velocity;
  return p.type_compatible(i, j) && s * s > v2;
}

double intercept(const Problem& p, TaskIndex j, const Point& q, double t0, double s) {
  const Task& t = p.task(j);
  return first_root([&](double time) { return s * (time - t0) - dist(at(t, time), q); }, t0);
}

std::optional<std::vector<double>> earliest_times(const Problem& p, AgentIndex i, const std::vector<TaskIndex>& order) {
  const Agent& a = p.agent(i);
  std::vector<double> times;
  Point q = a.start;
  double ready = a.avail;
  for (const TaskIndex j : order) {
    const Task& t = p.task(j);
    const double tau = std::max(t.start, intercept(p, j, q, ready, a.velocity));
    if (tau > t.end + kTol) return std::nullopt;
    times.push_back(tau);
    ready = tau + t.duration;
    q = at(t, ready);
  }
  if (a.return_by && !order.empty() && home_time(p, a, order.back(), times.back()) > *a.return_by + kTol) {
    return std::nullopt;
  }
  return times;
}

std::optional<double> single_task_best(const Problem& p, AgentIndex i, TaskIndex j) {
  const auto lo = earliest_times(p, i, {j});
  if (!lo) return std::nullopt;
  const Agent& a = p.agent(i);
  const Task& t = p.task(j);
  double hi = t.end;
  if (a.return_by) {
    // home_time is increasing in tau (the agent is faster than the target).
    const double ret = *a.return_by;
    double x = lo->front(), y = t.end;
    if (home_time(p, a, j, y) > ret) {
      for (int k = 0; k < 200; ++k) {
        const double m = 0.5 * (x + y);
        if (m <= x || m >= y) break;
        (home_time(p, a, j, m) <= ret ? x : y) = m;
      }
      hi = x;
    }
  }
  hi = std::max(hi, lo->front());
  const double fuel = a.fuel * dist(a.start, t.pos);
  return std::max(oracle::reward(t, lo->front()), oracle::reward(t, hi)) - fuel;
}

double score(const Problem& p, AgentIndex i, const std::vector<TaskIndex>& order, const std::vector<double>& times) {
  const Agent& a = p.agent(i);
  double total = 0.0;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const Task& t = p.task(order[k]);
    total += oracle::reward(t, times[k]) - a.fuel * dist(a.start, t.pos);
  }
  return total;
}

double brute_force(const Problem& p, bool single) {
  const int na = p.num_agents();
  const int nt = p.num_tasks();
  const auto masks = std::size_t{1} << nt;
  // best[i][mask]: agent i's best score over orders of the task set `mask`.
  std::vector<std::vector<double>> best(static_cast<std::size_t>(na), std::vector<double>(masks, -1e300));
  for (AgentIndex i = 0; i < na; ++i) {
    auto& b = best[static_cast<std::size_t>(i)];
    b[0] = 0.0;
    for (std::size_t mask = 1; mask < masks; ++mask) {
      std::vector<TaskIndex> order;
      bool ok = true;
      for (TaskIndex j = 0; j < nt; ++j) {
        if ((mask >> j) & 1U) {
          order.push_back(j);
          ok = ok && may_serve(p, i, j);
        }
      }
      if (!ok || static_cast<int>(order.size()) > p.max_bundle()) continue;
      if (single) {
        if (const auto v = single_task_best(p, i, order.front())) b[mask] = *v;
        continue;
      }
      do {
        if (const auto times = earliest_times(p, i, order)) b[mask] = std::max(b[mask], score(p, i, order, *times));
      } while (std::next_permutation(order.begin(), order.end()));
    }
  }
  // Disjoint sets over the agents.
  std::vector<double> acc(masks, -1e300);
  acc[0] = 0.0;
  for (AgentIndex i = 0; i < na; ++i) {
    std::vector<double> next = acc;
    for (std::size_t used = 0; used < masks; ++used) {
      if (acc[used] <= -1e299) continue;
      const std::size_t free = (masks - 1) & ~used;
      for (std::size_t sub = free; sub != 0; sub = (sub - 1) & free) {
        const double v = best[static_cast<std::size_t>(i)][sub];
        if (v > -1e299) next[used | sub] = std::max(next[used | sub], acc[used] + v);
      }
    }
    acc = std::move(next);
  }
  return *std::max_element(acc.begin(), acc.end());
}

std::string check(const Problem& p, const Solution& s) {
  std::ostringstream why;
  double total = 0.0;
  for (AgentIndex i = 0; i < static_cast<AgentIndex>(s.plans.size()); ++i) {
    const AgentPlan& plan = s.plans[static_cast<std::size_t>(i)];
    const Agent& a = p.agent(i);
    Point q = a.start;
    double ready = a.avail;
    for (std::size_t k = 0; k < plan.path.size(); ++k) {
      const TaskIndex j = plan.path[k];
      const Task& t = p.task(j);
      const double tau = plan.times[k];
      const double meet = intercept(p, j, q, ready, a.velocity);
      if (!may_serve(p, i, j) || tau < meet - kTol || tau < t.start - kTol || tau > t.end + kTol) {
        why << "agent " << a.id << " task " << t.id << " at " << tau << " (intercept " << meet << ")";
        return why.str();
      }
      ready = tau + t.duration;
      q = at(t, ready);
    }
    if (a.return_by && !plan.path.empty() && home_time(p, a, plan.path.back(), plan.times.back()) > *a.return_by + kTol) {
      why << "agent " << a.id << " home late";
      return why.str();
    }
    total += score(p, i, plan.path, plan.times);
  }
  if (std::abs(total - s.objective) > 1e-6 * std::max(1.0, std::abs(total))) {
    why << "objective " << s.objective << " but the plans score " << total;
  }
  return why.str();
}

}  // namespace teamtask::testing::moving
