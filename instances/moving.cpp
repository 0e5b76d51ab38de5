// Moving targets of a generated instance (docs/instances.md, "Moving
// targets"). Every draw comes from the caller's own stream, after the static
// instance is complete, so the static fields never depend on the moving
// options. Like sampling.cpp, the order of draws is part of the determinism
// contract.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "instances/family_params.hpp"

namespace teamtask::instances::detail {
namespace {

/// Velocity components are written on the grid 10^-3 m/s.
constexpr int kVelocityDecimals = 3;

struct Direction {
  double x = 0.0;
  double y = 0.0;
};

// A unit vector uniform on the circle: a point uniform in the unit disc (by
// rejection from the square, away from the centre) divided by its norm. Only
// exactly rounded operations (no trigonometry), so libm cannot change it.
Direction horizontal_direction(Rng& rng) {
  for (;;) {
    const double u = rng.uniform(-1.0, 1.0);
    const double v = rng.uniform(-1.0, 1.0);
    const double r2 = u * u + v * v;
    if (r2 <= 1.0 && r2 >= 1e-6) {
      const double r = std::sqrt(r2);
      return {u / r, v / r};
    }
  }
}

}  // namespace

void make_moving(std::vector<Task>& tasks, double fraction, const SpeedRange& speed, Rng& rng) {
  const std::size_t m = tasks.size();
  const auto count = static_cast<std::size_t>(std::floor(fraction * static_cast<double>(m) + 0.5));
  // Which tasks move: the first `count` of a shuffled index list, then in id order.
  std::vector<std::size_t> order(m);
  std::iota(order.begin(), order.end(), std::size_t{0});
  rng.shuffle(order);
  order.resize(std::min(count, m));
  std::sort(order.begin(), order.end());
  for (const std::size_t j : order) {
    const double s = rng.uniform(speed.lo, speed.hi);
    const Direction d = horizontal_direction(rng);
    tasks[j].vel = Point{.x = snap(s * d.x, kVelocityDecimals),
                         .y = snap(s * d.y, kVelocityDecimals),
                         .z = 0.0};
  }
}

}  // namespace teamtask::instances::detail
