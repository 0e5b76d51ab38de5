#pragma once
// Continuous piecewise-linear functions on a closed interval, as sorted
// breakpoints with linear interpolation: the values of the re-timing dynamic
// programme (retime_dp.cpp).

#include <vector>

#include "model/score_function.hpp"

namespace teamtask::timing {

class PiecewiseLinear {
 public:
  PiecewiseLinear() = default;
  /// Through `points` (t strictly increasing, at least one).
  explicit PiecewiseLinear(std::vector<ScorePoint> points) : points_(std::move(points)) {}

  double lo() const { return points_.front().t; }
  double hi() const { return points_.back().t; }
  const std::vector<ScorePoint>& points() const { return points_; }

  /// Value at t, constant beyond both ends.
  double operator()(double t) const;
  /// The same function on [a, b] (a <= b), extended constant where needed.
  PiecewiseLinear restricted(double a, double b) const;
  /// t -> f(t - delta).
  PiecewiseLinear shifted(double delta) const;
  /// t -> max_{lo <= s <= t} f(s): the running maximum.
  PiecewiseLinear running_max() const;
  /// Earliest maximiser on [a, b] (inside the domain).
  ScorePoint argmax(double a, double b) const;

  /// f + g on the intersection of their domains (must be non-empty).
  friend PiecewiseLinear operator+(const PiecewiseLinear& f, const PiecewiseLinear& g);

 private:
  std::vector<ScorePoint> points_;
};

}  // namespace teamtask::timing
