#pragma once
// Moving targets (docs/spec.md §4, docs/moving.md): the closed-form
// intercept and the travel model "from (point, time) to task j" that every
// solver and the re-timing use. Static tasks (no velocity, or a zero one) are
// the special case and keep the static expressions bit for bit:
//   arrival  = t0 + d(q, p_j) / s
//   latest   = T - d(p_j, P) / s
//
// Model: target j is at p_j(t) = p_j + t * v_j (t absolute). Agent i (speed
// s_i) may serve j only when s_i > |v_j| (compared as s_i^2 > |v_j|^2 in
// double arithmetic; Problem::compatible applies it): then the earliest
// intercept is unique and finite, the agent can shadow the target while it
// waits for its start time and follow it during the duration, and arrival
// times are non-decreasing in the departure time (FIFO).
//
// The checker (verify/) re-derives all of this with its own code.

#include "model/geometry.hpp"
#include "model/problem.hpp"

namespace teamtask::motion {

inline double dot(const Point& a, const Point& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Point minus(const Point& a, const Point& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }

/// p + t * v.
inline Point advance(const Point& p, const Point& v, double t) {
  return {p.x + t * v.x, p.y + t * v.y, p.z + t * v.z};
}

/// The smallest u >= 0 with |w + u v| = s u, for s * s > |v|^2 (else +inf).
/// w is the target's position at the departure time minus the departure
/// point. Roots of (s^2 - |v|^2) u^2 - 2 (w.v) u - |w|^2 = 0, evaluated
/// without cancellation: u = (B + sqrt(D)) / A when B >= 0, else
/// |w|^2 / (sqrt(D) - B), with A = s^2 - |v|^2 > 0, B = w.v,
/// D = B^2 + A |w|^2. Never NaN for finite input; 0 when w = 0.
double intercept_delay(const Point& w, const Point& v, double s);

}  // namespace teamtask::motion

namespace teamtask {

/// Position of task j at time t: p_j + t * v_j (p_j for a static task).
Point task_position(const Problem& problem, TaskIndex j, double t);

/// Where an agent that starts task j at tau leaves it: p_j(tau + duration_j).
Point departure_point(const Problem& problem, TaskIndex j, double tau);

/// The earliest time agent i, leaving point q at time t0, can be at task j:
/// t0 + d(q, p_j) / s_i for a static task, the intercept for a moving one
/// (+inf when the agent is not faster than the target). Not clamped to j's
/// window: callers take max(start_j, arrival).
double arrival_time(const Problem& problem, AgentIndex i, const Point& q, double t0, TaskIndex j);

/// The latest time agent i may leave task j (from its position at that time)
/// and still be at point `to` by time `by`: by - d(p_j, to) / s_i for a
/// static task; for a moving one the unique f <= by with
/// |to - p_j(f)| = s_i (by - f) (the intercept run backwards in time).
double latest_departure(const Problem& problem, AgentIndex i, TaskIndex j, const Point& to, double by);

/// Distance agent i flies from point q (left at t0) to task j started at tau
/// under the `path` fuel model: the leg to the earliest intercept,
/// |p_j(I) - q|, plus the shadowing |v_j| * (tau - I) while it waits
/// (tau below I by at most the time tolerance counts as no wait). Static task:
/// d(q, p_j).
double flown_to(const Problem& problem, AgentIndex i, const Point& q, double t0, TaskIndex j, double tau);

/// Distance flown while serving task j: |v_j| * duration_j (0 for a static task).
double follow_distance(const Problem& problem, TaskIndex j);

}  // namespace teamtask
