#include "model/solution.hpp"

#include <array>
#include <utility>

namespace teamtask {
namespace {
constexpr std::array<std::pair<Status, const char*>, 6> kNames{{
    {Status::converged, "converged"},
    {Status::not_converged, "not_converged"},
    {Status::optimal, "optimal"},
    {Status::feasible, "feasible"},
    {Status::infeasible, "infeasible"},
    {Status::bound_only, "bound_only"},
}};
}  // namespace

const char* to_string(Status s) {
  for (const auto& [status, name] : kNames) {
    if (status == s) return name;
  }
  return "unknown";
}

std::optional<Status> parse_status(const std::string& name) {
  for (const auto& [status, text] : kNames) {
    if (name == text) return status;
  }
  return std::nullopt;
}

}  // namespace teamtask

namespace teamtask {

SolutionRecord to_record(const Problem& problem, const Solution& solution) {
  SolutionRecord r{.instance = solution.instance,
                   .method = solution.method,
                   .objective = solution.objective,
                   .agents = {},
                   .status = solution.status,
                   .bound = solution.bound,
                   .stats = solution.stats,
                   .options = solution.options};
  r.agents.reserve(problem.agents().size());
  for (AgentIndex i = 0; i < problem.num_agents(); ++i) {
    AgentRecord a{.id = problem.agent(i).id, .path = {}, .times = {}};
    if (static_cast<std::size_t>(i) < solution.plans.size()) {
      for (const TaskIndex j : solution.plans[i].path) a.path.push_back(problem.task(j).id);
      a.times = solution.plans[i].times;
    }
    r.agents.push_back(std::move(a));
  }
  r.insertions = solution.insertions;
  for (InsertionRecord& e : r.insertions) {
    e.agent = problem.agent(e.agent).id;
    e.task = problem.task(e.task).id;
  }
  return r;
}

}  // namespace teamtask
