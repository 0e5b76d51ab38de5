// ACBBA against synchronous CBBA on the uniform 100 x 2000 x L_t 10
// instance (seed 1, full network) of docs/acbba.md "Known limits": ACBBA
// with a fixed 10 ms latency and with 10 ms +- 5 ms, CBBA in-process; and
// the 20 x 40 size of `teamtask bench network --quick`. Instances are
// generated once, outside the timing loops.

#include <map>
#include <utility>

#include <benchmark/benchmark.h>

#include "instances/generate.hpp"
#include "net/network.hpp"
#include "solvers/acbba/acbba.hpp"
#include "solvers/cbba/cbba.hpp"

namespace {

using teamtask::Problem;

const Problem& instance(int agents, int tasks, int max_bundle) {
  static std::map<std::pair<int, int>, Problem> cache;
  auto it = cache.find({agents, tasks});
  if (it == cache.end()) {
    it = cache
             .emplace(std::pair{agents, tasks},
                      teamtask::instances::generate({.family = teamtask::instances::Family::uniform,
                                                     .agents = agents,
                                                     .tasks = tasks,
                                                     .seed = 1,
                                                     .max_bundle = max_bundle}))
             .first;
  }
  return it->second;
}

/// range(0), range(1), range(2): agents, tasks, L_t; range(3): 0 fixed 10 ms, 1 10 ms +- 5 ms;
/// range(4): relaying, 0 flood, 1 pruned (the default), 2 pruned with idle heartbeats,
/// 3 pruned with digest heartbeats (docs/acbba.md "Relay pruning", "Idle heartbeats",
/// "Digest heartbeats").
void BM_Acbba(benchmark::State& state) {
  const Problem& p = instance(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
                              static_cast<int>(state.range(2)));
  teamtask::acbba::Options o;
  o.network.latency = teamtask::net::parse_latency(state.range(3) == 0 ? "0.01" : "0.01~0.005");
  const auto relay = state.range(4);
  o.relay = relay == 0 ? teamtask::acbba::Relay::flood : teamtask::acbba::Relay::pruned;
  o.idle_heartbeat = relay == 2;
  if (relay == 3) o.heartbeat_mode = teamtask::acbba::HeartbeatMode::digest;
  long long messages = 0;
  for (auto _ : state) {
    const teamtask::Solution s = teamtask::acbba::solve(p, o);
    messages = s.stats.messages.value_or(0);
    benchmark::DoNotOptimize(s.objective);
  }
  state.counters["transmissions"] = static_cast<double>(messages);
}

void BM_CbbaReference(benchmark::State& state) {
  const Problem& p = instance(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
                              static_cast<int>(state.range(2)));
  for (auto _ : state) benchmark::DoNotOptimize(teamtask::cbba::solve(p).objective);
}

}  // namespace

BENCHMARK(BM_Acbba)->Args({20, 40, 4, 0, 1})->Args({20, 40, 4, 1, 1})
    ->Args({100, 2000, 10, 0, 0})->Args({100, 2000, 10, 1, 0})->Args({100, 2000, 10, 0, 1})->Args({100, 2000, 10, 1, 1})
    ->Args({100, 2000, 10, 0, 2})->Args({100, 2000, 10, 1, 2})
    ->Args({100, 2000, 10, 0, 3})->Args({100, 2000, 10, 1, 3})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CbbaReference)->Args({20, 40, 4})->Args({100, 2000, 10})->Unit(benchmark::kMillisecond);
