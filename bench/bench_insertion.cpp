// The insertion query (docs/spec.md §3): cost of one best_insertion() call on a path
// of length L, for both fuel models, with 0, 50 or 100 % of the tasks moving
// (docs/spec.md §4). CBBA and SGA call it millions of times.

#include <benchmark/benchmark.h>

#include "bench/moving.hpp"
#include "instances/generate.hpp"
#include "scoring/insertion.hpp"

namespace {

using teamtask::FuelModel;
using teamtask::Problem;
using teamtask::TaskIndex;
using teamtask::scoring::PathState;

// A path of (up to) `length` tasks built greedily on a uniform instance.
PathState build_path(const Problem& p, int length) {
  PathState s(p, 0);
  for (TaskIndex j = 0; j < p.num_tasks() && s.size() < length; ++j) {
    if (const auto ins = s.best_insertion(j); ins.feasible()) s.insert(j, ins.position, ins.time);
  }
  return s;
}

void BM_BestInsertion(benchmark::State& state) {
  const auto fuel = state.range(1) == 0 ? FuelModel::constant : FuelModel::path;
  const Problem p = teamtask::bench::with_moving(
      teamtask::instances::generate({.family = teamtask::instances::Family::uniform,
                                     .agents = 1,
                                     .tasks = 2000,
                                     .seed = 7,
                                     .max_bundle = 64,
                                     .fuel_model = fuel}),
      static_cast<double>(state.range(2)) / 100.0);
  const PathState s = build_path(p, static_cast<int>(state.range(0)));
  TaskIndex j = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(s.best_insertion(j));
    j = (j + 1) % p.num_tasks();
  }
  state.counters["path_len"] = s.size();
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_BestInsertion)
    ->ArgsProduct({{0, 1, 5, 10, 20, 40}, {0, 1}, {0}})
    ->ArgsProduct({{10}, {0, 1}, {50, 100}})
    ->ArgNames({"L", "path_fuel", "moving_pct"});

}  // namespace
