// Structural checks: everything that can be decided without looking at times.
// Each pass scans the whole solution; check_structure() runs them in
// ViolationKind order and stops at the first violation.

#include <map>
#include <set>
#include <utility>

#include "verify/detail.hpp"

namespace teamtask::verify::detail {
namespace {

using Result = std::optional<Violation>;

Violation make(ViolationKind kind, std::string message) {
  return Violation{.kind = kind, .message = std::move(message)};
}

Result instance_name(const Problem& problem, const SolutionRecord& s) {
  if (s.instance == problem.name()) return std::nullopt;
  return make(ViolationKind::instance_mismatch, "the solution is for instance \"" + s.instance +
                                                    "\" but the instance is \"" +
                                                    problem.name() + "\"");
}

Result unknown_agent(const Problem& problem, const SolutionRecord& s) {
  for (std::size_t k = 0; k < s.agents.size(); ++k) {
    const int id = s.agents[k].id;
    if (problem.agent_index(id) == kNone) {
      return make(ViolationKind::unknown_agent,
                  subject(id) + ": no agent with this id in the instance (entry " +
                      std::to_string(k) + " of the solution's agents)");
    }
  }
  return std::nullopt;
}

Result duplicate_agent(const SolutionRecord& s) {
  std::map<int, std::size_t> seen;  // agent id -> first entry
  for (std::size_t k = 0; k < s.agents.size(); ++k) {
    const auto [it, fresh] = seen.emplace(s.agents[k].id, k);
    if (!fresh) {
      return make(ViolationKind::duplicate_agent,
                  subject(s.agents[k].id) + ": listed twice, as entries " +
                      std::to_string(it->second) + " and " + std::to_string(k) +
                      " of the solution's agents");
    }
  }
  return std::nullopt;
}

Result missing_agent(const Problem& problem, const SolutionRecord& s) {
  std::set<int> listed;
  for (const AgentRecord& a : s.agents) listed.insert(a.id);
  for (const Agent& a : problem.agents()) {
    if (!listed.contains(a.id)) {
      return make(ViolationKind::missing_agent,
                  subject(a.id) + ": missing from the solution (every agent of the instance "
                                  "must appear, with an empty path if idle)");
    }
  }
  return std::nullopt;
}

Result times_mismatch(const SolutionRecord& s) {
  for (const AgentRecord& a : s.agents) {
    if (a.path.size() != a.times.size()) {
      return make(ViolationKind::times_mismatch,
                  subject(a.id) + ": the path has " + std::to_string(a.path.size()) +
                      " tasks but " + std::to_string(a.times.size()) + " times");
    }
  }
  return std::nullopt;
}

Result unknown_task(const Problem& problem, const SolutionRecord& s) {
  for (const AgentRecord& a : s.agents) {
    for (std::size_t k = 0; k < a.path.size(); ++k) {
      if (problem.task_index(a.path[k]) == kNone) {
        return make(ViolationKind::unknown_task,
                    subject(a.id, a.path[k], k) + ": no task with this id in the instance");
      }
    }
  }
  return std::nullopt;
}

Result conflict(const SolutionRecord& s) {
  std::map<int, std::pair<int, std::size_t>> owner;  // task id -> (agent id, position)
  for (const AgentRecord& a : s.agents) {
    for (std::size_t k = 0; k < a.path.size(); ++k) {
      const auto [it, fresh] = owner.emplace(a.path[k], std::pair{a.id, k});
      if (fresh) continue;
      const auto [first_agent, first_pos] = it->second;
      const std::string where =
          first_agent == a.id
              ? "at position " + std::to_string(first_pos) + " of the same path"
              : "in the path of agent " + std::to_string(first_agent) + " (position " +
                    std::to_string(first_pos) + ")";
      return make(ViolationKind::conflict,
                  subject(a.id, a.path[k], k) + ": the task is already " + where +
                      "; a task is done by at most one agent, once");
    }
  }
  return std::nullopt;
}

Result bundle_length(const Problem& problem, const SolutionRecord& s) {
  const auto limit = static_cast<std::size_t>(problem.max_bundle());
  for (const AgentRecord& a : s.agents) {
    if (a.path.size() > limit) {
      return make(ViolationKind::bundle_length,
                  subject(a.id) + ": the path has " + std::to_string(a.path.size()) +
                      " tasks, more than max_bundle " + std::to_string(limit));
    }
  }
  return std::nullopt;
}

Result incompatible(const Problem& problem, const SolutionRecord& s) {
  for (const AgentRecord& a : s.agents) {
    const AgentIndex i = problem.agent_index(a.id);
    for (std::size_t k = 0; k < a.path.size(); ++k) {
      const TaskIndex j = problem.task_index(a.path[k]);
      if (!problem.type_compatible(i, j)) {
        return make(ViolationKind::incompatible,
                    subject(a.id, a.path[k], k) + ": agent type \"" + problem.agent(i).type +
                        "\" may not perform task type \"" + problem.task(j).type + "\"");
      }
      if (!serves(problem.agent(i), problem.task(j))) {  // docs/spec.md §4
        return make(ViolationKind::incompatible,
                    subject(a.id, a.path[k], k) + ": the agent's speed " + num(problem.agent(i).velocity) +
                        " is not above the moving target's speed " + num(speed(problem.task(j))));
      }
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<Violation> check_structure(const Problem& problem, const SolutionRecord& s) {
  if (auto v = instance_name(problem, s)) return v;
  if (auto v = unknown_agent(problem, s)) return v;
  if (auto v = duplicate_agent(s)) return v;
  if (auto v = missing_agent(problem, s)) return v;
  if (auto v = times_mismatch(s)) return v;
  if (auto v = unknown_task(problem, s)) return v;
  if (auto v = conflict(s)) return v;
  if (auto v = bundle_length(problem, s)) return v;
  return incompatible(problem, s);
}

}  // namespace teamtask::verify::detail
