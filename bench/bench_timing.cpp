// Figures of docs/timing.md: the cost of eq. 2.2's 1-D timing solvers per score kind
// (closed form vs NLopt's global method), of a whole insertion query on a
// path of 10 tasks per score mode, and of re-timing one path per method.
// Windows and paths are drawn once, outside the timing loops.

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "instances/generate.hpp"
#include "scoring/insertion.hpp"
#include "timing/best_time.hpp"
#include "timing/retime.hpp"

namespace {

using teamtask::Problem;
using teamtask::ScoreFunction;
using teamtask::Task;
using teamtask::TaskIndex;
using teamtask::instances::ScoreMode;
using teamtask::timing::RetimeMethod;
using teamtask::timing::TimingSolver;

/// Instance kinds of the benchmarks: the generator's score modes plus
/// gaussian revisit tasks with three peaks (no closed form).
enum Kind { kExponential, kLinear, kGaussian, kGaussian3, kTriangular, kPiecewise, kMixed };
const char* const kKindNames[] = {"exponential", "linear", "gaussian", "gaussian3", "triangular", "piecewise", "mixed"};

Problem instance(Kind kind, int agents, int tasks, int max_bundle) {
  const ScoreMode modes[] = {ScoreMode::exponential, ScoreMode::linear, ScoreMode::revisit_gaussian,
                             ScoreMode::revisit_gaussian, ScoreMode::revisit_triangular, ScoreMode::piecewise,
                             ScoreMode::mixed};
  const Problem base = teamtask::instances::generate(
      {.agents = agents, .tasks = tasks, .seed = 7, .max_bundle = max_bundle, .score = modes[kind]});
  if (kind != kGaussian3) return base;
  Problem::Data d = base.data();
  for (Task& t : d.tasks) {
    const double w = t.end - t.start;
    t.score.peaks = {{.time = t.start + 0.2 * w, .width = 0.05 * w, .weight = 0.6},
                     {.time = t.start + 0.5 * w, .width = 0.08 * w, .weight = 1.0},
                     {.time = t.start + 0.85 * w, .width = 0.05 * w, .weight = 0.8}};
  }
  return Problem(std::move(d));
}

struct Window {
  TaskIndex task;
  double lo, hi;
};

std::vector<Window> windows(const Problem& p) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Window> out;
  for (int k = 0; k < 256; ++k) {
    const TaskIndex j = static_cast<TaskIndex>(k % p.num_tasks());
    const Task& t = p.task(j);
    const double lo = t.start + 0.5 * (t.end - t.start) * u(rng);
    out.push_back({j, lo, lo + (t.end - lo) * u(rng)});
  }
  return out;
}

// range(0): Kind; range(1): 0 automatic, 1 global.
void BM_BestTime(benchmark::State& state) {
  const auto kind = static_cast<Kind>(state.range(0));
  const Problem p = instance(kind, 1, 256, 4);
  const std::vector<Window> w = windows(p);
  const TimingSolver solver = state.range(1) == 0 ? TimingSolver::automatic : TimingSolver::global;
  std::size_t k = 0;
  for (auto _ : state) {
    const Window& x = w[k];
    benchmark::DoNotOptimize(teamtask::timing::best_time(p.task(x.task), x.lo, x.hi, solver));
    k = (k + 1) % w.size();
  }
  state.SetLabel(std::string(kKindNames[kind]) + (state.range(1) == 0 ? "/automatic" : "/nlopt-direct-l"));
}
BENCHMARK(BM_BestTime)->ArgsProduct({{kExponential, kLinear, kGaussian, kGaussian3, kTriangular, kPiecewise}, {0, 1}});

