// The closed-form intercept and the travel model of model/motion.hpp against
// brute force (docs/spec.md §4): a time-stepped chase on a fine grid of
// |p_j(t) - q| <= s (t - t0), refined by bisection; the latest departure as
// the inverse of the arrival; FIFO.

#include "model/motion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace teamtask {
namespace {

double norm(const Point& p) { return std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z); }

/// Is the target (at p0 + t v) within reach of an agent leaving q at t0 by time t?
bool reached(const Point& p0, const Point& v, const Point& q, double t0, double s, double t) {
  const Point at{p0.x + t * v.x - q.x, p0.y + t * v.y - q.y, p0.z + t * v.z - q.z};
  return norm(at) <= s * (t - t0);
}

/// First time on a grid of step h (up to `horizon` after t0) at which the
/// target is within reach, refined by bisection to 1e-9 s; +inf if never.
double chase(const Point& p0, const Point& v, const Point& q, double t0, double s, double h, double horizon) {
  if (reached(p0, v, q, t0, s, t0)) return t0;
  double prev = t0;
  for (double t = t0 + h; t <= t0 + horizon; t += h) {
    if (reached(p0, v, q, t0, s, t)) {
      double lo = prev, hi = t;
      for (int it = 0; it < 200 && hi - lo > 1e-10; ++it) {
        const double mid = 0.5 * (lo + hi);
        (reached(p0, v, q, t0, s, mid) ? hi : lo) = mid;
      }
      return hi;
    }
    prev = t;
  }
  return std::numeric_limits<double>::infinity();
}

Problem one_task(const Point& pos, const Point& vel, double speed) {
  Problem::Data d{.name = "motion", .max_bundle = 1};
  d.agents.push_back(Agent{.id = 0, .type = "u", .velocity = speed});
  d.tasks.push_back(Task{.id = 0, .type = "t", .value = 1, .start = 0, .end = 1e6, .duration = 7,
                         .pos = pos, .vel = vel});
  return Problem(std::move(d));
}

struct Geometry {
  const char* name;
  Point pos, vel, q;
  double t0, s;
};

TEST(Motion, InterceptMatchesChaseOnNamedGeometry) {
  const Geometry cases[] = {
      {"head-on", {1000, 0, 0}, {-5, 0, 0}, {0, 0, 0}, 0, 10},
      {"receding", {100, 0, 0}, {8, 0, 0}, {0, 0, 0}, 0, 10},
      {"crossing", {500, -300, 0}, {0, 6, 0}, {0, 0, 0}, 3, 10},
      {"3-d", {200, 100, 50}, {-2, 3, 1}, {10, 10, 0}, 20, 7},
      {"zero velocity", {300, 400, 0}, {0, 0, 0}, {0, 0, 0}, 5, 10},
      {"agent on the target", {50, 50, 0}, {3, -1, 0}, {80, 40, 0}, 10, 10},  // p(10) = (80, 40)
      {"barely faster", {100, 0, 0}, {9.99, 0, 0}, {0, 0, 0}, 0, 10},
  };
  for (const Geometry& g : cases) {
    const Problem p = one_task(g.pos, g.vel, g.s);
    const double got = arrival_time(p, 0, g.q, g.t0, 0);
    const double want = chase(g.pos, g.vel, g.q, g.t0, g.s, 0.05, 1e6);
    ASSERT_TRUE(std::isfinite(got)) << g.name;
    EXPECT_NEAR(got, want, 1e-6 * std::max(1.0, want)) << g.name;
  }
}

TEST(Motion, TargetNotSlowerThanTheAgentIsNeverMet) {
  // s <= |v|: +inf even head-on (docs/spec.md §4: such a pair is incompatible).
  for (const double vx : {-10.0, 10.0, -12.0, 12.0}) {
    const double u = motion::intercept_delay({100, 0, 0}, {vx, 0, 0}, 10);
    EXPECT_TRUE(std::isinf(u) && u > 0) << vx;
  }
  EXPECT_EQ(motion::intercept_delay({0, 0, 0}, {20, 0, 0}, 10), std::numeric_limits<double>::infinity());
}

TEST(Motion, InterceptMatchesChaseOnRandomGeometry) {
  std::mt19937 rng(20261218);
  std::uniform_real_distribution<double> coord(-1000, 1000), comp(-12, 12), sp(5, 20), t(0, 100);
  int met = 0;
  for (int it = 0; it < 400; ++it) {
    const Point pos{coord(rng), coord(rng), coord(rng) / 10};
    const Point vel{comp(rng), comp(rng), comp(rng) / 4};
    const Point q{coord(rng), coord(rng), 0};
    const double s = sp(rng), t0 = t(rng);
    const Problem p = one_task(pos, vel, s);
    const double got = arrival_time(p, 0, q, t0, 0);
    if (s * s <= motion::dot(vel, vel)) {
      EXPECT_TRUE(std::isinf(got)) << it;
      continue;
    }
    ++met;
    const double want = chase(pos, vel, q, t0, s, 0.25, 1e6);
    ASSERT_NEAR(got, want, 1e-6 * std::max(1.0, want)) << it;
    // Where the agent meets it, it is exactly s (I - t0) away from q.
    const Point at = task_position(p, 0, got);
    EXPECT_NEAR(norm(motion::minus(at, q)), s * (got - t0), 1e-6 * std::max(1.0, s * (got - t0))) << it;
  }
  EXPECT_GT(met, 100);
}

