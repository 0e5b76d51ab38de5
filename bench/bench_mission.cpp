// The mission simulator on the search-rescue family (docs/scenario.md
// "Performance"): half the targets hidden, a fifth moving, one failure per
// five UAVs, the family's horizon (about an hour), planners static,
// cbba and acbba. The scenario is generated once, outside the timing loop.

#include <map>
#include <string>
#include <tuple>

#include <benchmark/benchmark.h>

#include "instances/scenarios.hpp"
#include "mission/simulator.hpp"

namespace {

using teamtask::Scenario;

const Scenario& scenario(int agents, int tasks) {
  static std::map<std::pair<int, int>, Scenario> cache;
  auto it = cache.find({agents, tasks});
  if (it == cache.end()) {
    it = cache
             .emplace(std::pair{agents, tasks},
                      teamtask::instances::generate_scenario(
                          {.family = teamtask::instances::ScenarioFamily::search_rescue,
                           .agents = agents,
                           .tasks = tasks,
                           .seed = 1,
                           .hidden = 0.5,
                           .moving = 0.2,
                           .failures = agents / 5}))
             .first;
  }
  return it->second;
}

/// range(0) agents, range(1) targets, range(2): 0 static, 1 cbba, 2 acbba.
void BM_Mission(benchmark::State& state) {
  const Scenario& s = scenario(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  const char* const planners[] = {"static", "cbba", "acbba"};
  const std::string planner = planners[state.range(2)];
  teamtask::mission::Metrics m;
  for (auto _ : state) {
    m = teamtask::mission::simulate(s, {.planner = planner}).metrics;
    benchmark::DoNotOptimize(m.reward);
  }
  state.counters["replans"] = m.replans;
  state.counters["epochs"] = m.epochs;
  state.counters["served"] = m.served;
}

}  // namespace

BENCHMARK(BM_Mission)
    ->ArgsProduct({{10, 25, 50, 100}, {100, 500}, {1}})
    ->Args({50, 1000, 1})
    ->Args({50, 500, 0})
    ->Args({10, 100, 2})
    ->Args({50, 500, 2})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
