#include "verify/timing.hpp"

#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "verify/detail.hpp"

namespace teamtask::verify {
namespace {

constexpr double kGolden = 0.6180339887498949;
constexpr int kGoldenSteps = 80;  ///< shrinks a bracket by 0.618^80 ~ 1e-17
constexpr int kRefined = 4;       ///< best samples refined by golden sections
constexpr int kAgsEvaluations = 400;

struct Best {
  double t = 0.0;
  double r = -1.0;
  void offer(const Task& task, double at) {
    const double v = detail::reward(task, at);
    if (v > r || (v == r && at < t)) {
      t = at;
      r = v;
    }
  }
};

/// Golden-section search for a local maximum in [a, b]; offers every point it evaluates.
void golden(const Task& task, double a, double b, Best& best) {
  double c = b - kGolden * (b - a);
  double d = a + kGolden * (b - a);
  double fc = detail::reward(task, c);
  double fd = detail::reward(task, d);
  for (int k = 0; k < kGoldenSteps && b - a > 1e-12 * std::max(1.0, std::fabs(a)); ++k) {
    if (fc >= fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - kGolden * (b - a);
      fc = detail::reward(task, c);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + kGolden * (b - a);
      fd = detail::reward(task, d);
    }
  }
  best.offer(task, c);
  best.offer(task, d);
}

double ags_objective(unsigned /*n*/, const double* x, double* /*grad*/, void* data) {
  return detail::reward(*static_cast<const Task*>(data), x[0]);
}

/// NLopt's AGS (Sergeyev-Grishagin, 1-D global with Hilbert-curve reduction).
void ags(const Task& task, double lo, double hi, Best& best) {
  nlopt::opt opt(nlopt::GN_AGS, 1);
  opt.set_lower_bounds(std::vector<double>{lo});
  opt.set_upper_bounds(std::vector<double>{hi});
  opt.set_max_objective(ags_objective, const_cast<Task*>(&task));
  opt.set_maxeval(kAgsEvaluations);
  std::vector<double> x{0.5 * (lo + hi)};
  double value = 0.0;
  try {
    opt.optimize(x, value);
    best.offer(task, std::clamp(x[0], lo, hi));
  } catch (const std::exception&) {
    // AGS failing is not a verdict; the sampling result stands
  }
}

}  // namespace

std::pair<double, double> resolve_best_time(const Task& task, double lo, double hi,
                                            const TimingAuditOptions& options) {
  hi = std::max(lo, hi);
  Best best;
  best.offer(task, lo);
  best.offer(task, hi);
  if (hi > lo) {
    const int n = std::max(2, options.samples);
    const double h = (hi - lo) / n;
    std::vector<std::pair<double, int>> ranked;  // (reward, sample)
    ranked.reserve(static_cast<std::size_t>(n) + 1);
    for (int k = 0; k <= n; ++k) {
      const double t = k == n ? hi : lo + h * k;
      ranked.emplace_back(detail::reward(task, t), k);
      best.offer(task, t);
    }
    const int keep = std::min<int>(kRefined, static_cast<int>(ranked.size()));
    std::partial_sort(ranked.begin(), ranked.begin() + keep, ranked.end(),
                      [](const auto& a, const auto& b) { return a.first > b.first; });
    for (int k = 0; k < keep; ++k) {
      const double t = lo + h * ranked[static_cast<std::size_t>(k)].second;
      golden(task, std::max(lo, t - h), std::min(hi, t + h), best);
    }
    ags(task, lo, hi, best);
  }
  return {best.t, best.r};
}

InsertionAudit audit_insertions(const Problem& problem, const SolutionRecord& solution,
                                const TimingAuditOptions& options) {
  InsertionAudit audit;
  for (std::size_t k = 0; k < solution.insertions.size(); ++k) {
    const InsertionRecord& e = solution.insertions[k];
    const std::string who = "insertion " + std::to_string(k) + " (agent " + std::to_string(e.agent) +
                            ", task " + std::to_string(e.task) + ")";
    const TaskIndex j = problem.task_index(e.task);
    if (j == kNone) {
      if (!audit.violation) audit.violation = Violation{ViolationKind::insertion_reward, who + ": unknown task"};
      continue;
    }
    const Task& task = problem.task(j);
    ++audit.checked;
    // A window is feasible when lo <= hi + kTimeTolerance (docs/spec.md §2's
    // tolerance; the insertion then starts at lo). Anything more inverted,
    // or not a number, is a recorded window no insertion can have had.
    if (!(e.lo <= e.hi + kTimeTolerance)) {
      if (!audit.violation) {
        audit.violation = Violation{ViolationKind::insertion_window,
                                    who + ": recorded window [" + detail::num(e.lo) + ", " +
                                        detail::num(e.hi) + "] is inverted (lo exceeds hi by " +
                                        detail::num(e.lo - e.hi) + ")" + detail::time_tolerance()};
      }
      continue;
    }
    const double hi = std::max(e.lo, e.hi);  // within the tolerance: the single point lo
    if (!(e.time >= e.lo - kTimeTolerance && e.time <= hi + kTimeTolerance)) {
      if (!audit.violation) {
        audit.violation = Violation{ViolationKind::insertion_window,
                                    who + ": time " + detail::num(e.time) + " is outside its window [" +
                                        detail::num(e.lo) + ", " + detail::num(hi) + "]"};
      }
      continue;
    }
    const double actual = detail::reward(task, e.time);
    const double scale = std::max(1.0, std::fabs(actual));
    if (std::fabs(actual - e.reward) > kObjectiveTolerance * scale) {
      if (!audit.violation) {
        audit.violation = Violation{ViolationKind::insertion_reward,
                                    who + ": recorded reward " + detail::num(e.reward) + " but c_j(" +
                                        detail::num(e.time) + ") = " + detail::num(actual)};
      }
      continue;
    }
    const auto [best_t, best_r] = resolve_best_time(task, e.lo, hi, options);
    const double shortfall = std::max(0.0, best_r - actual);
    if (shortfall > audit.worst_shortfall) {
      audit.worst_shortfall = shortfall;
      audit.worst = k;
      audit.worst_best_time = best_t;
    }
    if (shortfall > options.tolerance * std::max(1.0, best_r) && !audit.violation) {
      audit.violation = Violation{ViolationKind::insertion_shortfall,
                                  who + ": time " + detail::num(e.time) + " scores " + detail::num(actual) +
                                      " but " + detail::num(best_t) + " in the window [" + detail::num(e.lo) +
                                      ", " + detail::num(hi) + "] scores " + detail::num(best_r)};
    }
  }
  return audit;
}

}  // namespace teamtask::verify
