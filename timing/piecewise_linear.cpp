#include "timing/piecewise_linear.hpp"

#include <algorithm>
#include <cassert>

namespace teamtask::timing {

double PiecewiseLinear::operator()(double t) const { return interpolate(points_, t); }

PiecewiseLinear PiecewiseLinear::restricted(double a, double b) const {
  assert(a <= b);
  std::vector<ScorePoint> out{{a, (*this)(a)}};
  for (const ScorePoint& p : points_) {
    if (p.t > a && p.t < b) out.push_back(p);
  }
  if (b > a) out.push_back({b, (*this)(b)});
  return PiecewiseLinear(std::move(out));
}

PiecewiseLinear PiecewiseLinear::shifted(double delta) const {
  std::vector<ScorePoint> out = points_;
  for (ScorePoint& p : out) p.t += delta;
  return PiecewiseLinear(std::move(out));
}

PiecewiseLinear PiecewiseLinear::running_max() const {
  std::vector<ScorePoint> out{points_.front()};
  double best = points_.front().r;
  for (std::size_t k = 1; k < points_.size(); ++k) {
    const ScorePoint& a = points_[k - 1];
    const ScorePoint& b = points_[k];
    if (b.r > best) {
      // The segment a-b rises above the running maximum: flat until it
      // crosses `best`, then along the segment.
      if (a.r < best) {
        const double cross = a.t + (b.t - a.t) * ((best - a.r) / (b.r - a.r));
        if (cross > out.back().t) out.push_back({cross, best});
      }
      out.push_back(b);
      best = b.r;
    } else if (b.t > out.back().t) {
      out.push_back({b.t, best});
    }
  }
  return PiecewiseLinear(std::move(out));
}

ScorePoint PiecewiseLinear::argmax(double a, double b) const {
  ScorePoint best{a, (*this)(a)};
  for (const ScorePoint& p : points_) {
    if (p.t > a && p.t < b && p.r > best.r) best = p;
  }
  if (const double r = (*this)(b); r > best.r) best = {b, r};
  return best;
}

PiecewiseLinear operator+(const PiecewiseLinear& f, const PiecewiseLinear& g) {
  const double a = std::max(f.lo(), g.lo());
  const double b = std::min(f.hi(), g.hi());
  assert(a <= b);
  std::vector<double> knots{a, b};
  for (const auto* h : {&f, &g}) {
    for (const ScorePoint& p : h->points()) {
      if (p.t > a && p.t < b) knots.push_back(p.t);
    }
  }
  std::sort(knots.begin(), knots.end());
  knots.erase(std::unique(knots.begin(), knots.end()), knots.end());
  std::vector<ScorePoint> out;
  out.reserve(knots.size());
  for (const double t : knots) out.push_back({t, f(t) + g(t)});
  return PiecewiseLinear(std::move(out));
}

}  // namespace teamtask::timing
