#include "timing/best_time.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace teamtask::timing {
namespace {

int active_peaks(const ScoreFunction& f) {
  return static_cast<int>(std::count_if(f.peaks.begin(), f.peaks.end(),
                                        [](const ScorePeak& p) { return p.weight > 0.0; }));
}

/// Best of the window ends and the breakpoints inside (a piecewise-linear
/// function attains its maximum over an interval at one of them). The knots
/// are visited in place (no allocation: this is the inner loop of bundle
/// building); ties go to the earliest time.
TimedReward best_breakpoint(const Task& task, double lo, double hi) {
  TimedReward best{lo, reward_at(task, lo)};
  auto offer = [&](double t) {
    if (t <= lo || t >= hi) return;
    const double r = reward_at(task, t);
    if (r > best.reward || (r == best.reward && t < best.time)) best = {t, r};
  };
  const ScoreFunction& f = task.score;
  if (f.kind == ScoreFunction::Kind::piecewise) {
    for (const ScorePoint& p : f.points) offer(p.t);
  } else if (f.kind == ScoreFunction::Kind::revisit) {
    for (const ScorePeak& p : f.peaks) {
      offer(p.time - p.width);
      offer(p.time);
      offer(p.time + p.width);
    }
  } else if (f.kind == ScoreFunction::Kind::linear && f.slope > 0.0) {
    offer(task.start + task.value / f.slope);
  }
  if (const double r = reward_at(task, hi); r > best.reward) best = {hi, r};
  return best;
}

TimedReward at(const Task& task, double t) { return {t, reward_at(task, t)}; }

}  // namespace

bool has_closed_form(const Task& task) {
  if (reward_non_increasing(task) || reward_piecewise_linear(task)) return true;
  const ScoreFunction& f = task.score;
  return f.kind == ScoreFunction::Kind::revisit && active_peaks(f) <= 1;
}

TimingSolver preferred_solver(const Task& task) {
  return has_closed_form(task) ? TimingSolver::closed_form : TimingSolver::global;
}

TimedReward best_time(const Task& task, double lo, double hi, TimingSolver solver) {
  hi = std::max(lo, hi);
  if (solver == TimingSolver::global) return best_time_global(task, lo, hi);
  // The closed forms, in the order of has_closed_form (one pass: this is
  // the inner loop of bundle building).
  const ScoreFunction& f = task.score;
  if (reward_non_increasing(task)) return at(task, lo);
  if (f.kind == ScoreFunction::Kind::linear) return at(task, hi);  // slope < 0: increasing
  if (reward_piecewise_linear(task)) return best_breakpoint(task, lo, hi);
  if (active_peaks(f) <= 1) {
    // Gaussian revisit with one active peak: unimodal, maximal nearest the peak.
    const auto peak = std::find_if(f.peaks.begin(), f.peaks.end(),
                                   [](const ScorePeak& p) { return p.weight > 0.0; });
    return at(task, peak == f.peaks.end() ? lo : std::clamp(peak->time, lo, hi));
  }
  if (solver == TimingSolver::closed_form) {
    throw std::invalid_argument(std::string("no closed-form timing for a ") +
                                to_string(task.score.kind) + " score with several peaks");
  }
  return best_time_global(task, lo, hi);
}

}  // namespace teamtask::timing
