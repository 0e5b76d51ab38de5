#include "scoring/insertion.hpp"

#include <algorithm>
#include <cassert>

#include "scoring/path_score.hpp"

namespace teamtask::scoring {

PathState::PathState(const Problem& problem, AgentIndex agent)
    : problem_(&problem), agent_(agent), velocity_(problem.agent(agent).velocity) {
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
    // the path is non-empty (an idle agent flies nothing, SPEC 2).
    const bool has_leg = n < m || (a.return_by.has_value() && m > 0);
    replaced_leg_[n] = (path_fuel && has_leg) ? problem_->distance(prev_pos_[n], next_pos_[n]) : 0.0;
  }
}

Insertion PathState::best_insertion(TaskIndex j) const {
  const Task& task = problem_->task(j);
  const Agent& a = problem_->agent(agent_);
  const int m = size();
  const bool path_fuel = problem_->fuel_model() == FuelModel::path;
  const bool returns = a.return_by.has_value();
  const double latest = task.end + kTimeTolerance;

  Insertion best;
  double best_lo = std::numeric_limits<double>::infinity();
  for (int n = 0; n <= m; ++n) {
    // prev_finish_ is non-decreasing along the path: once it passes the
    // window end no later gap can be feasible either.
    if (prev_finish_[n] > latest) break;
    const double d_in = problem_->distance(prev_pos_[n], task.pos);
    const double lo = std::max(task.start, prev_finish_[n] + d_in / velocity_);
    if (lo > latest) continue;
    const bool bounded_after = n < m || returns;
    double d_out = 0.0;
    double hi = task.end;
    if (bounded_after) {
      d_out = problem_->distance(task.pos, next_pos_[n]);
      hi = std::min(hi, next_time_[n] - task.duration - d_out / velocity_);
    }
    if (lo > hi + kTimeTolerance) continue;
    if (!path_fuel) {
      // Constant fuel: the marginal fuel is the same for every gap, so the
      // gap with the highest reward wins (first on ties). The reward never
      // increases with time, so a gap whose lo is not earlier than the best
      // one's cannot win and needs no exp().
      if (lo < best_lo) {
        const double r = reward(task, lo);
        if (best.position == kNone || r > best.marginal) {
          best = Insertion{.position = n, .time = lo, .marginal = r};
        }
        best_lo = lo;
      }
      continue;
    }
    const double added = d_in + (bounded_after ? d_out : 0.0) - replaced_leg_[n];
    const double marginal = reward(task, lo) - a.fuel * added;
    if (marginal > best.marginal) {
      best = Insertion{.position = n, .time = lo, .marginal = marginal};
    }
  }
  if (!path_fuel && best.position != kNone) {
    best.marginal -= a.fuel * problem_->distance(a.start, task.pos);
  }
  return best;
}

void PathState::insert(TaskIndex j, int position, double time) {
  assert(position >= 0 && position <= size());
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
