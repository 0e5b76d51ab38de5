#include "solvers/cbba/agent_state.hpp"

#include <cassert>
#include <utility>

#include "solvers/cbba/bundle.hpp"

namespace teamtask::cbba {

AgentState::AgentState(const Problem& problem, AgentIndex self, int dense_slot_tasks)
    : problem_(&problem),
      self_(self),
      path_(problem, self),
      z_(static_cast<std::size_t>(problem.num_tasks()), kNone),
      y_(static_cast<std::size_t>(problem.num_tasks()), 0.0),
      s_(static_cast<std::size_t>(problem.num_agents()), 0),
      won_(problem.num_agents(), problem.num_tasks()),
      touched_((static_cast<std::size_t>(problem.num_tasks()) + 63) / 64, 0) {
  // The lazy cache needs c_ij never to grow along the bundle: constant fuel
  // and legs obeying the triangle inequality (bundle.hpp).
  if (problem.fuel_model() == FuelModel::constant && legs_obey_triangle_inequality(problem)) {
    lazy_bids.emplace(problem, self, dense_slot_tasks);
  } else {
    levels.resize(static_cast<std::size_t>(bundle_capacity(problem)));
  }
  prefixes_.reserve(static_cast<std::size_t>(bundle_capacity(problem)) + 1);
}

void AgentState::push_bundle(TaskIndex j, double score, double bid, int position, double time) {
  assert(static_cast<int>(bundle_.size()) < bundle_capacity(*problem_));
  bundle_.push_back(j);
  bundle_bids_.push_back(bid);
  bundle_scores_.push_back(score);
  bundle_positions_.push_back(position);
  bundle_times_.push_back(time);
  path_.insert(j, position, time);
}

void AgentState::truncate_bundle(int n) {
  assert(n >= 0 && n <= static_cast<int>(bundle_.size()));
  if (n == static_cast<int>(bundle_.size())) return;
  released_.assign(bundle_.begin() + n, bundle_.end());
  while (static_cast<int>(bundle_.size()) > n) {
    path_.remove(bundle_.back());
    bundle_.pop_back();
    bundle_bids_.pop_back();
    bundle_scores_.pop_back();
    bundle_positions_.pop_back();
    bundle_times_.pop_back();
  }
  if (valid_levels > n + 1) valid_levels = n + 1;
  if (prefixes_valid_ > n + 1) prefixes_valid_ = n + 1;
  if (lazy_bids) lazy_bids->truncate(n, released_);
}

const scoring::PathState& AgentState::prefix_path(int n) {
  assert(n >= 0 && n <= static_cast<int>(bundle_.size()));
  if (n == static_cast<int>(bundle_.size())) return path_;
  while (prefixes_valid_ <= n) {
    const auto k = static_cast<std::size_t>(prefixes_valid_);
    if (k == 0) {
      if (prefixes_.empty()) prefixes_.emplace_back(*problem_, self_);  // never changes
    } else {
      // Replays the insert of b_ik into the prefix k-1 (times never move).
      if (prefixes_.size() <= k) {
        prefixes_.push_back(prefixes_[k - 1]);  // capacity reserved: no reallocation
      } else {
        prefixes_[k] = prefixes_[k - 1];
      }
      prefixes_[k].insert(bundle_[k - 1], bundle_positions_[k - 1], bundle_times_[k - 1]);
    }
    ++prefixes_valid_;
  }
  return prefixes_[static_cast<std::size_t>(n)];
}

void AgentState::mark_published() {
  for (const Row& r : changed_) {
    touched_[static_cast<std::size_t>(r.task) >> 6] &= ~(std::uint64_t{1} << (static_cast<unsigned>(r.task) & 63U));
  }
  // The early rounds change many rows, the later ones few: give back what
  // a large round left (docs/cbba.md, "Memory at 1000 x 10000").
  const std::size_t used = changed_.size();
  changed_.clear();
  if (changed_.capacity() > 4 * used + 64) {
    changed_.shrink_to_fit();
    changed_.reserve(used);
  }
}

void AgentState::begin_staging(StagedRows& scratch) {
  // The rows are the published ones only if nothing changed since.
  assert(tracking_ && changed_.empty() && staged_z_ == nullptr && !kept_staged_);
  const auto nt = static_cast<std::size_t>(num_tasks());
  if (scratch.z.size() < nt) {
    scratch.z.resize(nt);
    scratch.y.resize(nt);
  }
  staged_z_ = scratch.z.data();
  staged_y_ = scratch.y.data();
}

void AgentState::end_staging() {
  assert(staged_z_ != nullptr);
  for (Row& r : changed_) {
    r.z = staged_z_[r.task];
    r.y = staged_y_[r.task];
  }
  staged_z_ = nullptr;
  staged_y_ = nullptr;
  kept_staged_ = true;
}

void AgentState::apply_staged() {
  assert(staged_z_ == nullptr);
  if (!kept_staged_) return;
  kept_staged_ = false;
  // Every entry is staged (begin_staging found none): swap in the staged
  // value, keep the published one.
  for (Row& r : changed_) {
    std::swap(r.z, z_[static_cast<std::size_t>(r.task)]);
    std::swap(r.y, y_[static_cast<std::size_t>(r.task)]);
  }
}

void AgentState::trim_log(long long e) {
  if (e <= log_base_) return;
  const auto drop = static_cast<std::size_t>(e - log_base_);
  assert(drop <= log_.size());
  log_.erase(log_.begin(), log_.begin() + static_cast<std::ptrdiff_t>(drop));
  log_base_ = e;
  if (log_.capacity() > 4 * log_.size() + 64) log_.shrink_to_fit();  // as in mark_published
}

}  // namespace teamtask::cbba
