#include "timing/retime.hpp"

#include "model/motion.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace teamtask::timing {

const char* to_string(RetimeMethod method) {
  switch (method) {
    case RetimeMethod::automatic: return "automatic";
    case RetimeMethod::earliest: return "earliest";
    case RetimeMethod::dp: return "dp";
    case RetimeMethod::lp: return "lp";
    case RetimeMethod::ipopt: return "ipopt";
    case RetimeMethod::ascent: return "ascent";
  }
  return "?";
}

bool Chain::has_moving_leg() const {
  return std::any_of(moving_leg.begin(), moving_leg.end(), [](char c) { return c != 0; });
}

double Chain::earliest_next(int k, double t) const {
  const std::size_t u = static_cast<std::size_t>(k);
  if (moving_leg[u] == 0) return t + gap[u];
  const double finish = t + problem->task(tasks[u]).duration;
  return arrival_time(*problem, agent, departure_point(*problem, tasks[u], t), finish, tasks[u + 1]);
}

double Chain::latest_prev(int k, double t) const {
  const std::size_t u = static_cast<std::size_t>(k);
  if (moving_leg[u] == 0) return t - gap[u];
  // Leave p_k(f) at f in time to be where task k+1 is at t (FIFO: reaching
  // that point by t is reaching the target by t).
  const Point to = task_position(*problem, tasks[u + 1], t);
  return latest_departure(*problem, agent, tasks[u], to, t) - problem->task(tasks[u]).duration;
}

std::optional<Chain> make_chain(const Problem& problem, AgentIndex agent, std::span<const TaskIndex> order) {
  const Agent& a = problem.agent(agent);
  const std::size_t m = order.size();
  const std::size_t legs = m > 0 ? m - 1 : 0;
  Chain c{.tasks = {order.begin(), order.end()}, .lower = std::vector<double>(m),
          .upper = std::vector<double>(m), .gap = std::vector<double>(legs),
          .moving_leg = std::vector<char>(legs, 0), .problem = &problem, .agent = agent};
  auto travel = [&](const Point& p, const Point& q) { return problem.distance(p, q) / a.velocity; };
  double ready = a.avail;
  Point at = a.start;
  for (std::size_t k = 0; k < m; ++k) {
    const Task& t = problem.task(order[k]);
    const double arrive = problem.moves(order[k]) ? arrival_time(problem, agent, at, ready, order[k])
                                                  : ready + travel(at, t.pos);
    c.lower[k] = std::max(t.start, arrive);
    if (c.lower[k] > t.end + kTimeTolerance) return std::nullopt;
    if (k + 1 < m) {
      if (problem.moves(order[k]) || problem.moves(order[k + 1])) {
        c.moving_leg[k] = 1;
        c.gap[k] = std::numeric_limits<double>::quiet_NaN();
      } else {
        c.gap[k] = t.duration + travel(t.pos, problem.task(order[k + 1]).pos);
      }
    }
    ready = c.lower[k] + t.duration;
    at = departure_point(problem, order[k], c.lower[k]);
  }
  if (m == 0) return c;
  double latest = std::numeric_limits<double>::infinity();
  if (a.return_by) {
    const Task& last = problem.task(order[m - 1]);
    latest = problem.moves(order[m - 1])
                 ? latest_departure(problem, agent, order[m - 1], a.home(), *a.return_by) - last.duration
                 : *a.return_by - last.duration - travel(last.pos, a.home());
    if (c.lower[m - 1] > latest + kTimeTolerance) return std::nullopt;
  }
  for (std::size_t k = m; k-- > 0;) {
    const Task& t = problem.task(order[k]);
    if (k + 1 < m) latest = c.latest_prev(static_cast<int>(k), c.upper[k + 1]);
    // Within the tolerance a bound may cross the earliest time: keep the
    // point (the earliest times are feasible up to kTimeTolerance).
    c.upper[k] = std::max(c.lower[k], std::min(t.end, latest));
    latest = c.upper[k];
  }
  return c;
}

