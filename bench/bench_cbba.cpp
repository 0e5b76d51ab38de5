// CBBA against SGA: 100 agents x 2000 tasks x L_t 10 on the full
// network with 1 and 2 threads, and the 40 x 80 size of the MIT/Python
// reference codes; the large size also with 50 % moving targets
// (docs/spec.md §4). The scale cases of docs/cbba.md ("Cost"): long windows
// (every task window [0, 3600] s) at 100 x 200 and 100 x 2000 x L_t 10, and
// the round-bound 40 x 80 of the Python port's model (mit profile, fuel 0,
// L_t = N_t). Instances are generated once, outside the timing loops.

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

/// Variants of docs/cbba.md's scale table, built once.
enum Variant { long_windows = 0, port_model = 1 };

const Problem& variant(Variant v, int agents, int tasks, int max_bundle) {
  static std::map<std::tuple<int, int, int, int>, Problem> cache;
  const auto key = std::make_tuple(static_cast<int>(v), agents, tasks, max_bundle);
  auto it = cache.find(key);
  if (it == cache.end()) {
    Problem::Data d = teamtask::instances::generate(
                          {.family = teamtask::instances::Family::uniform,
                           .agents = agents,
                           .tasks = tasks,
                           .seed = 1,
                           .max_bundle = max_bundle,
                           .profile = v == port_model ? teamtask::instances::Profile::mit
                                                      : teamtask::instances::Profile::teamtask})
                          .data();
    if (v == long_windows) {
      for (teamtask::Task& t : d.tasks) {
        t.start = 0.0;
        t.end = 3600.0;
      }
    } else {
      for (teamtask::Agent& a : d.agents) a.fuel = 0.0;
    }
    it = cache.emplace(key, Problem(std::move(d))).first;
  }
  return it->second;
}

/// Times cbba::solve on `p` with `threads`; the rounds of the last run as a counter.
void time_cbba(benchmark::State& state, const Problem& p, int threads) {
  const teamtask::cbba::Options options{.threads = threads};
  long long rounds = 0;
  for (auto _ : state) {
    const teamtask::Solution s = teamtask::cbba::solve(p, options);
    rounds = *s.stats.rounds;
    benchmark::DoNotOptimize(s);
  }
  state.counters["rounds"] = static_cast<double>(rounds);
}

void BM_VariantSga(benchmark::State& state) {
  const Problem& p = variant(static_cast<Variant>(state.range(0)), static_cast<int>(state.range(1)),
                             static_cast<int>(state.range(2)), static_cast<int>(state.range(3)));
  for (auto _ : state) benchmark::DoNotOptimize(teamtask::sga::solve(p));
}

void BM_VariantCbba(benchmark::State& state) {
  const Problem& p = variant(static_cast<Variant>(state.range(0)), static_cast<int>(state.range(1)),
                             static_cast<int>(state.range(2)), static_cast<int>(state.range(3)));
  time_cbba(state, p, static_cast<int>(state.range(4)));
}

void BM_CbbaSga(benchmark::State& state) {
  const Problem& p = instance(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
                              static_cast<int>(state.range(2)), static_cast<int>(state.range(3)));
  for (auto _ : state) benchmark::DoNotOptimize(teamtask::sga::solve(p));
}

void BM_Cbba(benchmark::State& state) {
  const Problem& p = instance(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
                              static_cast<int>(state.range(2)), static_cast<int>(state.range(4)));
  time_cbba(state, p, static_cast<int>(state.range(3)));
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

// variant 0: long windows; 1: the Python port's model (40 x 80, L_t = N_t).
BENCHMARK(BM_VariantSga)
    ->Args({1, 40, 80, 80})
    ->Args({0, 100, 200, 4})
    ->Args({0, 100, 2000, 10})
    ->ArgNames({"variant", "Na", "Nt", "Lt"})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_VariantCbba)
    ->Args({1, 40, 80, 80, 1})
    ->Args({1, 40, 80, 80, 2})
    ->Args({0, 100, 200, 4, 1})
    ->Args({0, 100, 2000, 10, 1})
    ->Args({0, 100, 2000, 10, 2})
    ->ArgNames({"variant", "Na", "Nt", "Lt", "threads"})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
