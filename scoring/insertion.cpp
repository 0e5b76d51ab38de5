#include "scoring/insertion.hpp"

#include <algorithm>
#include <cassert>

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

void PathState::rebuild_gaps() {
  const Agent& a = problem_->agent(agent_);
  const std::size_t m = tasks_.size();
  const bool path_fuel = problem_->fuel_model() == FuelModel::path;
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
    prev_pos_[k + 1] = t.pos;
    next_time_[k] = times_[k];
    next_pos_[k] = t.pos;
  }
  next_time_[m] = a.return_by.value_or(std::numeric_limits<double>::infinity());
  next_pos_[m] = a.home();
  for (std::size_t n = 0; n <= m; ++n) {
    // The last gap replaces the return leg only when a return is flown and
    // the path is non-empty (an idle agent flies nothing, docs/spec.md §2).
    const bool has_leg = n < m || (a.return_by.has_value() && m > 0);
    replaced_leg_[n] = (path_fuel && has_leg) ? problem_->distance(prev_pos_[n], next_pos_[n]) : 0.0;
  }
}

Insertion PathState::gap_insertion(TaskIndex j, int n) const {
  const Task& task = problem_->task(j);
  if (!may_fit(j, n)) return {};
  return gap_insertion(j, n, problem_->distance(prev_pos_[n], task.pos));
}

bool PathState::may_fit(TaskIndex j, int n) const {
  // Travel times are >= 0, so the window [lo, hi] lies inside this one: a
  // test without square roots that rejects exactly a subset of what the full
  // test rejects (floating +, - and max/min are monotone).
  const Task& task = problem_->task(j);
  return !(std::max(task.start, prev_finish_[n]) >
           std::min(task.end, next_time_[n] - task.duration) + kTimeTolerance);
}

Insertion PathState::gap_insertion(TaskIndex j, int n, double d_in) const {
  const Task& task = problem_->task(j);
  const Agent& a = problem_->agent(agent_);
  const int m = size();
  const double lo = std::max(task.start, prev_finish_[n] + d_in / velocity_);
  if (lo > task.end + kTimeTolerance) return {};
  const bool bounded_after = n < m || a.return_by.has_value();
  double d_out = 0.0;
  double hi = task.end;
  if (bounded_after) {
    d_out = problem_->distance(task.pos, next_pos_[n]);
    hi = std::min(hi, next_time_[n] - task.duration - d_out / velocity_);
  }
  if (lo > hi + kTimeTolerance) return {};
  const double fuel =
      problem_->fuel_model() == FuelModel::constant
          ? a.fuel * problem_->distance(a.start, task.pos)
          : a.fuel * (d_in + (bounded_after ? d_out : 0.0) - replaced_leg_[n]);
  double t = lo;
  double r = 0.0;
  if (timing_ == InsertionTiming::earliest || problem_->reward_non_increasing(j)) {
    r = reward(task, lo);
  } else {
    const timing::TimedReward best = timing::best_time(task, lo, hi);  // eq. 2.2
    t = best.time;
    r = best.reward;
  }
  return Insertion{.position = n, .time = t, .lo = lo, .hi = hi, .marginal = r - fuel};
}

Insertion PathState::best_insertion(TaskIndex j) const {
  const Task& task = problem_->task(j);
  const bool constant_fuel = problem_->fuel_model() == FuelModel::constant;
  const double latest = task.end + kTimeTolerance;
  const bool monotone = problem_->reward_non_increasing(j);
  Insertion best;
  double best_lo = std::numeric_limits<double>::infinity();
  for (int n = 0; n <= size(); ++n) {
    // prev_finish_ is non-decreasing along the path: once it passes the
    // window end no later gap can be feasible either.
    if (prev_finish_[n] > latest) break;
    const double d_in = problem_->distance(prev_pos_[n], task.pos);
    // Constant fuel: the marginal fuel is the same for every gap and the
    // reward never increases with time, so a gap whose earliest start is not
    // before the best one's cannot score strictly more: skip it without exp().
    if (constant_fuel && monotone && !(std::max(task.start, prev_finish_[n] + d_in / velocity_) < best_lo)) {
      continue;
    }
    const Insertion here = gap_insertion(j, n, d_in);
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
  rebuild_gaps();
}

void PathState::remove(TaskIndex j) {
  const auto it = std::find(tasks_.begin(), tasks_.end(), j);
  if (it == tasks_.end()) return;
  times_.erase(times_.begin() + (it - tasks_.begin()));
  tasks_.erase(it);
  rebuild_gaps();
}

void PathState::clear() {
  tasks_.clear();
  times_.clear();
  rebuild_gaps();
}

}  // namespace teamtask::scoring
