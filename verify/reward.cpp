// c_j(t) for every score kind, written again from docs/formats.md (no shared
// code with model/score_function.cpp or scoring/): the checker's own reading.

#include <algorithm>
#include <cmath>

#include "verify/detail.hpp"

namespace teamtask::verify::detail {

double reward(const Task& task, double t) {
  const ScoreFunction& s = task.score;
  switch (s.kind) {
    case ScoreFunction::Kind::exponential:
      return task.value * std::exp(-task.discount * (t - task.start));
    case ScoreFunction::Kind::linear: {
      const double r = task.value - s.slope * (t - task.start);
      return r > 0.0 ? r : 0.0;
    }
    case ScoreFunction::Kind::revisit: {
      double sum = 0.0;
      for (const ScorePeak& p : s.peaks) {
        const double x = (t - p.time) / p.width;
        const double shape = s.shape == ScoreFunction::Shape::gaussian ? std::exp(-x * x / 2.0)
                                                                       : std::max(0.0, 1.0 - std::fabs(x));
        sum += p.weight * shape;
      }
      return task.value * sum;
    }
    case ScoreFunction::Kind::piecewise: {
      const std::vector<ScorePoint>& pts = s.points;
      if (t <= pts.front().t) return pts.front().r;
      for (std::size_t k = 1; k < pts.size(); ++k) {
        if (t <= pts[k].t) {
          const double w = (t - pts[k - 1].t) / (pts[k].t - pts[k - 1].t);
          return (1.0 - w) * pts[k - 1].r + w * pts[k].r;
        }
      }
      return pts.back().r;
    }
  }
  return 0.0;
}

}  // namespace teamtask::verify::detail