namespace detail {

double total_reward(const Problem& problem, const Chain& chain, std::span<const double> times) {
  double sum = 0.0;
  for (int k = 0; k < chain.size(); ++k) sum += reward_at(problem.task(chain.tasks[k]), times[k]);
  return sum;
}

void make_feasible(const Chain& chain, std::vector<double>& times) {
  for (int k = 0; k < chain.size(); ++k) times[k] = std::clamp(times[k], chain.lower[k], chain.upper[k]);
  for (int k = 1; k < chain.size(); ++k) times[k] = std::max(times[k], chain.earliest_next(k - 1, times[k - 1]));
}

Retimed retime_earliest(const Problem& problem, const Chain& chain) {
  Retimed r{.times = chain.lower, .method = RetimeMethod::earliest};
  r.reward = total_reward(problem, chain, r.times);
  r.proved = std::all_of(chain.tasks.begin(), chain.tasks.end(),
                         [&](TaskIndex j) { return reward_non_increasing(problem.task(j)); });
  return r;
}

bool concave_piecewise_linear(const Task& task) {
  if (!reward_piecewise_linear(task)) return false;
  const std::vector<ScorePoint> bp = reward_breakpoints(task);
  double slope = std::numeric_limits<double>::infinity();
  for (std::size_t k = 1; k < bp.size(); ++k) {
    const double s = (bp[k].r - bp[k - 1].r) / (bp[k].t - bp[k - 1].t);
    if (s > slope + 1e-12 * std::max(1.0, std::abs(slope))) return false;
    slope = s;
  }
  return true;
}

bool smooth(const Task& task) {
  const ScoreFunction& f = task.score;
  return f.kind == ScoreFunction::Kind::exponential ||
         (f.kind == ScoreFunction::Kind::revisit && f.shape == ScoreFunction::Shape::gaussian);
}

}  // namespace detail

bool applicable(const Problem& problem, const Chain& chain, RetimeMethod method) {
  auto all = [&](auto pred) {
    return std::all_of(chain.tasks.begin(), chain.tasks.end(), [&](TaskIndex j) { return pred(problem.task(j)); });
  };
  // dp, lp and ipopt take each leg as a constant separation tau_{k+1} - tau_k
  // >= gap_k; a moving leg's separation depends on tau_k (the intercept).
  const bool constant_separations = !chain.has_moving_leg();
  switch (method) {
    case RetimeMethod::automatic:
    case RetimeMethod::earliest:  // always feasible; optimal only for non-increasing rewards
    case RetimeMethod::ascent: return true;
    case RetimeMethod::dp:
    case RetimeMethod::lp:
    case RetimeMethod::ipopt:
      if (!constant_separations) return false;
      break;
  }
  switch (method) {
    case RetimeMethod::automatic:
    case RetimeMethod::earliest:
    case RetimeMethod::ascent: return true;
    case RetimeMethod::dp: return all([](const Task& t) { return reward_piecewise_linear(t); });
    case RetimeMethod::lp: return all([](const Task& t) { return detail::concave_piecewise_linear(t); });
    case RetimeMethod::ipopt:
      return all([](const Task& t) { return detail::smooth(t) || detail::concave_piecewise_linear(t); });
  }
  return false;
}

std::optional<Retimed> retime_path(const Problem& problem, AgentIndex agent, std::span<const TaskIndex> order,
                                   RetimeMethod method, std::span<const double> start) {
  std::optional<Chain> chain = make_chain(problem, agent, order);
  if (!chain) return std::nullopt;
  if (!applicable(problem, *chain, method)) {
    throw std::invalid_argument(std::string("re-timing method ") + to_string(method) +
                                (chain->has_moving_leg() ? " does not apply to a path with a moving target"
                                                         : " does not apply to the score kinds of this path"));
  }
  if (!start.empty() && start.size() != order.size()) throw std::invalid_argument("re-timing: start size");
  switch (method) {
    case RetimeMethod::earliest: return detail::retime_earliest(problem, *chain);
    case RetimeMethod::dp: return detail::retime_dp(problem, *chain);
    case RetimeMethod::lp: return detail::retime_lp(problem, *chain);
    case RetimeMethod::ipopt: return detail::retime_ipopt(problem, *chain, start);
    case RetimeMethod::ascent: return detail::retime_ascent(problem, *chain, start);
    case RetimeMethod::automatic: break;
  }
  Retimed earliest = detail::retime_earliest(problem, *chain);
  if (earliest.proved) return earliest;
  if (applicable(problem, *chain, RetimeMethod::dp)) return detail::retime_dp(problem, *chain);
  if (chain->has_moving_leg()) {
    // No constant separations for the DP on samples or Ipopt: local ascent.
    Retimed local = detail::retime_ascent(problem, *chain, start);
    local.proved = false;
    return local;
  }
  // No exact method: the best of local searches from the given times and
  // from the global DP on sampled rewards.
  Retimed best = detail::retime_ascent(problem, *chain, start);
  const Retimed sampled = detail::retime_sampled_dp(problem, *chain);
  Retimed polished = detail::retime_ascent(problem, *chain, sampled.times);
  if (applicable(problem, *chain, RetimeMethod::ipopt)) {
    Retimed ip = detail::retime_ipopt(problem, *chain, polished.times);
    if (ip.reward > polished.reward) polished = std::move(ip);
  }
  if (polished.reward > best.reward) best = std::move(polished);
  best.proved = false;
  return best;
}

}  // namespace teamtask::timing
