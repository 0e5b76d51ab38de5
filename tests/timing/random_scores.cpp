#include "random_scores.hpp"

#include <algorithm>

namespace teamtask::testing {

const std::vector<ScoreCase>& all_score_cases() {
  static const std::vector<ScoreCase> cases{
      ScoreCase::exponential, ScoreCase::linear_falling, ScoreCase::linear_rising, ScoreCase::gaussian_one,
      ScoreCase::gaussian_several, ScoreCase::triangular, ScoreCase::piecewise, ScoreCase::piecewise_concave};
  return cases;
}

std::string name(ScoreCase c) {
  switch (c) {
    case ScoreCase::exponential: return "exponential";
    case ScoreCase::linear_falling: return "linear_falling";
    case ScoreCase::linear_rising: return "linear_rising";
    case ScoreCase::gaussian_one: return "gaussian_one";
    case ScoreCase::gaussian_several: return "gaussian_several";
    case ScoreCase::triangular: return "triangular";
    case ScoreCase::piecewise: return "piecewise";
    case ScoreCase::piecewise_concave: return "piecewise_concave";
  }
  return "?";
}

Task random_task(ScoreCase c, std::mt19937_64& rng, double start, double end) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto in = [&](double a, double b) { return a + (b - a) * u(rng); };
  const double w = end - start;
  Task t{.id = 0, .type = "t", .value = in(10.0, 100.0), .start = start, .end = end, .duration = in(0.0, 20.0),
         .discount = in(0.0, 0.01)};
  using K = ScoreFunction::Kind;
  using S = ScoreFunction::Shape;
  switch (c) {
    case ScoreCase::exponential: break;
    case ScoreCase::linear_falling: t.score = {.kind = K::linear, .slope = t.value / (w * in(0.3, 2.0))}; break;
    case ScoreCase::linear_rising: t.score = {.kind = K::linear, .slope = -in(0.01, 1.0)}; break;
    case ScoreCase::gaussian_one:
      t.score = {.kind = K::revisit, .shape = S::gaussian,
                 .peaks = {{.time = in(start - 0.2 * w, end + 0.2 * w), .width = w * in(0.02, 0.3)}}};
      break;
    case ScoreCase::gaussian_several: {
      t.score = {.kind = K::revisit, .shape = S::gaussian};
      const int n = 2 + static_cast<int>(in(0.0, 3.0));
      for (int k = 0; k < n; ++k) {
        t.score.peaks.push_back({.time = in(start, end), .width = w * in(0.02, 0.2), .weight = in(0.2, 1.0)});
      }
      break;
    }
    case ScoreCase::triangular: {
      t.score = {.kind = K::revisit, .shape = S::triangular};
      const int n = 1 + static_cast<int>(in(0.0, 3.0));
      for (int k = 0; k < n; ++k) {
        t.score.peaks.push_back({.time = in(start, end), .width = w * in(0.05, 0.4), .weight = in(0.2, 1.0)});
      }
      break;
    }
    case ScoreCase::piecewise: {
      t.score = {.kind = K::piecewise};
      const int n = 2 + static_cast<int>(in(0.0, 6.0));
      std::vector<double> ts;
      for (int k = 0; k < n; ++k) ts.push_back(in(start - 0.1 * w, end + 0.1 * w));
      std::sort(ts.begin(), ts.end());
      for (const double x : ts) {
        if (t.score.points.empty() || x > t.score.points.back().t) t.score.points.push_back({x, in(0.0, t.value)});
      }
      break;
    }
    case ScoreCase::piecewise_concave: {
      // Points on a concave curve: slopes decreasing from positive to negative.
      t.score = {.kind = K::piecewise};
      const int n = 3 + static_cast<int>(in(0.0, 4.0));
      double r = 0.0;
      double slope = in(0.5, 2.0) * t.value / w;
      double lowest = 0.0;
      for (int k = 0; k < n; ++k) {
        t.score.points.push_back({k + 1 == n ? end : start + w * k / (n - 1), r});
        lowest = std::min(lowest, r);
        r += slope * w / (n - 1);
        slope -= in(0.5, 1.5) * t.value / w;
      }
      const double lift = in(0.0, 0.2) * t.value - lowest;  // all rewards >= 0
      for (ScorePoint& p : t.score.points) p.r += lift;
      break;
    }
  }
  return t;
}

double sampled_max(const Task& task, double lo, double hi, int n) {
  double best = reward_at(task, lo);
  for (int k = 1; k <= n; ++k) best = std::max(best, reward_at(task, lo + (hi - lo) * k / n));
  return best;
}

}  // namespace teamtask::testing
