#include "model/motion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace teamtask::motion {

double intercept_delay(const Point& w, const Point& v, double s) {
  const double a = s * s - dot(v, v);
  if (!(a > 0.0)) return std::numeric_limits<double>::infinity();
  const double b = dot(w, v);
  const double c = dot(w, w);
  if (c == 0.0) return 0.0;
  const double root = std::sqrt(b * b + a * c);
  return b >= 0.0 ? (b + root) / a : c / (root - b);
}

}  // namespace teamtask::motion

namespace teamtask {

Point task_position(const Problem& problem, TaskIndex j, double t) {
  if (!problem.moves(j)) return problem.task(j).pos;
  return motion::advance(problem.task(j).pos, *problem.task(j).vel, t);
}

Point departure_point(const Problem& problem, TaskIndex j, double tau) {
  if (!problem.moves(j)) return problem.task(j).pos;
  return task_position(problem, j, tau + problem.task(j).duration);
}

double arrival_time(const Problem& problem, AgentIndex i, const Point& q, double t0, TaskIndex j) {
  const double s = problem.agent(i).velocity;
  if (!problem.moves(j)) return t0 + problem.distance(q, problem.task(j).pos) / s;
  const Point w = motion::minus(task_position(problem, j, t0), q);
  return t0 + motion::intercept_delay(w, *problem.task(j).vel, s);
}

double latest_departure(const Problem& problem, AgentIndex i, TaskIndex j, const Point& to, double by) {
  const double s = problem.agent(i).velocity;
  if (!problem.moves(j)) return by - problem.distance(problem.task(j).pos, to) / s;
  // Leaving at f = by - g from p_j(by) - g v_j: |(to - p_j(by)) + g v_j| = s g.
  const Point w = motion::minus(to, task_position(problem, j, by));
  return by - motion::intercept_delay(w, *problem.task(j).vel, s);
}

double flown_to(const Problem& problem, AgentIndex i, const Point& q, double t0, TaskIndex j, double tau) {
  if (!problem.moves(j)) return problem.distance(q, problem.task(j).pos);
  const double meet = arrival_time(problem, i, q, t0, j);
  const double leg = euclidean(q, task_position(problem, j, meet));
  return leg + problem.task_speed(j) * std::max(0.0, tau - meet);
}

double follow_distance(const Problem& problem, TaskIndex j) {
  return problem.moves(j) ? problem.task_speed(j) * problem.task(j).duration : 0.0;
}

}  // namespace teamtask
