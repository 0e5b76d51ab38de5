// CBBA against SGA: 100 agents x 2000 tasks x L_t 10 on the full
// network with 1 and 2 threads, and the 40 x 80 size of the MIT/Python
// reference codes; the large size also with 50 % moving targets
// (docs/spec.md §4). Instances are generated once, outside the timing loops.

#include <map>
#include <tuple>

#include <benchmark/benchmark.h>

#include "bench/moving.hpp"
#include "instances/generate.hpp"
#include "solvers/cbba/cbba.hpp"
#include "solvers/sga/sga.hpp"

namespace {

using teamtask::Problem;

/// The uniform instance (seed 1, full network) of each size and moving
/// percentage, built once.
const Problem& instance(int agents, int tasks, int max_bundle, int moving_pct) {
  static std::map<std::tuple<int, int, int, int>, Problem> cache;
  const auto key = std::make_tuple(agents, tasks, max_bundle, moving_pct);
  auto it = cache.find(key);
  if (it == cache.end()) {
    it = cache
             .emplace(key, teamtask::bench::with_moving(
                               teamtask::instances::generate({.family = teamtask::instances::Family::uniform,
                                                              .agents = agents,
                                                              .tasks = tasks,
                                                              .seed = 1,
                                                              .max_bundle = max_bundle}),
                               moving_pct / 100.0))
             .first;
  }
  return it->second;
}

void BM_CbbaSga(benchmark::State& state) {
  const Problem& p = instance(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
                              static_cast<int>(state.range(2)), static_cast<int>(state.range(3)));
  for (auto _ : state) benchmark::DoNotOptimize(teamtask::sga::solve(p));
}

void BM_Cbba(benchmark::State& state) {
  const Problem& p = instance(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
                              static_cast<int>(state.range(2)), static_cast<int>(state.range(4)));
  const teamtask::cbba::Options options{.threads = static_cast<int>(state.range(3))};
  long long rounds = 0;
  for (auto _ : state) {
    const teamtask::Solution s = teamtask::cbba::solve(p, options);
    rounds = *s.stats.rounds;
    benchmark::DoNotOptimize(s);
  }
  state.counters["rounds"] = static_cast<double>(rounds);
}

BENCHMARK(BM_CbbaSga)
    ->Args({40, 80, 5, 0})
    ->Args({100, 2000, 10, 0})
    ->Args({100, 2000, 10, 50})
    ->ArgNames({"Na", "Nt", "Lt", "moving_pct"})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Cbba)
    ->Args({40, 80, 5, 1, 0})
    ->Args({100, 2000, 10, 1, 0})
    ->Args({100, 2000, 10, 2, 0})
    ->Args({100, 2000, 10, 1, 50})
    ->Args({100, 2000, 10, 2, 50})
    ->ArgNames({"Na", "Nt", "Lt", "threads", "moving_pct"})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
