#include "scoring/insertion.hpp"

#include <algorithm>
#include <cassert>

#include "model/motion.hpp"
#include "scoring/path_score.hpp"
#include "timing/best_time.hpp"

namespace teamtask::scoring {

PathState::PathState(const Problem& problem, AgentIndex agent, InsertionTiming timing)
    : problem_(&problem), agent_(agent), timing_(timing), velocity_(problem.agent(agent).velocity) {
  rebuild_gaps();
}

bool PathState::contains(TaskIndex j) const {
  return std::find(tasks_.begin(), tasks_.end(), j) != tasks_.end();
}

namespace {

/// The distance gap n flies from its previous stop to its next one (`path`
/// fuel), 0 where no leg is flown: the one formula of rebuild_gaps, insert
/// and remove, so that an incremental update gives the same bits as a rebuild.
double replaced_leg(const Problem& problem, AgentIndex agent, std::span<const TaskIndex> tasks,
                    const std::vector<double>& prev_finish, const std::vector<Point>& prev_pos,
                    const std::vector<double>& next_time, const std::vector<Point>& next_pos,
                    std::size_t n) {
  const Agent& a = problem.agent(agent);
  const std::size_t m = tasks.size();
  // The last gap replaces the return leg only when a return is flown and
  // the path is non-empty (an idle agent flies nothing, docs/spec.md §2).
  const bool has_leg = n < m || (a.return_by.has_value() && m > 0);
  if (!(problem.fuel_model() == FuelModel::path && has_leg)) return 0.0;
  if (n < m && problem.moves(tasks[n])) {
    // The leg to a moving stop: to its intercept, then shadowing it up to its start.
    return flown_to(problem, agent, prev_pos[n], prev_finish[n], tasks[n], next_time[n]);
  }
  return problem.distance(prev_pos[n], next_pos[n]);
}

}  // namespace

void PathState::rebuild_gaps() {
  const Agent& a = problem_->agent(agent_);
  const std::size_t m = tasks_.size();
  prev_finish_.resize(m + 1);
  prev_pos_.resize(m + 1);
  next_time_.resize(m + 1);
  next_pos_.resize(m + 1);
  replaced_leg_.resize(m + 1);
  prev_finish_[0] = a.avail;
  prev_pos_[0] = a.start;
  for (std::size_t k = 0; k < m; ++k) {
    const Task& t = problem_->task(tasks_[k]);
    prev_finish_[k + 1] = times_[k] + t.duration;
    // A moving task is left from where it is at the end of its service and
    // met where it is at its start time (docs/spec.md §4); static: t.pos.
    prev_pos_[k + 1] = departure_point(*problem_, tasks_[k], times_[k]);
    next_time_[k] = times_[k];
    next_pos_[k] = task_position(*problem_, tasks_[k], times_[k]);
  }
  next_time_[m] = a.return_by.value_or(std::numeric_limits<double>::infinity());
  next_pos_[m] = a.home();
  for (std::size_t n = 0; n <= m; ++n) {
    replaced_leg_[n] = replaced_leg(*problem_, agent_, tasks_, prev_finish_, prev_pos_, next_time_, next_pos_, n);
  }
}

Insertion PathState::gap_insertion(TaskIndex j, int n) const {
  if (!may_fit(j, n)) return {};
  if (problem_->moves(j)) return gap_insertion(j, n, 0.0, earliest_arrival(j, n));
  const double d_in = problem_->distance(prev_pos_[n], problem_->task(j).pos);
  return gap_insertion(j, n, d_in, prev_finish_[n] + d_in / velocity_);
}

double PathState::earliest_arrival(TaskIndex j, int n) const {
  return arrival_time(*problem_, agent_, prev_pos_[n], prev_finish_[n], j);
}

bool PathState::may_fit(TaskIndex j, int n) const {
  // Travel times are >= 0 (an intercept is never before the departure, a
  // latest departure never after the deadline), so the window [lo, hi] lies
  // inside this one: a test without square roots that rejects exactly a
  // subset of what the full test rejects (floating +, - and max/min are
  // monotone).
  const Task& task = problem_->task(j);
  return !(std::max(task.start, prev_finish_[n]) >
           std::min(task.end, next_time_[n] - task.duration) + kTimeTolerance);
}

Insertion PathState::gap_insertion(TaskIndex j, int n, double d_in, double arrive) const {
  const Task& task = problem_->task(j);
  const Agent& a = problem_->agent(agent_);
  const int m = size();
  const bool moving_j = problem_->moves(j);
  const bool moving_next = n < m && problem_->moves(tasks_[n]);
  const double lo = std::max(task.start, arrive);
  if (lo > task.end + kTimeTolerance) return {};
  const bool bounded_after = n < m || a.return_by.has_value();
  double d_out = 0.0;
  double hi = task.end;
  if (bounded_after) {
    if (moving_j) {
      // Leave p_j(t + duration) in time to be at the next stop's position at its start.
      hi = std::min(hi, latest_departure(*problem_, agent_, j, next_pos_[n], next_time_[n]) - task.duration);
    } else {
      // A moving next stop is reachable by its start time iff its position at
      // that time is (the intercept is monotone, docs/spec.md §4 FIFO).
      d_out = problem_->distance(task.pos, next_pos_[n]);
      hi = std::min(hi, next_time_[n] - task.duration - d_out / velocity_);
    }
  }
  if (lo > hi + kTimeTolerance) return {};
  double t = lo;
  double r = 0.0;
  if (timing_ == InsertionTiming::earliest || problem_->reward_non_increasing(j)) {
    r = reward(task, lo);
  } else {
    const timing::TimedReward best = timing::best_time(task, lo, hi);  // eq. 2.2
    t = best.time;
    r = best.reward;
  }
  double fuel = 0.0;
  if (problem_->fuel_model() == FuelModel::constant) {
    // A fuel rate of 0 (the Python port's model, docs/cbba.md "Scale")
    // gives a.fuel * d = a.fuel * 0.0 for every finite d, sign included:
    // the distance is not needed.
    fuel = a.fuel == 0.0 ? a.fuel * 0.0 : a.fuel * problem_->distance(a.start, task.pos);
  } else if (!moving_j && !moving_next) {
    fuel = a.fuel * (d_in + (bounded_after ? d_out : 0.0) - replaced_leg_[n]);
  } else {
    fuel = a.fuel * (moving_path_legs(j, n, t) - replaced_leg_[n]);
  }
  return Insertion{.position = n, .time = t, .lo = lo, .hi = hi, .marginal = r - fuel};
}

double PathState::moving_path_legs(TaskIndex j, int n, double t) const {
  // docs/spec.md §4 `path` fuel: to j's intercept and shadowing it up to t,
  // following it during its duration, then from where it is left to the
  // next stop (its intercept and shadowing up to its start) or home.
  const Agent& a = problem_->agent(agent_);
  const int m = size();
  const double finish = t + problem_->task(j).duration;
  double flown = flown_to(*problem_, agent_, prev_pos_[n], prev_finish_[n], j, t) + follow_distance(*problem_, j);
  const Point leave = departure_point(*problem_, j, t);
  if (n < m) {
    flown += flown_to(*problem_, agent_, leave, finish, tasks_[n], next_time_[n]);
  } else if (a.return_by.has_value()) {
    flown += problem_->distance(leave, next_pos_[n]);
  }
  return flown;
}

Insertion PathState::best_insertion(TaskIndex j) const {
  const Task& task = problem_->task(j);
  const bool constant_fuel = problem_->fuel_model() == FuelModel::constant;
  const double latest = task.end + kTimeTolerance;
  const bool monotone = problem_->reward_non_increasing(j);
  const bool moving = problem_->moves(j);
  Insertion best;
  double best_lo = std::numeric_limits<double>::infinity();
  for (int n = 0; n <= size(); ++n) {
    // prev_finish_ is non-decreasing along the path: once it passes the
    // window end no later gap can be feasible either.
    if (prev_finish_[n] > latest) break;
    // A moving target's intercept costs a square root: reject first what
    // fails even without travel (may_fit; such a gap is infeasible anyway).
    if (moving && !may_fit(j, n)) continue;
    const double d_in = moving ? 0.0 : problem_->distance(prev_pos_[n], task.pos);
    const double arrive = moving ? earliest_arrival(j, n) : prev_finish_[n] + d_in / velocity_;
    // Constant fuel: the marginal fuel is the same for every gap and the
    // reward never increases with time, so a gap whose earliest start is not
    // before the best one's cannot score strictly more: skip it without exp().
    if (constant_fuel && monotone && !(std::max(task.start, arrive) < best_lo)) continue;
    const Insertion here = gap_insertion(j, n, d_in, arrive);
    if (!here.feasible()) continue;
    best_lo = std::min(best_lo, here.lo);
    if (here.marginal > best.marginal || !best.feasible()) best = here;
  }
  return best;
}

Insertion PathState::refresh_after_insert(TaskIndex k, const Insertion& before,
                                          int inserted_at) const {
  // Gaps other than the split one keep their windows and marginals exactly
  // (times never move); the old best survives unless it was the split gap,
  // shifted by one when it lay after it.
  if (before.feasible() && before.position == inserted_at) return best_insertion(k);
  Insertion best = before;
  if (best.feasible() && best.position > inserted_at) ++best.position;
  for (const int n : {inserted_at, inserted_at + 1}) {
    const Insertion here = gap_insertion(k, n);
    if (!here.feasible()) continue;
    if (!best.feasible() || here.marginal > best.marginal ||
        (here.marginal == best.marginal && here.position < best.position)) {
      best = here;
    }
  }
  return best;
}

void PathState::insert(TaskIndex j, int position, double time) {
  assert(position >= 0 && position <= size());
  if (log_ != nullptr) {
    const Insertion window = gap_insertion(j, position);
    log_->push_back({.agent = agent_, .task = j, .lo = window.lo, .hi = window.hi, .time = time,
                     .reward = reward(problem_->task(j), time)});
  }
  tasks_.insert(tasks_.begin() + position, j);
  times_.insert(times_.begin() + position, time);
  // What rebuild_gaps() would give, entry by entry: the new stop j adds the
  // entry after gap `position` (prev_* at position + 1, next_* at
  // position); every other entry moves with its stop. Only gaps position
  // and position + 1 fly new legs, and the last gap's leg depends on the
  // path being non-empty (position + 1 when it was empty).
  const auto p = static_cast<std::ptrdiff_t>(position);
  const Task& t = problem_->task(j);
  prev_finish_.insert(prev_finish_.begin() + p + 1, time + t.duration);
  prev_pos_.insert(prev_pos_.begin() + p + 1, departure_point(*problem_, j, time));
  next_time_.insert(next_time_.begin() + p, time);
  next_pos_.insert(next_pos_.begin() + p, task_position(*problem_, j, time));
  replaced_leg_.insert(replaced_leg_.begin() + p, 0.0);
  for (const std::size_t n : {static_cast<std::size_t>(p), static_cast<std::size_t>(p) + 1}) {
    replaced_leg_[n] = replaced_leg(*problem_, agent_, tasks_, prev_finish_, prev_pos_, next_time_, next_pos_, n);
  }
}

void PathState::remove(TaskIndex j) {
  const auto it = std::find(tasks_.begin(), tasks_.end(), j);
  if (it == tasks_.end()) return;
  const std::ptrdiff_t p = it - tasks_.begin();
  times_.erase(times_.begin() + p);
  tasks_.erase(it);
  // What rebuild_gaps() would give (see insert): the entries of the removed
  // stop go, gaps p and p + 1 become gap p, which flies a new leg (also the
  // last gap's when the path became empty: then p is it).
  prev_finish_.erase(prev_finish_.begin() + p + 1);
  prev_pos_.erase(prev_pos_.begin() + p + 1);
  next_time_.erase(next_time_.begin() + p);
  next_pos_.erase(next_pos_.begin() + p);
  replaced_leg_.erase(replaced_leg_.begin() + p + 1);
  replaced_leg_[static_cast<std::size_t>(p)] = replaced_leg(*problem_, agent_, tasks_, prev_finish_, prev_pos_,
                                                            next_time_, next_pos_, static_cast<std::size_t>(p));
}

void PathState::clear() {
  tasks_.clear();
  times_.clear();
  rebuild_gaps();
}

}  // namespace teamtask::scoring