// One best_insertion() on a 10-task path (agent 0 of a 1 x 400 instance).
void BM_InsertionQuery(benchmark::State& state) {
  const auto kind = static_cast<Kind>(state.range(0));
  const Problem p = instance(kind, 1, 400, 10);
  teamtask::scoring::PathState path(p, 0);
  for (TaskIndex j = 0; j < p.num_tasks() && path.size() < 10; ++j) {
    if (const auto ins = path.best_insertion(j); ins.feasible()) path.insert(j, ins.position, ins.time);
  }
  TaskIndex j = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(path.best_insertion(j));
    j = (j + 1) % p.num_tasks();
  }
  state.counters["path_len"] = path.size();
  state.SetLabel(kKindNames[kind]);
}
BENCHMARK(BM_InsertionQuery)->DenseRange(kExponential, kMixed);

// Re-timing one agent's greedy path of up to `range(1)` tasks.
void BM_Retime(benchmark::State& state) {
  const auto kind = static_cast<Kind>(state.range(0));
  const auto method = static_cast<RetimeMethod>(state.range(2));
  const Problem p = instance(kind, 1, 400, static_cast<int>(state.range(1)));
  teamtask::scoring::PathState path(p, 0);
  for (TaskIndex j = 0; j < p.num_tasks() && path.size() < state.range(1); ++j) {
    if (const auto ins = path.best_insertion(j); ins.feasible()) path.insert(j, ins.position, ins.time);
  }
  const std::vector<TaskIndex> order(path.tasks().begin(), path.tasks().end());
  const std::vector<double> times(path.times().begin(), path.times().end());
  double gain = 0.0;
  for (auto _ : state) {
    const auto r = teamtask::timing::retime_path(p, 0, order, method, times);
    gain = r->reward;
    benchmark::DoNotOptimize(gain);
  }
  state.counters["path_len"] = static_cast<double>(order.size());
  state.SetLabel(std::string(kKindNames[kind]) + "/" + teamtask::timing::to_string(method));
}
BENCHMARK(BM_Retime)
    ->Args({kTriangular, 10, static_cast<int>(RetimeMethod::dp)})
    ->Args({kPiecewise, 10, static_cast<int>(RetimeMethod::dp)})
    ->Args({kTriangular, 10, static_cast<int>(RetimeMethod::ascent)})
    ->Args({kTriangular, 10, static_cast<int>(RetimeMethod::automatic)})
    ->Args({kGaussian, 10, static_cast<int>(RetimeMethod::ascent)})
    ->Args({kGaussian, 10, static_cast<int>(RetimeMethod::ipopt)})
    ->Args({kGaussian, 10, static_cast<int>(RetimeMethod::automatic)})
    ->Args({kExponential, 10, static_cast<int>(RetimeMethod::earliest)})
    ->Args({kExponential, 10, static_cast<int>(RetimeMethod::ipopt)});

// The LP on concave paths: linear scores with slope >= 0 that never reach
// the floor are concave on their windows.
void BM_RetimeLp(benchmark::State& state) {
  Problem::Data d = instance(kExponential, 1, 400, 10).data();
  for (Task& t : d.tasks) t.score = {.kind = ScoreFunction::Kind::linear, .slope = 0.5 * t.value / (t.end - t.start + 1.0)};
  const Problem p(std::move(d));
  teamtask::scoring::PathState path(p, 0);
  for (TaskIndex j = 0; j < p.num_tasks() && path.size() < 10; ++j) {
    if (const auto ins = path.best_insertion(j); ins.feasible()) path.insert(j, ins.position, ins.time);
  }
  const std::vector<TaskIndex> order(path.tasks().begin(), path.tasks().end());
  const auto method = static_cast<RetimeMethod>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(teamtask::timing::retime_path(p, 0, order, method));
  state.counters["path_len"] = static_cast<double>(order.size());
  state.SetLabel(std::string("linear-concave/") + teamtask::timing::to_string(method));
}
BENCHMARK(BM_RetimeLp)
    ->Arg(static_cast<int>(RetimeMethod::lp))
    ->Arg(static_cast<int>(RetimeMethod::dp))
    ->Arg(static_cast<int>(RetimeMethod::ipopt));

}  // namespace
