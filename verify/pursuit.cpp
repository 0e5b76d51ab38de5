// Moving targets for the checker (docs/spec.md §4), written from the spec
// alone (no code shared with model/motion.* or scoring/): where a target is,
// when an agent can first be with it, and what it flies.
//
// The intercept: the agent leaves q at t0 with speed s; with the target's
// offset r = p_j(t0) - q and velocity v, the first meeting after t0 is the
// smallest u >= 0 with |r + u v| = s u, i.e. the non-negative root of
//   (s^2 - v.v) u^2 - 2 (r.v) u - r.r = 0.
// With s^2 > v.v the product of the roots, -r.r / (s^2 - v.v), is <= 0, so
// exactly one root is >= 0. It is taken from whichever of the two textbook
// forms does not subtract nearly equal numbers, then polished by one Newton
// step on g(u) = s u - |r + u v| (g is increasing with g' >= s - |v| > 0).

#include <cmath>
#include <limits>

#include "verify/detail.hpp"

namespace teamtask::verify::detail {

bool serves(const Agent& agent, const Task& task) {
  if (!task.vel) return true;
  const Point& v = *task.vel;
  return v.x * v.x + v.y * v.y + v.z * v.z < agent.velocity * agent.velocity;
}

bool moving(const Task& task) {
  return task.vel && (task.vel->x != 0.0 || task.vel->y != 0.0 || task.vel->z != 0.0);
}

double speed(const Task& task) {
  if (!moving(task)) return 0.0;
  const Point& v = *task.vel;
  return std::hypot(v.x, v.y, v.z);
}

Point where(const Task& task, double t) {
  if (!moving(task)) return task.pos;
  const Point& v = *task.vel;
  return Point{task.pos.x + v.x * t, task.pos.y + v.y * t, task.pos.z + v.z * t};
}

double meet(const Agent& agent, const Point& q, double t0, const Task& task) {
  const Point p = where(task, t0);
  const double rx = p.x - q.x, ry = p.y - q.y, rz = p.z - q.z;
  const Point& v = *task.vel;
  const double s = agent.velocity;
  const double rr = rx * rx + ry * ry + rz * rz;
  const double rv = rx * v.x + ry * v.y + rz * v.z;
  const double a = s * s - (v.x * v.x + v.y * v.y + v.z * v.z);
  if (!(a > 0.0)) return std::numeric_limits<double>::infinity();
  if (rr == 0.0) return t0;
  const double disc = std::sqrt(rv * rv + a * rr);
  double u = rv > 0.0 ? (rv + disc) / a : rr / (disc - rv);
  // One Newton step on g(u) = s u - |r + u v|.
  const double gx = rx + u * v.x, gy = ry + u * v.y, gz = rz + u * v.z;
  const double norm = std::sqrt(gx * gx + gy * gy + gz * gz);
  if (norm > 0.0) {
    const double slope = s - (gx * v.x + gy * v.y + gz * v.z) / norm;
    if (slope > 0.0) {
      const double step = (s * u - norm) / slope;
      if (std::isfinite(step) && u - step >= 0.0) u -= step;
    }
  }
  return t0 + u;
}

}  // namespace teamtask::verify::detail
