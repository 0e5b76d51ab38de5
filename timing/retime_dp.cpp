// Exact re-timing of a fixed order with piecewise-linear rewards by dynamic
// programming over breakpoints. With F_k(t) the best reward of positions
// 1..k when position k starts at t, and G_k its running maximum
// (G_k(t) = max_{s <= t} F_k(s): position k may start at any earlier time),
//   F_1(t)     = c_1(t)                                  on [L_1, U_1]
//   F_{k+1}(t) = c_{k+1}(t) + G_k(min(t - gap_k, U_k))    on [L_{k+1}, U_{k+1}]
// All are continuous piecewise linear, so each is exact as a breakpoint list
// (at most the sum of the rewards' breakpoints). The optimum is G_m(U_m); the
// times are recovered backwards, each the earliest maximiser of F_k on
// [L_k, min(U_k, tau_{k+1} - gap_k)].

// For other rewards (retime_sampled_dp) the same programme runs on their
// piecewise-linear interpolation at dense samples: a global heuristic whose
// times are then polished on the true rewards (retime.cpp).

#include <algorithm>

#include "timing/piecewise_linear.hpp"
#include "timing/retime.hpp"

namespace teamtask::timing::detail {
namespace {

constexpr int kSamplesPerWindow = 400;

/// The optimal times of the chain for the piecewise-linear rewards `rewards`
/// (one per position, each on [lower_k, upper_k]).
std::vector<double> dp_times(const Chain& chain, const std::vector<PiecewiseLinear>& rewards) {
  const int m = chain.size();
  std::vector<double> times(static_cast<std::size_t>(m));
  std::vector<PiecewiseLinear> best_at(m);  // F_k
  PiecewiseLinear prefix;                   // G_{k-1}
  for (int k = 0; k < m; ++k) {
    const PiecewiseLinear& reward = rewards[static_cast<std::size_t>(k)];
    if (k == 0) {
      best_at[k] = reward;
    } else {
      // G_{k-1} is constant beyond U_{k-1}; restricted() extends it so.
      const PiecewiseLinear before = prefix.shifted(chain.gap[k - 1]).restricted(chain.lower[k], chain.upper[k]);
      best_at[k] = reward + before;
    }
    prefix = best_at[k].running_max();
  }
  double bound = chain.upper[m - 1];
  for (int k = m; k-- > 0;) {
    const ScorePoint p = best_at[k].argmax(chain.lower[k], std::max(chain.lower[k], bound));
    times[k] = p.t;
    if (k > 0) bound = std::min(chain.upper[k - 1], p.t - chain.gap[k - 1]);
  }
  return times;
}

}  // namespace

Retimed retime_dp(const Problem& problem, const Chain& chain) {
  Retimed out{.proved = true, .method = RetimeMethod::dp};
  std::vector<PiecewiseLinear> rewards;
  for (int k = 0; k < chain.size(); ++k) {
    const Task& task = problem.task(chain.tasks[k]);
    rewards.push_back(PiecewiseLinear(reward_breakpoints(task)).restricted(chain.lower[k], chain.upper[k]));
  }
  if (chain.size() > 0) out.times = dp_times(chain, rewards);
  out.reward = total_reward(problem, chain, out.times);
  return out;
}

Retimed retime_sampled_dp(const Problem& problem, const Chain& chain) {
  Retimed out{.proved = false, .method = RetimeMethod::ascent};
  std::vector<PiecewiseLinear> rewards;
  for (int k = 0; k < chain.size(); ++k) {
    const Task& task = problem.task(chain.tasks[k]);
    const double lo = chain.lower[k];
    const double hi = chain.upper[k];
    std::vector<double> at;
    for (int s = 0; s <= kSamplesPerWindow; ++s) at.push_back(lo + (hi - lo) * s / kSamplesPerWindow);
    for (const ScorePeak& p : task.score.peaks) {  // revisit peaks are sampled exactly
      if (p.time > lo && p.time < hi) at.push_back(p.time);
    }
    std::sort(at.begin(), at.end());
    at.erase(std::unique(at.begin(), at.end()), at.end());
    std::vector<ScorePoint> points;
    points.reserve(at.size());
    for (const double t : at) points.push_back({t, reward_at(task, t)});
    rewards.emplace_back(std::move(points));
  }
  if (chain.size() > 0) out.times = dp_times(chain, rewards);
  out.reward = total_reward(problem, chain, out.times);
  return out;
}

}  // namespace teamtask::timing::detail
