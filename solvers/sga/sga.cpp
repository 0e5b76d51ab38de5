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

/// Heap order: the top is the highest score, ties to the lowest task.
bool heap_less(const Candidate& a, const Candidate& b) {
  return a.score < b.score || (a.score == b.score && a.task > b.task);
}

/// One agent's view: its path, the best insertion of every task into it, and
/// a max-heap of positive candidates. The insertions only change when this
/// agent's own path changes (other agents' assignments only remove tasks,
/// which `next` skips lazily), and then refresh_after_insert updates them in
/// O(1) per task unless the task's best gap was the one split.
struct AgentView {
  scoring::PathState path;
  std::vector<scoring::Insertion> best;  ///< by task index; infeasible when incompatible
  std::vector<Candidate> heap;

  AgentView(const Problem& problem, AgentIndex i, scoring::InsertionTiming timing)
      : path(problem, i, timing), best(static_cast<std::size_t>(problem.num_tasks())) {
    for (TaskIndex j = 0; j < problem.num_tasks(); ++j) {
      if (problem.compatible(i, j)) best[j] = path.best_insertion(j);
    }
  }

  void rebuild_heap(const Problem& problem, const std::vector<char>& assigned) {
    heap.clear();
    if (path.size() >= problem.max_bundle()) return;
    for (TaskIndex j = 0; j < problem.num_tasks(); ++j) {
      if (!assigned[j] && best[j].feasible() && best[j].marginal > 0.0) {
        heap.push_back({best[j].marginal, j});
      }
    }
    std::make_heap(heap.begin(), heap.end(), heap_less);
  }

  /// Best candidate whose task is still unassigned, or nullptr.
  const Candidate* next(const std::vector<char>& assigned) {
    while (!heap.empty() && assigned[heap.front().task]) {
      std::pop_heap(heap.begin(), heap.end(), heap_less);
      heap.pop_back();
    }
    return heap.empty() ? nullptr : &heap.front();
  }

  void take(const Problem& problem, TaskIndex j, const std::vector<char>& assigned) {
    const scoring::Insertion ins = best[j];
    path.insert(j, ins.position, ins.time);
    best[j] = {};
    if (path.size() < problem.max_bundle()) {
      for (TaskIndex k = 0; k < problem.num_tasks(); ++k) {
        // Infeasible tasks are refreshed too: with rounded distances the
        // triangle inequality can fail, so a new gap may open a window.
        if (!assigned[k] && problem.compatible(path.agent(), k)) {
          best[k] = path.refresh_after_insert(k, best[k], ins.position);
        }
      }
    }
    rebuild_heap(problem, assigned);
  }
};

}  // namespace

Solution solve(const Problem& problem, const Options& options) {
  const auto started = std::chrono::steady_clock::now();
  const int na = problem.num_agents();
  std::vector<AgentView> views;
  views.reserve(na);
  std::vector<char> assigned(problem.num_tasks(), 0);
  for (AgentIndex i = 0; i < na; ++i) {
    views.emplace_back(problem, i, options.timing);
    views.back().rebuild_heap(problem, assigned);
  }

  std::vector<InsertionRecord> log;
  if (options.record_insertions) {
    for (AgentView& v : views) v.path.record_insertions(&log);
  }
  long long iterations = 0;
  while (true) {
    // Highest score; ties to the lowest agent, then (within an agent's heap)
    // the lowest task.
    AgentIndex best_agent = kNone;
    const Candidate* best = nullptr;
    for (AgentIndex i = 0; i < na; ++i) {
      const Candidate* c = views[i].next(assigned);
      if (c != nullptr && (best == nullptr || c->score > best->score)) {
        best = c;
        best_agent = i;
      }
    }
    if (best == nullptr) break;  // every remaining score is <= 0 or infeasible
    const TaskIndex j = best->task;
    assigned[j] = 1;
    views[best_agent].take(problem, j, assigned);
    ++iterations;
  }

  Solution solution{.instance = problem.name(), .method = "sga", .status = Status::converged};
  solution.plans.resize(na);
  for (AgentIndex i = 0; i < na; ++i) {
    const scoring::PathState& path = views[i].path;
    solution.plans[i].path.assign(path.tasks().begin(), path.tasks().end());
    solution.plans[i].times.assign(path.times().begin(), path.times().end());
  }
  solution.objective = scoring::objective(problem, solution.plans);
  solution.insertions = std::move(log);
  solution.stats.runtime_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  solution.stats.extra["assignments"] = static_cast<double>(iterations);
  return solution;
}

}  // namespace teamtask::sga
