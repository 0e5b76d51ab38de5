// CBBA against SGA: 100 agents x 2000 tasks x L_t 10 on the full
// network with 1 and 2 threads, and the 40 x 80 size of the MIT/Python
// reference codes. Instances are generated once, outside the timing loops.

#include <map>
#include <tuple>

#include <benchmark/benchmark.h>

#include "instances/generate.hpp"
#include "solvers/cbba/cbba.hpp"
#include "solvers/sga/sga.hpp"

namespace {

using teamtask::Problem;

/// The uniform instance (seed 1, full network) of each size, built once.
const Problem& instance(int agents, int tasks, int max_bundle) {
  static std::map<std::tuple<int, int, int>, Problem> cache;
  const auto key = std::make_tuple(agents, tasks, max_bundle);
  auto it = cache.find(key);
  if (it == cache.end()) {
    it = cache
             .emplace(key, teamtask::instances::generate(
                               {.family = teamtask::instances::Family::uniform,
                                .agents = agents,
                                .tasks = tasks,
                                .seed = 1,
                                .max_bundle = max_bundle}))
             .first;
  }
  return it->second;
}

void BM_CbbaSga(benchmark::State& state) {
  const Problem& p = instance(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
                              static_cast<int>(state.range(2)));
  for (auto _ : state) benchmark::DoNotOptimize(teamtask::sga::solve(p));
}

void BM_Cbba(benchmark::State& state) {
  const Problem& p = instance(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
                              static_cast<int>(state.range(2)));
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
    ->Args({40, 80, 5})
    ->Args({100, 2000, 10})
    ->ArgNames({"Na", "Nt", "Lt"})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Cbba)
    ->Args({40, 80, 5, 1})
    ->Args({100, 2000, 10, 1})
    ->Args({100, 2000, 10, 2})
    ->ArgNames({"Na", "Nt", "Lt", "threads"})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
