// The checker's driver: structure, objective, schedule,
// then the reported objective and bound (docs/verify.md).

#include "verify/check.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "model/error.hpp"
#include "verify/detail.hpp"

namespace teamtask::verify {
namespace {

constexpr std::array<std::pair<ViolationKind, const char*>, 18> kNames{{
    {ViolationKind::instance_mismatch, "instance_mismatch"},
    {ViolationKind::unknown_agent, "unknown_agent"},
    {ViolationKind::duplicate_agent, "duplicate_agent"},
    {ViolationKind::missing_agent, "missing_agent"},
    {ViolationKind::times_mismatch, "times_mismatch"},
    {ViolationKind::unknown_task, "unknown_task"},
    {ViolationKind::conflict, "conflict"},
    {ViolationKind::bundle_length, "bundle_length"},
    {ViolationKind::incompatible, "incompatible"},
    {ViolationKind::arrival, "arrival"},
    {ViolationKind::window, "window"},
    {ViolationKind::return_deadline, "return_deadline"},
    {ViolationKind::objective_mismatch, "objective_mismatch"},
    {ViolationKind::insertion_window, "insertion_window"},
    {ViolationKind::insertion_reward, "insertion_reward"},
    {ViolationKind::insertion_shortfall, "insertion_shortfall"},
    {ViolationKind::path_above_optimum, "path_above_optimum"},
    {ViolationKind::bound_below_objective, "bound_below_objective"},
}};

// kObjectiveTolerance * max(1, |reference|).
double objective_tolerance(double reference) {
  return kObjectiveTolerance * std::max(1.0, std::abs(reference));
}

std::optional<Violation> objective_mismatch(double reported, double recomputed) {
  // A non-finite objective is never right: an infinite recomputed one would
  // make the tolerance infinite too and accept any report.
  if (!std::isfinite(reported) || !std::isfinite(recomputed)) {
    return Violation{.kind = ViolationKind::objective_mismatch,
                     .message = "reported objective " + detail::num(reported) +
                                ", recomputed objective " + detail::num(recomputed) +
                                ": an objective must be finite (a sum of the instance's values "
                                "overflows, or a number is not a number)"};
  }
  const double tol = objective_tolerance(recomputed);
  const double diff = std::abs(reported - recomputed);
  if (diff <= tol) return std::nullopt;  // also false for NaN: reported as a mismatch
  return Violation{.kind = ViolationKind::objective_mismatch,
                   .message = "reported objective " + detail::num(reported) +
                              " differs from the recomputed objective " +
                              detail::num(recomputed) + " by " + detail::num(diff) +
                              " (tolerance " + detail::num(tol) + ")"};
}

std::optional<Violation> bound_below(const std::optional<double>& bound, double objective) {
  if (!bound) return std::nullopt;
  const double tol = objective_tolerance(objective);
  if (*bound >= objective - tol) return std::nullopt;  // false for NaN: reported
  return Violation{.kind = ViolationKind::bound_below_objective,
                   .message = "reported bound " + detail::num(*bound) +
                              " is below the objective " + detail::num(objective) +
                              " (tolerance " + detail::num(tol) + ")"};
}

}  // namespace

const char* to_string(ViolationKind kind) {
  for (const auto& [k, name] : kNames) {
    if (k == kind) return name;
  }
  return "unknown";
}

CheckReport check(const Problem& problem, const SolutionRecord& solution) {
  CheckReport report;
  report.violation = detail::check_structure(problem, solution);
  if (report.violation) return report;
  report.objective = recompute_objective(problem, solution);
  report.violation = detail::check_schedule(problem, solution);
  if (report.violation) return report;
  report.violation = objective_mismatch(solution.objective, report.objective);
  if (report.violation) return report;
  report.violation = bound_below(solution.bound, report.objective);
  return report;
}

}  // namespace teamtask::verify