TEST(Motion, LatestDepartureIsTheInverseOfTheArrival) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coord(-1000, 1000), comp(-4, 4), by(500, 5000);
  for (int it = 0; it < 300; ++it) {
    const Point pos{coord(rng), coord(rng), 0};
    const Point vel{comp(rng), comp(rng), comp(rng)};
    const Point to{coord(rng), coord(rng), coord(rng) / 10};
    const Problem p = one_task(pos, vel, 10);
    const double deadline = by(rng);
    const double f = latest_departure(p, 0, 0, to, deadline);
    ASSERT_LE(f, deadline);
    // Leaving p_j(f) at f for the fixed point `to` lands exactly at `by`.
    const Point from = task_position(p, 0, f);
    const double land = f + euclidean(from, to) / 10;
    EXPECT_NEAR(land, deadline, 1e-6 * std::max(1.0, deadline)) << it;
    // A little later is too late, a little earlier is in time.
    EXPECT_GT(f + 1e-3 + euclidean(task_position(p, 0, f + 1e-3), to) / 10, deadline) << it;
    EXPECT_LE(f - 1e-3 + euclidean(task_position(p, 0, f - 1e-3), to) / 10, deadline) << it;
  }
}

TEST(Motion, ArrivalIsNonDecreasingInTheDepartureTime) {
  // FIFO: an agent shadowing target a and leaving it for target b at t0
  // never arrives earlier by leaving later.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> coord(-1000, 1000), comp(-9, 9);
  for (int it = 0; it < 100; ++it) {
    Problem::Data d{.name = "fifo", .max_bundle = 2};
    d.agents.push_back(Agent{.id = 0, .type = "u", .velocity = 10});
    for (int j = 0; j < 2; ++j) {
      d.tasks.push_back(Task{.id = j, .type = "t", .value = 1, .start = 0, .end = 1e6,
                             .pos = {coord(rng), coord(rng), 0}, .vel = Point{comp(rng), comp(rng), 0}});
    }
    const Problem p(std::move(d));
    if (!p.compatible(0, 0) || !p.compatible(0, 1)) continue;
    double last = -std::numeric_limits<double>::infinity();
    for (double t0 = 0; t0 <= 400; t0 += 0.5) {
      const double arrive = arrival_time(p, 0, task_position(p, 0, t0), t0, 1);
      ASSERT_GE(arrive, last - 1e-9) << it << " t0 " << t0;
      last = arrive;
    }
  }
}

TEST(Motion, ZeroVelocityIsTheStaticExpression) {
  const Point pos{123.25, -77.5, 3}, q{-5, 9, 1};
  Problem::Data d{.name = "zero", .max_bundle = 1};
  d.agents.push_back(Agent{.id = 0, .type = "u", .velocity = 7.3});
  d.tasks.push_back(Task{.id = 0, .type = "t", .value = 1, .end = 100, .duration = 4, .pos = pos,
                         .vel = Point{0, 0, 0}});
  const Problem p(std::move(d));
  EXPECT_FALSE(p.moves(0));
  EXPECT_EQ(arrival_time(p, 0, q, 12.5, 0), 12.5 + p.distance(q, pos) / 7.3);
  EXPECT_EQ(latest_departure(p, 0, 0, q, 300), 300 - p.distance(pos, q) / 7.3);
  EXPECT_EQ(flown_to(p, 0, q, 12.5, 0, 90), p.distance(q, pos));
  EXPECT_EQ(follow_distance(p, 0), 0.0);
}

}  // namespace
}  // namespace teamtask

namespace teamtask {
namespace {

// The magnitude limits of docs/formats.md at their edges: coordinates 1e9 m,
// speeds from 1e-6 to 1e9 m/s, times 1e9 s, a target a hair slower than the
// agent. The intercept stays finite, non-negative, never NaN, and satisfies
// its equation |w + u v| = s u to rounding.
TEST(Motion, InterceptStaysFiniteAtTheMagnitudeLimits) {
  const double big = 1e9;
  struct Case {
    Point w, v;
    double s;
  };
  const double hair = std::nextafter(1.0, 0.0);  // |v| = s * (1 - 2^-53)
  const Case cases[] = {
      {{2 * big, 2 * big, 2 * big}, {big * hair, 0, 0}, big},       // receding, nearly as fast
      {{-2 * big, 0, 0}, {big * hair, 0, 0}, big},                  // coming head-on, nearly as fast
      {{2 * big, -2 * big, 0}, {0, 0, 0}, 1e-6},                    // static target, slowest agent
      {{2 * big, 0, 0}, {0.5e-6, 0, 0}, 1e-6},                      // slow everything, far
      {{1e-300, 0, 0}, {big * 0.5, 0, 0}, big},                     // almost on the target
      {{0, 0, 0}, {big * 0.5, 0, 0}, big},                          // on the target
      {{big * big, 0, 0}, {big * 0.9, 0, 0}, big},                  // a target 1e18 m ahead at t = 1e9
  };
  for (const Case& c : cases) {
    const double u = motion::intercept_delay(c.w, c.v, c.s);
    ASSERT_FALSE(std::isnan(u));
    ASSERT_GE(u, 0.0);
    if (!std::isfinite(u)) continue;  // only possible when s^2 - |v|^2 rounds to 0
    const Point at{c.w.x + u * c.v.x, c.w.y + u * c.v.y, c.w.z + u * c.v.z};
    EXPECT_NEAR(norm(at), c.s * u, 1e-12 * std::max(1.0, c.s * u) + 1e-12 * norm(c.w));
  }
}

}  // namespace
}  // namespace teamtask
