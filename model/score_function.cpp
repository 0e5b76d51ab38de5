// Evaluation and validation of task score functions (model/score_function.hpp).

#include "model/score_function.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "model/error.hpp"
#include "model/message_text.hpp"
#include "model/problem.hpp"

namespace teamtask {

const char* to_string(ScoreFunction::Kind kind) {
  switch (kind) {
    case ScoreFunction::Kind::exponential: return "exponential";
    case ScoreFunction::Kind::linear: return "linear";
    case ScoreFunction::Kind::revisit: return "revisit";
    case ScoreFunction::Kind::piecewise: return "piecewise";
  }
  return "?";
}

const char* to_string(ScoreFunction::Shape shape) {
  return shape == ScoreFunction::Shape::gaussian ? "gaussian" : "triangular";
}

namespace {

double peak_shape(ScoreFunction::Shape shape, double x) {
  return shape == ScoreFunction::Shape::gaussian ? std::exp(-0.5 * x * x)
                                                 : std::max(0.0, 1.0 - std::abs(x));
}

}  // namespace

double interpolate(const std::vector<ScorePoint>& points, double t) {
  if (t <= points.front().t) return points.front().r;
  if (t >= points.back().t) return points.back().r;
  const auto next = std::upper_bound(points.begin(), points.end(), t,
                                     [](double v, const ScorePoint& p) { return v < p.t; });
  const ScorePoint& b = *next;
  const ScorePoint& a = *(next - 1);
  return a.r + (b.r - a.r) * ((t - a.t) / (b.t - a.t));
}

double reward_at(const Task& task, double t) {
  const ScoreFunction& f = task.score;
  switch (f.kind) {
    case ScoreFunction::Kind::exponential:
      return task.discount == 0.0 ? task.value
                                  : task.value * std::exp(-task.discount * (t - task.start));
    case ScoreFunction::Kind::linear:
      return std::max(0.0, task.value - f.slope * (t - task.start));
    case ScoreFunction::Kind::revisit: {
      double sum = 0.0;
      for (const ScorePeak& p : f.peaks) sum += p.weight * peak_shape(f.shape, (t - p.time) / p.width);
      return task.value * sum;
    }
    case ScoreFunction::Kind::piecewise:
      return interpolate(f.points, t);
  }
  return 0.0;
}

bool reward_piecewise_linear(const Task& task) {
  const ScoreFunction& f = task.score;
  switch (f.kind) {
    case ScoreFunction::Kind::exponential: return task.discount == 0.0;
    case ScoreFunction::Kind::linear:
    case ScoreFunction::Kind::piecewise: return true;
    case ScoreFunction::Kind::revisit: return f.shape == ScoreFunction::Shape::triangular;
  }
  return false;
}

std::vector<ScorePoint> reward_breakpoints(const Task& task) {
  const ScoreFunction& f = task.score;
  std::vector<double> knots;
  switch (f.kind) {
    case ScoreFunction::Kind::exponential: break;
    case ScoreFunction::Kind::linear:
      if (f.slope > 0.0) knots.push_back(task.start + task.value / f.slope);  // the floor at 0
      break;
    case ScoreFunction::Kind::revisit:
      for (const ScorePeak& p : f.peaks) {
        for (const double k : {p.time - p.width, p.time, p.time + p.width}) knots.push_back(k);
      }
      break;
    case ScoreFunction::Kind::piecewise:
      for (const ScorePoint& p : f.points) knots.push_back(p.t);
      break;
  }
  std::vector<ScorePoint> out{{task.start, reward_at(task, task.start)}};
  std::sort(knots.begin(), knots.end());
  for (const double k : knots) {
    if (k > out.back().t && k < task.end) out.push_back({k, reward_at(task, k)});
  }
  if (task.end > task.start) out.push_back({task.end, reward_at(task, task.end)});
  return out;
}

bool reward_non_increasing(const Task& task) {
  const ScoreFunction& f = task.score;
  switch (f.kind) {
    case ScoreFunction::Kind::exponential: return true;  // discount >= 0
    case ScoreFunction::Kind::linear: return f.slope >= 0.0;
    case ScoreFunction::Kind::revisit: {
      // Non-increasing on the window only when every peak lies at or before
      // its start (each peak's shape is non-increasing after its time).
      return std::all_of(f.peaks.begin(), f.peaks.end(), [&](const ScorePeak& p) {
        return p.weight == 0.0 || p.time <= task.start;
      });
    }
    case ScoreFunction::Kind::piecewise: {
      // The knots inside the window, then its end, never rising (no
      // allocation: the timing solvers ask this per insertion).
      double previous = interpolate(f.points, task.start);
      for (const ScorePoint& p : f.points) {
        if (p.t <= task.start || p.t >= task.end) continue;
        if (p.r > previous) return false;
        previous = p.r;
      }
      return !(interpolate(f.points, task.end) > previous);
    }
  }
  return false;
}

void detail::validate_score(const Task& task, const std::string& path) {
  const ScoreFunction& f = task.score;
  auto finite = [](double v, const std::string& where) {
    if (!std::isfinite(v)) throw ModelError(where, "expected a finite number");
  };
  // Magnitudes (docs/formats.md, "Limits"): times like window times, rewards
  // at most limits::kReward, so c_j(t) <= kReward everywhere.
  auto within = [&](double v, double lo, double hi, const std::string& where, const char* what) {
    finite(v, where);
    if (v < lo || v > hi) {
      throw ModelError(where, std::string("expected ") + what + " between " +
                                  number_for_message(lo) + " and " + number_for_message(hi) +
                                  ", got " + number_for_message(v));
    }
  };
  auto max_reward = [&](double v, const std::string& where, const char* formula) {
    if (!(v <= limits::kReward)) {
      throw ModelError(where, std::string("expected ") + formula + " <= " +
                                  number_for_message(limits::kReward) + ", got " +
                                  number_for_message(v));
    }
  };
  switch (f.kind) {
    case ScoreFunction::Kind::exponential: return;
    case ScoreFunction::Kind::linear:
      within(f.slope, -limits::kReward, limits::kReward, path + ".slope", "a slope");
      // A negative slope makes the reward grow over the window.
      max_reward(task.value - f.slope * (task.end - task.start), path + ".slope",
                 "the reward at the window's end, value - slope * (end - start),");
      return;
    case ScoreFunction::Kind::revisit: {
      if (f.peaks.empty()) throw ModelError(path + ".peaks", "expected at least one peak");
      double weights = 0.0;
      for (std::size_t k = 0; k < f.peaks.size(); ++k) {
        const std::string at = path + ".peaks[" + std::to_string(k) + "]";
        const ScorePeak& p = f.peaks[k];
        within(p.time, -limits::kTime, limits::kTime, at + ".time", "a time");
        finite(p.width, at + ".width");
        if (!(p.width > 0.0)) throw ModelError(at + ".width", "expected a width > 0");
        within(p.width, 0.0, limits::kDuration, at + ".width", "a width");
        finite(p.weight, at + ".weight");
        if (p.weight < 0.0) throw ModelError(at + ".weight", "expected a weight >= 0");
        within(p.weight, 0.0, limits::kReward, at + ".weight", "a weight");
        weights += p.weight;
        max_reward(task.value * weights, at + ".weight", "value * (sum of the weights)");
      }
      return;
    }
    case ScoreFunction::Kind::piecewise:
      if (f.points.empty()) throw ModelError(path + ".points", "expected at least one point");
      for (std::size_t k = 0; k < f.points.size(); ++k) {
        const std::string at = path + ".points[" + std::to_string(k) + "]";
        within(f.points[k].t, -limits::kTime, limits::kTime, at + "[0]", "a time");
        finite(f.points[k].r, at + "[1]");
        if (f.points[k].r < 0.0) throw ModelError(at + "[1]", "expected a reward >= 0");
        within(f.points[k].r, 0.0, limits::kReward, at + "[1]", "a reward");
        if (k > 0 && !(f.points[k].t > f.points[k - 1].t)) {
          throw ModelError(at + "[0]", "expected times in strictly increasing order");
        }
      }
      return;
  }
}

}  // namespace teamtask
