// The feasibility walk of docs/spec.md §2 over the times as given. Three passes, each
// over the whole solution: arrival, window, return deadline. A non-finite time
// is reported by the window pass (the arrival pass skips inequalities that
// involve one, so that NaN, which compares false, cannot slip through and
// -inf is not misnamed as an early arrival).

#include <cmath>
#include <utility>

#include "verify/detail.hpp"

namespace teamtask::verify::detail {
namespace {

using Result = std::optional<Violation>;

Violation make(ViolationKind kind, std::string message) {
  return Violation{.kind = kind, .message = std::move(message)};
}

// t1 >= avail + d(agent, j1)/v; t(k+1) >= t(k) + duration(jk) + d(jk, jk+1)/v.
// A moving target (docs/spec.md §4) is reached at the earliest intercept from
// where the agent leaves the previous stop: p_prev(t(k) + duration) at that time.
Result arrival(const Problem& problem, const SolutionRecord& s) {
  for (const AgentRecord& a : s.agents) {
    const Agent& agent = problem.agent(problem.agent_index(a.id));
    for (std::size_t k = 0; k < a.path.size(); ++k) {
      const Task& task = problem.task(problem.task_index(a.path[k]));
      const double t = a.times[k];
      const Task* prev = k == 0 ? nullptr : &problem.task(problem.task_index(a.path[k - 1]));
      double earliest = 0.0;
      std::string why;
      if (moving(task) || (prev != nullptr && moving(*prev))) {
        const double leave = prev == nullptr ? agent.avail : a.times[k - 1] + prev->duration;
        const Point from = prev == nullptr ? agent.start : where(*prev, leave);
        if (!std::isfinite(t) || !std::isfinite(leave)) continue;  // the window pass reports it
        earliest = moving(task) ? meet(agent, from, leave, task) : leave + travel(problem, agent, from, task.pos);
        why = (prev == nullptr ? "leaving the start at " + num(leave)
                               : "leaving task " + std::to_string(prev->id) + " at " + num(leave)) +
              " from (" + num(from.x) + ", " + num(from.y) + ", " + num(from.z) + ")" +
              (moving(task) ? ", the earliest intercept of the moving target" : "");
      } else if (k == 0) {
        const double leg = travel(problem, agent, agent.start, task.pos);
        earliest = agent.avail + leg;
        why = "available at " + num(agent.avail) + " + travel " + num(leg) + " from the start";
      } else {
        const double leg = travel(problem, agent, prev->pos, task.pos);
        earliest = a.times[k - 1] + prev->duration + leg;
        why = "task " + std::to_string(prev->id) + " starts at " + num(a.times[k - 1]) +
              " + duration " + num(prev->duration) + " + travel " + num(leg);
      }
      if (!std::isfinite(t) || !std::isfinite(earliest)) continue;  // the window pass reports it
      if (t < earliest - kTimeTolerance) {
        return make(ViolationKind::arrival, subject(a.id, task.id, k) + ": start time " + num(t) +
                                                " is before the earliest arrival " +
                                                num(earliest) + " (" + why + ")" +
                                                time_tolerance());
      }
    }
  }
  return std::nullopt;
}

// start(j) <= t(j) <= end(j); non-finite times are window violations.
Result window(const Problem& problem, const SolutionRecord& s) {
  for (const AgentRecord& a : s.agents) {
    for (std::size_t k = 0; k < a.path.size(); ++k) {
      const Task& task = problem.task(problem.task_index(a.path[k]));
      const double t = a.times[k];
      const std::string head = subject(a.id, task.id, k) + ": start time " + num(t);
      if (!std::isfinite(t)) {
        return make(ViolationKind::window, head + " is not a finite number (window [" +
                                               num(task.start) + ", " + num(task.end) + "])");
      }
      if (t < task.start - kTimeTolerance) {
        return make(ViolationKind::window,
                    head + " is before the window start " + num(task.start) + time_tolerance());
      }
      if (t > task.end + kTimeTolerance) {
        return make(ViolationKind::window,
                    head + " is after the window end " + num(task.end) + time_tolerance());
      }
    }
  }
  return std::nullopt;
}

// With return_by set and a non-empty path:
// t(m) + duration(jm) + d(jm, home)/v <= return_by.
Result return_deadline(const Problem& problem, const SolutionRecord& s) {
  for (const AgentRecord& a : s.agents) {
    const Agent& agent = problem.agent(problem.agent_index(a.id));
    if (!agent.return_by || a.path.empty()) continue;
    const std::size_t m = a.path.size() - 1;
    const Task& last = problem.task(problem.task_index(a.path[m]));
    // From where the agent leaves the last task (moving: its position then).
    const double leg = travel(problem, agent, where(last, a.times[m] + last.duration), agent.home());
    const double back = a.times[m] + last.duration + leg;
    if (back > *agent.return_by + kTimeTolerance) {
      return make(ViolationKind::return_deadline,
                  subject(a.id, last.id, m) + ": back home at " + num(back) + " (start " +
                      num(a.times[m]) + " + duration " + num(last.duration) + " + travel " +
                      num(leg) + "), after return_by " + num(*agent.return_by) +
                      time_tolerance());
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<Violation> check_schedule(const Problem& problem, const SolutionRecord& s) {
  if (auto v = arrival(problem, s)) return v;
  if (auto v = window(problem, s)) return v;
  return return_deadline(problem, s);
}

}  // namespace teamtask::verify::detail
