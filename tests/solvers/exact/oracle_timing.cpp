#include "oracle_timing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace teamtask::testing::oracle {
namespace {

constexpr double kSlack = 1e-6;  // docs/scoring.md: tolerance on each time inequality
constexpr double kEps = 1e-9;    // rounding of the candidate times' sums (far below kSlack)

double shape(ScoreFunction::Shape s, double x) {
  return s == ScoreFunction::Shape::gaussian ? std::exp(-0.5 * x * x) : std::max(0.0, 1.0 - std::fabs(x));
}

/// Linear interpolation through the points, constant beyond the first and last.
double through(const std::vector<ScorePoint>& pts, double t) {
  if (t <= pts.front().t) return pts.front().r;
  for (std::size_t k = 1; k < pts.size(); ++k) {
    if (t <= pts[k].t) {
      const ScorePoint& a = pts[k - 1];
      const ScorePoint& b = pts[k];
      return a.r + (b.r - a.r) * ((t - a.t) / (b.t - a.t));
    }
  }
  return pts.back().r;
}

/// Times where c_j may change slope (a superset is harmless).
std::vector<double> kinks(const Task& task) {
  const ScoreFunction& f = task.score;
  std::vector<double> out;
  switch (f.kind) {
    case ScoreFunction::Kind::exponential: break;
    case ScoreFunction::Kind::linear:
      if (f.slope != 0.0) out.push_back(task.start + task.value / f.slope);
      break;
    case ScoreFunction::Kind::revisit:
      for (const ScorePeak& q : f.peaks) {
        out.push_back(q.time - q.width);
        out.push_back(q.time);
        out.push_back(q.time + q.width);
      }
      break;
    case ScoreFunction::Kind::piecewise:
      for (const ScorePoint& q : f.points) out.push_back(q.t);
      break;
  }
  return out;
}

double travel(const Problem& p, const Agent& a, const Point& from, const Point& to) {
  return p.distance(from, to) / a.velocity;
}

/// Exact best times of a feasible order with piecewise-linear rewards
/// (vertex candidates + dynamic programme, see the header).
Timed vertex_times(const Problem& p, AgentIndex i, std::span<const TaskIndex> order,
                   const std::vector<double>& earliest) {
  const Agent& a = p.agent(i);
  const std::size_t m = order.size();
  std::vector<double> upper(m), gap(m > 0 ? m - 1 : 0), prefix(m, 0.0);
  std::vector<std::vector<double>> anchors(m);
  for (std::size_t k = 0; k < m; ++k) {
    const Task& t = p.task(order[k]);
    upper[k] = std::max(t.end, earliest[k]);
    if (k + 1 < m) gap[k] = t.duration + travel(p, a, t.pos, p.task(order[k + 1]).pos);
    if (k > 0) prefix[k] = prefix[k - 1] + gap[k - 1];
    anchors[k] = kinks(t);
    anchors[k].insert(anchors[k].end(), {t.start, t.end, earliest[k]});
  }
  anchors[0].push_back(a.avail + travel(p, a, a.start, p.task(order[0]).pos));
  if (a.return_by) {
    const Task& last = p.task(order[m - 1]);
    const double latest = *a.return_by - last.duration - travel(p, a, last.pos, a.home());
    upper[m - 1] = std::min(upper[m - 1], std::max(latest, earliest[m - 1]));
    anchors[m - 1].push_back(latest);
  }
  for (std::size_t k = 0; k < m; ++k) anchors[k].push_back(upper[k]);
  // Candidate times of position k: every anchor of every position shifted by
  // the separations in between, kept when inside [earliest_k, upper_k].
  std::vector<std::vector<double>> cand(m);
  for (std::size_t k = 0; k < m; ++k) {
    for (std::size_t q = 0; q < m; ++q) {
      for (const double anchor : anchors[q]) {
        const double t = anchor + (prefix[k] - prefix[q]);
        if (t >= earliest[k] - kEps && t <= upper[k] + kEps) {
          cand[k].push_back(std::clamp(t, earliest[k], upper[k]));
        }
      }
    }
    std::sort(cand[k].begin(), cand[k].end());
    cand[k].erase(std::unique(cand[k].begin(), cand[k].end()), cand[k].end());
  }
  constexpr double kNo = -std::numeric_limits<double>::infinity();
  std::vector<std::vector<double>> best(m);
  std::vector<std::vector<int>> parent(m);
  for (std::size_t k = 0; k < m; ++k) {
    const Task& t = p.task(order[k]);
    best[k].assign(cand[k].size(), kNo);
    parent[k].assign(cand[k].size(), -1);
    for (std::size_t c = 0; c < cand[k].size(); ++c) {
      double before = 0.0;
      if (k > 0) {
        before = kNo;
        for (std::size_t d = 0; d < cand[k - 1].size(); ++d) {
          if (best[k - 1][d] > before && cand[k - 1][d] + gap[k - 1] <= cand[k][c] + kEps) {
            before = best[k - 1][d];
            parent[k][c] = static_cast<int>(d);
          }
        }
        if (before == kNo) continue;
      }
      best[k][c] = before + reward(t, cand[k][c]);
    }
  }
  const auto top = std::max_element(best[m - 1].begin(), best[m - 1].end());
  if (top == best[m - 1].end() || *top == kNo) {
    throw std::logic_error("oracle: no candidate schedule for a feasible order (the earliest times are one)");
  }
  Timed out{.times = std::vector<double>(m), .reward = *top};
  int c = static_cast<int>(top - best[m - 1].begin());
  for (std::size_t k = m; k-- > 0;) {
    out.times[k] = cand[k][static_cast<std::size_t>(c)];
    c = parent[k][static_cast<std::size_t>(c)];
  }
  return out;
}

}  // namespace

