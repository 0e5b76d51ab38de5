#include "tests/solvers/cnp/fixtures.hpp"

#include <algorithm>
#include <gtest/gtest.h>
#include <limits>
#include <numeric>

#include "scoring/path_score.hpp"
#include "verify/check.hpp"

namespace teamtask::cnp::testing {

Agent agent_at(int id, double x, double y, const char* type, double fuel) {
  return Agent{.id = id, .type = type, .avail = 0.0, .start = {x, y, 0.0}, .velocity = 10.0,
               .fuel = fuel};
}

Task task_at(int id, double x, double y, double value, double start, double end) {
  return Task{.id = id, .type = "track", .value = value, .start = start, .end = end,
              .duration = 0.0, .pos = {x, y, 0.0}, .discount = 0.0};
}

Problem stage_problem() {
  Problem::Data d{.name = "stage", .max_bundle = 2};
  d.agents = {agent_at(0, 0, 0), agent_at(1, 100, 0, "relay"), agent_at(2, 200, 0)};
  d.tasks = {task_at(0, 90, 0)};
  d.compatibility = std::map<std::string, std::vector<std::string>>{
      {"quad", {"track"}}, {"relay", {}}};
  return Problem(std::move(d));
}

std::vector<Hop> sends(const std::vector<TraceEvent>& trace, TraceEvent::Kind kind) {
  std::vector<Hop> out;
  for (const TraceEvent& e : trace) {
    if (e.kind == kind) out.push_back({e.message.type, e.hop_from, e.hop_to, e.time});
  }
  return out;
}

int count(const std::vector<TraceEvent>& trace, Performative type, TraceEvent::Kind kind) {
  return static_cast<int>(std::count_if(trace.begin(), trace.end(), [&](const TraceEvent& e) {
    return e.kind == kind && e.message.type == type;
  }));
}

AgentIndex holder(const Solution& s, TaskIndex j) {
  AgentIndex h = kNone;
  for (AgentIndex i = 0; i < static_cast<AgentIndex>(s.plans.size()); ++i) {
    for (const TaskIndex t : s.plans[i].path) {
      if (t != j) continue;
      EXPECT_EQ(h, kNone) << "task " << j << " held by " << h << " and " << i;
      h = i;
    }
  }
  return h;
}

std::string check(const Problem& p, const Solution& s) {
  const verify::CheckReport r = verify::check(p, to_record(p, s));
  return r.ok() ? std::string() : r.violation->message;
}

double brute_force_optimum(const Problem& p) {
  const int na = p.num_agents();
  const int nt = p.num_tasks();
  const int full = 1 << nt;
  constexpr double kInfeasible = -std::numeric_limits<double>::infinity();
  // best[i][mask]: best score of agent i doing exactly `mask`, any order.
  std::vector<std::vector<double>> best(na, std::vector<double>(full, kInfeasible));
  for (AgentIndex i = 0; i < na; ++i) {
    best[i][0] = 0.0;
    for (int mask = 1; mask < full; ++mask) {
      std::vector<TaskIndex> tasks;
      bool ok = true;
      for (TaskIndex j = 0; j < nt; ++j) {
        if (mask & (1 << j)) {
          tasks.push_back(j);
          ok = ok && p.compatible(i, j);
        }
      }
      if (!ok || static_cast<int>(tasks.size()) > p.max_bundle()) continue;
      do {
        const auto times = scoring::earliest_times(p, i, tasks);
        if (!times) continue;
        best[i][mask] =
            std::max(best[i][mask], scoring::evaluate_path(p, i, tasks, *times).score());
      } while (std::next_permutation(tasks.begin(), tasks.end()));
    }
  }
  // f[mask]: best over agents 0..i using exactly the tasks in mask.
  std::vector<double> f(full, kInfeasible);
  f[0] = 0.0;
  for (AgentIndex i = 0; i < na; ++i) {
    std::vector<double> g = f;
    for (int used = 0; used < full; ++used) {
      if (f[used] == kInfeasible) continue;
      const int rest = (full - 1) & ~used;
      for (int sub = rest; sub > 0; sub = (sub - 1) & rest) {
        if (best[i][sub] == kInfeasible) continue;
        g[used | sub] = std::max(g[used | sub], f[used] + best[i][sub]);
      }
    }
    f = std::move(g);
  }
  return *std::max_element(f.begin(), f.end());
}

}  // namespace teamtask::cnp::testing
