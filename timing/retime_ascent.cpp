// Block-coordinate ascent for re-timing with any rewards: sweep the path,
// moving each start time to the best time (best_time.hpp) in the window its
// neighbours leave it, until a sweep gains nothing. Every step keeps the
// times feasible and never lowers the total, so it ends at a coordinate-wise
// optimum (a local optimum in general; not a proof).

#include <algorithm>

#include "timing/best_time.hpp"
#include "timing/retime.hpp"

namespace teamtask::timing::detail {

namespace {
constexpr int kMaxSweeps = 100;
constexpr double kMinGain = 1e-12;
}  // namespace

Retimed retime_ascent(const Problem& problem, const Chain& chain, std::span<const double> start) {
  const int m = chain.size();
  Retimed out{.times = start.empty() ? chain.lower : std::vector<double>(start.begin(), start.end()),
              .proved = false, .method = RetimeMethod::ascent};
  make_feasible(chain, out.times);  // a given start may break the separations
  out.reward = total_reward(problem, chain, out.times);
  for (int sweep = 0; sweep < kMaxSweeps; ++sweep) {
    const double before = out.reward;
    for (int k = 0; k < m; ++k) {
      const Task& task = problem.task(chain.tasks[k]);
      const double lo =
          k == 0 ? chain.lower[0] : std::max(chain.lower[k], chain.earliest_next(k - 1, out.times[k - 1]));
      const double hi =
          k + 1 == m ? chain.upper[k] : std::min(chain.upper[k], chain.latest_prev(k, out.times[k + 1]));
      const TimedReward here = best_time(task, lo, hi);
      if (here.reward > reward_at(task, out.times[k])) out.times[k] = here.time;
    }
    out.reward = total_reward(problem, chain, out.times);
    if (out.reward <= before + kMinGain) break;
  }
  return out;
}

}  // namespace teamtask::timing::detail
