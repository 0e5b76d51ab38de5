#include "solvers/sga/sga.hpp"

#include <algorithm>
#include <chrono>
#include <vector>

#include "scoring/insertion.hpp"
#include "scoring/path_score.hpp"

namespace teamtask::sga {
namespace {

/// A candidate task of one agent with its current marginal score.
struct Candidate {
  double score;
  TaskIndex task;
};

/// Candidates of one agent in SGA's order: score descending, task ascending.
/// Scores of agent i only change when i's own path changes; other agents'
/// assignments only remove tasks, which `next` skips lazily.
struct AgentCandidates {
  std::vector<Candidate> sorted;
  std::size_t cursor = 0;

  /// Best candidate whose task is still unassigned, or nullptr.
  const Candidate* next(const std::vector<char>& assigned) {
    while (cursor < sorted.size() && assigned[sorted[cursor].task]) ++cursor;
    return cursor < sorted.size() ? &sorted[cursor] : nullptr;
  }
};

void rescore(const Problem& problem, const scoring::PathState& path,
             const std::vector<char>& assigned, AgentCandidates& out) {
  out.sorted.clear();
  out.cursor = 0;
  if (path.size() >= problem.max_bundle()) return;
  const AgentIndex i = path.agent();
  for (TaskIndex j = 0; j < problem.num_tasks(); ++j) {
    if (assigned[j] || !problem.compatible(i, j)) continue;
    const scoring::Insertion ins = path.best_insertion(j);
    if (ins.feasible() && ins.marginal > 0.0) out.sorted.push_back({ins.marginal, j});
  }
  std::sort(out.sorted.begin(), out.sorted.end(), [](const Candidate& a, const Candidate& b) {
    return a.score > b.score || (a.score == b.score && a.task < b.task);
  });
}

}  // namespace

Solution solve(const Problem& problem, const Options& /*options*/) {
  require_static_targets(problem, "sga");
  const auto started = std::chrono::steady_clock::now();
  const int na = problem.num_agents();
  std::vector<scoring::PathState> paths;
  paths.reserve(na);
  for (AgentIndex i = 0; i < na; ++i) paths.emplace_back(problem, i);
  std::vector<char> assigned(problem.num_tasks(), 0);
  std::vector<AgentCandidates> candidates(na);
  for (AgentIndex i = 0; i < na; ++i) rescore(problem, paths[i], assigned, candidates[i]);

  long long iterations = 0;
  while (true) {
    // Highest score; ties to the lowest agent, then (within an agent's sorted
    // list) the lowest task.
    AgentIndex best_agent = kNone;
    const Candidate* best = nullptr;
    for (AgentIndex i = 0; i < na; ++i) {
      const Candidate* c = candidates[i].next(assigned);
      if (c != nullptr && (best == nullptr || c->score > best->score)) {
        best = c;
        best_agent = i;
      }
    }
    if (best == nullptr) break;  // every remaining score is <= 0 or infeasible
    const TaskIndex j = best->task;
    const scoring::Insertion ins = paths[best_agent].best_insertion(j);
    paths[best_agent].insert(j, ins.position, ins.time);
    assigned[j] = 1;
    ++iterations;
    rescore(problem, paths[best_agent], assigned, candidates[best_agent]);
  }

  Solution solution{.instance = problem.name(), .method = "sga", .status = Status::converged};
  solution.plans.resize(na);
  for (AgentIndex i = 0; i < na; ++i) {
    solution.plans[i].path.assign(paths[i].tasks().begin(), paths[i].tasks().end());
    solution.plans[i].times.assign(paths[i].times().begin(), paths[i].times().end());
  }
  solution.objective = scoring::objective(problem, solution.plans);
  solution.stats.runtime_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  solution.stats.extra["assignments"] = static_cast<double>(iterations);
  return solution;
}

}  // namespace teamtask::sga
