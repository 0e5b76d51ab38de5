// The names of entry values (solvers/acbba/agent.hpp ValueId) only skip
// entries the receiver already holds: a run with them is the run that
// compares every received entry by value (Options::compare_by_value), the
// same plans, objective, transmissions, bytes and statistics, on every
// family, several network shapes, with jitter, loss, link flaps and a
// continued run.

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "instances/generate.hpp"
#include "net/graph.hpp"
#include "solvers/acbba/acbba.hpp"

namespace teamtask::acbba {
namespace {

using instances::Family;
using instances::NetworkShape;

void expect_same_run(const Problem& p, Options o, const std::string& what) {
  o.compare_by_value = false;
  std::vector<std::vector<Entry>> named_views;
  const Solution named = solve(p, o, &named_views);
  o.compare_by_value = true;
  std::vector<std::vector<Entry>> valued_views;
  const Solution valued = solve(p, o, &valued_views);
  EXPECT_EQ(named.status, valued.status) << what;
  EXPECT_EQ(named.plans, valued.plans) << what;
  EXPECT_EQ(named.objective, valued.objective) << what;
  EXPECT_EQ(named.stats.messages, valued.stats.messages) << what;
  EXPECT_EQ(named.stats.bytes, valued.stats.bytes) << what;
  EXPECT_EQ(named.stats.extra, valued.stats.extra) << what;
  EXPECT_EQ(named_views, valued_views) << what;
}

TEST(AcbbaValueIds, NamesChangeNoRun) {
  const char* latencies[] = {"1", "1~0.9", "1~0.5", "exp:0.2:1"};
  const double losses[] = {0.0, 0.0, 0.1, 0.3};
  int runs = 0;
  for (const Family f : {Family::uniform, Family::clustered, Family::tight_windows, Family::heterogeneous,
                         Family::return_deadline, Family::tethered}) {
    for (const NetworkShape shape : {NetworkShape::full, NetworkShape::line, NetworkShape::tree}) {
      const Problem p = instances::generate(
          {.family = f, .agents = 8, .tasks = f == Family::tethered ? 8 : 24, .seed = 3, .network = shape});
      if (!net::Graph::of(p).connected()) continue;
      for (std::size_t c = 0; c < std::size(latencies); ++c) {
        Options o;
        o.network.latency = net::parse_latency(latencies[c]);
        o.network.loss = losses[c];
        o.network.seed = 5;
        o.max_messages = 20000;
        if (c == 2) o.network.flaps = net::parse_link_flaps("40:5");
        expect_same_run(p, o, p.name() + " " + instances::to_string(shape) + " " + latencies[c]);
        ++runs;
      }
    }
  }
  EXPECT_GE(runs, 60);
}

// A continued run (docs/acbba.md "Continuing a run") seeds every view; the
// seeded entries are named afresh.
TEST(AcbbaValueIds, NamesChangeNoContinuedRun) {
  const Problem p = instances::generate({.agents = 10, .tasks = 30, .seed = 2});
  Options o;
  o.network.latency = net::parse_latency("0.01~0.005");
  std::vector<std::vector<Entry>> views;
  (void)solve(p, o, &views);
  o.initial = views;
  o.clock_start = 10.0;
  expect_same_run(p, o, "continued");
}

}  // namespace
}  // namespace teamtask::acbba
