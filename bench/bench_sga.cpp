// SGA on 100 agents x 2000 tasks x L_t 10, and smaller sizes.

#include <benchmark/benchmark.h>

#include "instances/generate.hpp"
#include "solvers/sga/sga.hpp"

namespace {

void BM_Sga(benchmark::State& state) {
  const teamtask::Problem p = teamtask::instances::generate(
      {.family = teamtask::instances::Family::uniform,
       .agents = static_cast<int>(state.range(0)),
       .tasks = static_cast<int>(state.range(1)),
       .seed = 1,
       .max_bundle = static_cast<int>(state.range(2))});
  for (auto _ : state) {
    benchmark::DoNotOptimize(teamtask::sga::solve(p));
  }
}
BENCHMARK(BM_Sga)
    ->Args({10, 100, 5})
    ->Args({40, 80, 5})
    ->Args({100, 2000, 10})
    ->ArgNames({"Na", "Nt", "Lt"})
    ->Unit(benchmark::kMillisecond);

}  // namespace
