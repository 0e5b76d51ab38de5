#pragma once
// Points, Euclidean distance and the benchmark distance-rounding convention
// (docs/spec.md §1, optional `distance` object).

#include <cmath>

namespace teamtask {

/// A position in metres.
struct Point {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  friend bool operator==(const Point&, const Point&) = default;
};

/// Plain 3-D Euclidean distance, no rounding.
inline double euclidean(const Point& a, const Point& b) {
  const double dx = a.x - b.x;
  const double dy = a.y - b.y;
  const double dz = a.z - b.z;
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

/// How every leg's Euclidean distance is rounded before it is used for travel
/// time and fuel. Orienteering benchmarks truncate to 1 decimal.
enum class Rounding { none, floor, nearest };

struct DistanceRule {
  Rounding round = Rounding::none;  ///< rounding mode
  int decimals = 0;                 ///< digits kept after the decimal point (0..9)

  /// The rounded distance: floor(d * 10^k) / 10^k or round-half-away(d * 10^k) / 10^k.
  double apply(double d) const {
    if (round == Rounding::none) return d;
    constexpr double kPow10[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9};
    const double scale = kPow10[decimals];
    const double scaled = d * scale;
    return (round == Rounding::floor ? std::floor(scaled) : std::round(scaled)) / scale;
  }
  friend bool operator==(const DistanceRule&, const DistanceRule&) = default;
};

}  // namespace teamtask