double reward(const Task& task, double t) {
  const ScoreFunction& f = task.score;
  switch (f.kind) {
    case ScoreFunction::Kind::exponential:
      return task.discount == 0.0 ? task.value : task.value * std::exp(-task.discount * (t - task.start));
    case ScoreFunction::Kind::linear: return std::max(0.0, task.value - f.slope * (t - task.start));
    case ScoreFunction::Kind::revisit: {
      double sum = 0.0;
      for (const ScorePeak& q : f.peaks) sum += q.weight * shape(f.shape, (t - q.time) / q.width);
      return task.value * sum;
    }
    case ScoreFunction::Kind::piecewise: return through(f.points, t);
  }
  throw std::logic_error("oracle: unknown score kind");
}

bool never_increases(const Task& task) {
  const ScoreFunction& f = task.score;
  switch (f.kind) {
    case ScoreFunction::Kind::exponential: return task.discount >= 0.0;
    case ScoreFunction::Kind::linear: return f.slope >= 0.0;
    case ScoreFunction::Kind::revisit:
      // Each peak's shape falls after its time.
      return std::all_of(f.peaks.begin(), f.peaks.end(),
                         [&](const ScorePeak& q) { return q.weight == 0.0 || q.time <= task.start; });
    case ScoreFunction::Kind::piecewise: {
      // Linear between the points: compare the values at start, the points
      // inside the window and end.
      double previous = through(f.points, task.start);
      for (const ScorePoint& q : f.points) {
        if (q.t <= task.start || q.t >= task.end) continue;
        if (q.r > previous) return false;
        previous = q.r;
      }
      return through(f.points, task.end) <= previous;
    }
  }
  return false;
}

bool piecewise_linear(const Task& task) {
  const ScoreFunction& f = task.score;
  switch (f.kind) {
    case ScoreFunction::Kind::exponential: return task.discount == 0.0;
    case ScoreFunction::Kind::linear:
    case ScoreFunction::Kind::piecewise: return true;
    case ScoreFunction::Kind::revisit: return f.shape == ScoreFunction::Shape::triangular;
  }
  return false;
}

std::optional<std::vector<double>> earliest_times(const Problem& p, AgentIndex i, std::span<const TaskIndex> order) {
  const Agent& a = p.agent(i);
  std::vector<double> times;
  double ready = a.avail;  // finish time of the previous task (or availability)
  Point at = a.start;
  for (const TaskIndex j : order) {
    const Task& t = p.task(j);
    const double tau = std::max(t.start, ready + travel(p, a, at, t.pos));
    if (tau > t.end + kSlack) return std::nullopt;
    times.push_back(tau);
    ready = tau + t.duration;
    at = t.pos;
  }
  if (a.return_by && !order.empty() && ready + travel(p, a, at, a.home()) > *a.return_by + kSlack) {
    return std::nullopt;
  }
  return times;
}

double fuel(const Problem& p, AgentIndex i, std::span<const TaskIndex> order) {
  const Agent& a = p.agent(i);
  if (order.empty()) return 0.0;
  double metres = 0.0;
  if (p.fuel_model() == FuelModel::constant) {
    for (const TaskIndex j : order) metres += p.distance(a.start, p.task(j).pos);
  } else {
    Point at = a.start;
    for (const TaskIndex j : order) {
      metres += p.distance(at, p.task(j).pos);
      at = p.task(j).pos;
    }
    if (a.return_by) metres += p.distance(at, a.home());
  }
  return a.fuel * metres;
}

std::optional<Timed> best_times(const Problem& p, AgentIndex i, std::span<const TaskIndex> order) {
  auto earliest = earliest_times(p, i, order);
  if (!earliest) return std::nullopt;
  const auto all = [&](bool (*property)(const Task&)) {
    return std::all_of(order.begin(), order.end(), [&](TaskIndex j) { return property(p.task(j)); });
  };
  if (all(never_increases)) {
    Timed out{.times = std::move(*earliest), .reward = 0.0};
    for (std::size_t k = 0; k < order.size(); ++k) out.reward += reward(p.task(order[k]), out.times[k]);
    return out;
  }
  if (all(piecewise_linear)) return vertex_times(p, i, order, *earliest);
  std::string ids;
  for (const TaskIndex j : order) ids += " " + std::to_string(p.task(j).id);
  throw std::logic_error("oracle: no exact re-timing for an order with nonlinear rewards that rise (tasks" + ids +
                         ")");
}

std::optional<double> path_score(const Problem& p, AgentIndex i, std::span<const TaskIndex> order) {
  const auto timed = best_times(p, i, order);
  if (!timed) return std::nullopt;
  return timed->reward - fuel(p, i, order);
}

}  // namespace teamtask::testing::oracle
