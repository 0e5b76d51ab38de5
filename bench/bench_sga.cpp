// SGA on 100 agents x 2000 tasks x L_t 10, and smaller sizes; the large size
// also with 50 % moving targets (docs/spec.md §4).

#include <benchmark/benchmark.h>

#include "bench/moving.hpp"
#include "instances/generate.hpp"
#include "solvers/sga/sga.hpp"

namespace {

void BM_Sga(benchmark::State& state) {
  const teamtask::Problem p = teamtask::bench::with_moving(
      teamtask::instances::generate({.family = teamtask::instances::Family::uniform,
                                     .agents = static_cast<int>(state.range(0)),
                                     .tasks = static_cast<int>(state.range(1)),
                                     .seed = 1,
                                     .max_bundle = static_cast<int>(state.range(2))}),
      static_cast<double>(state.range(3)) / 100.0);
  for (auto _ : state) {
    benchmark::DoNotOptimize(teamtask::sga::solve(p));
  }
}
BENCHMARK(BM_Sga)
    ->Args({10, 100, 5, 0})
    ->Args({40, 80, 5, 0})
    ->Args({100, 2000, 10, 0})
    ->Args({100, 2000, 10, 50})
    ->ArgNames({"Na", "Nt", "Lt", "moving_pct"})
    ->Unit(benchmark::kMillisecond);

}  // namespace
