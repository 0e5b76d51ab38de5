// The global 1-D timing solver: NLopt's GN_DIRECT_L (locally biased DIviding
// RECTangles, Gablonsky & Kelley 2001) over [lo, hi], then a bounded local
// polish (LN_COBYLA) from its best point. DIRECT never samples the window's
// ends, so both ends are candidates too. Deterministic: no random start.

#include <nlopt.hpp>

#include <algorithm>
#include <vector>

#include "timing/best_time.hpp"

namespace teamtask::timing {
namespace {

constexpr int kDirectEvaluations = 300;  ///< ~50 us (docs/dependencies.md)
constexpr int kPolishEvaluations = 60;
constexpr double kTimeTolerance = 1e-9;  ///< absolute, s

double objective(unsigned /*n*/, const double* x, double* /*grad*/, void* data) {
  return reward_at(*static_cast<const Task*>(data), x[0]);
}

/// Runs `algorithm` from x0 and returns the best point it saw (NLopt keeps
/// the best; a stop by evaluation count still reports it).
double run(nlopt::algorithm algorithm, const Task& task, double lo, double hi, double x0, int evaluations) {
  nlopt::opt opt(algorithm, 1);
  opt.set_lower_bounds(std::vector<double>{lo});
  opt.set_upper_bounds(std::vector<double>{hi});
  opt.set_max_objective(objective, const_cast<Task*>(&task));
  opt.set_maxeval(evaluations);
  opt.set_xtol_abs(kTimeTolerance);
  std::vector<double> x{x0};
  double value = 0.0;
  try {
    opt.optimize(x, value);
  } catch (const std::exception&) {
    // roundoff-limited or forced stops still leave the best point in x
  }
  return std::clamp(x[0], lo, hi);
}

}  // namespace

TimedReward best_time_global(const Task& task, double lo, double hi, bool polish) {
  hi = std::max(lo, hi);
  TimedReward best{lo, reward_at(task, lo)};
  auto consider = [&](double t) {
    const double r = reward_at(task, t);
    if (r > best.reward || (r == best.reward && t < best.time)) best = {t, r};
  };
  consider(hi);
  if (hi - lo <= kTimeTolerance) return best;
  double t = run(nlopt::GN_DIRECT_L, task, lo, hi, 0.5 * (lo + hi), kDirectEvaluations);
  consider(t);
  if (polish) {
    t = run(nlopt::LN_COBYLA, task, lo, hi, best.time, kPolishEvaluations);
    consider(t);
  }
  return best;
}

}  // namespace teamtask::timing
