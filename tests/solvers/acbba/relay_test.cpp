// Relay pruning (docs/acbba.md "Relay pruning"; RFC 3626 multipoint relays):
// which senders cover a receiver on each graph shape; an agent does not
// relay a covering sender's entry and does relay an uncovered one; pruned
// runs converge conflict-free and verified, through the heartbeats when
// hops are lost; with link flaps pruning falls back to flooding, the same run.

#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "instances/generate.hpp"
#include "net/graph.hpp"
#include "solvers/acbba/acbba.hpp"
#include "solvers/acbba/agent.hpp"
#include "solvers/acbba/relay.hpp"
#include "tests/solvers/acbba/expect_valid.hpp"
#include "verify/check.hpp"

namespace teamtask::acbba {
namespace {

using instances::Family;
using instances::NetworkShape;

net::Graph graph_of(int n, const std::vector<std::pair<AgentIndex, AgentIndex>>& links) {
  net::Graph g(n);
  for (const auto& [a, b] : links) g.link(a, b);
  return g;
}

TEST(AcbbaRelay, EverySenderCoversOnACompleteGraph) {
  const net::Graph g = net::Graph::complete(5);
  for (AgentIndex i = 0; i < 5; ++i) {
    const std::vector<char> c = covering_senders(g, i);
    for (AgentIndex k = 0; k < 5; ++k) EXPECT_EQ(c[static_cast<std::size_t>(k)], k == i ? 0 : 1) << i << " " << k;
  }
  // The same graph built link by link (not known complete) gives the same answer.
  net::Graph linked(5);
  for (AgentIndex a = 0; a < 5; ++a) {
    for (AgentIndex b = a + 1; b < 5; ++b) linked.link(a, b);
  }
  for (AgentIndex i = 0; i < 5; ++i) EXPECT_EQ(covering_senders(linked, i), covering_senders(g, i)) << i;
}

TEST(AcbbaRelay, OnALineNobodyIsCovered) {
  const net::Graph line = graph_of(4, {{0, 1}, {1, 2}, {2, 3}});
  EXPECT_EQ(covering_senders(line, 0), (std::vector<char>{0, 0, 0, 0}));  // a leaf keeps its relay to the sender
  EXPECT_EQ(covering_senders(line, 1), (std::vector<char>{0, 0, 0, 0}));  // 2 never hears 0, nor 0 hears 2
  EXPECT_EQ(covering_senders(line, 2), (std::vector<char>{0, 0, 0, 0}));
  EXPECT_EQ(covering_senders(line, 3), (std::vector<char>{0, 0, 0, 0}));
}

TEST(AcbbaRelay, OnAStarNobodyIsCoveredInATriangleEveryone) {
  const net::Graph star = graph_of(4, {{0, 1}, {0, 2}, {0, 3}});
  EXPECT_EQ(covering_senders(star, 0), (std::vector<char>{0, 0, 0, 0}));
  EXPECT_EQ(covering_senders(star, 2), (std::vector<char>{0, 0, 0, 0}));  // a leaf
  const net::Graph triangle = graph_of(3, {{0, 1}, {1, 2}, {0, 2}});
  EXPECT_EQ(covering_senders(triangle, 1), (std::vector<char>{1, 0, 1}));
  // A triangle 0-1-2 with a tail 2-3: 1 is covered by 0 and by 2; 2 by
  // nobody (0 and 1 do not reach 3, 3 reaches neither); 3, a leaf, by nobody.
  const net::Graph tail = graph_of(4, {{0, 1}, {1, 2}, {0, 2}, {2, 3}});
  EXPECT_EQ(covering_senders(tail, 1), (std::vector<char>{1, 0, 1, 0}));
  EXPECT_EQ(covering_senders(tail, 2), (std::vector<char>{0, 0, 0, 0}));
  EXPECT_EQ(covering_senders(tail, 3), (std::vector<char>{0, 0, 0, 0}));
}

/// Agent 1 of a 3-agent instance takes agent 2's winning claim on task 0 and
/// flushes: the entries it broadcasts, with the given covering (empty: flooding).
std::vector<WireEntry> relay_of_a_claim(std::vector<char> covering) {
  const Problem p = instances::generate({.family = Family::uniform, .agents = 3, .tasks = 6, .seed = 1});
  ValueIds ids;
  Agent agent(p, 1, true, ids);
  if (!covering.empty()) agent.prune_relays(std::move(covering));
  std::vector<WireEntry> out;
  agent.flush(0.0, out);  // the initial bundle
  const WireEntry claim{.task = 0, .id = ids.fresh(), .entry = {2, 1e9, 0.5}};
  EXPECT_TRUE(agent.receive(2, std::span<const WireEntry>(&claim, 1), 1.0));
  EXPECT_EQ(agent.entry(0), claim.entry);
  out.clear();
  agent.flush(1.0, out);
  return out;
}

bool sends_task(const std::vector<WireEntry>& out, TaskIndex j, const Entry& e) {
  return std::any_of(out.begin(), out.end(), [&](const WireEntry& w) { return w.task == j && w.entry == e; });
}

TEST(AcbbaRelay, ACoveredRelayIsNotSentAnUncoveredOneIs) {
  const Entry claim{2, 1e9, 0.5};
  EXPECT_TRUE(sends_task(relay_of_a_claim({}), 0, claim));           // flooding: the table's rebroadcast
  EXPECT_TRUE(sends_task(relay_of_a_claim({0, 0, 0}), 0, claim));    // 2 does not cover 1 (a line 0-1-2)
  EXPECT_FALSE(sends_task(relay_of_a_claim({1, 0, 1}), 0, claim));   // complete graph: pruned
}

using testing::expect_valid;

// On a full network every relay is pruned: the updates are the bidders' own
// entries and withdrawals, far fewer transmissions than flooding.
TEST(AcbbaRelay, AFullNetworkSendsNoRelay) {
  const Problem p = instances::generate({.family = Family::uniform, .agents = 10, .tasks = 30, .seed = 1});
  for (const char* latency : {"0.01", "0.01~0.005"}) {
    Options o;
    o.network.latency = net::parse_latency(latency);
    o.relay = Relay::flood;
    const Solution flood = solve(p, o);
    o.relay = Relay::pruned;
    const Solution pruned = solve(p, o);
    expect_valid(p, pruned, latency);
    EXPECT_EQ(flood.stats.extra.at("pruned_relays"), 0.0) << latency;
    EXPECT_GT(pruned.stats.extra.at("pruned_relays"), 0.0) << latency;
    EXPECT_LT(pruned.stats.extra.at("update_messages"), flood.stats.extra.at("update_messages")) << latency;
  }
}

// On a line (and a star, a tree) nobody is covered: every relay goes out,
// the run is the flooding run, statistic for statistic.
TEST(AcbbaRelay, ALineStillRelaysEverything) {
  for (const NetworkShape shape : {NetworkShape::line, NetworkShape::star, NetworkShape::tree}) {
    const Problem p = instances::generate({.family = Family::uniform, .agents = 6, .tasks = 20, .seed = 2, .network = shape});
    Options o;
    o.network.latency = net::parse_latency("1~0.5");
    o.network.loss = 0.1;
    o.relay = Relay::flood;
    const Solution flood = solve(p, o);
    o.relay = Relay::pruned;
    const Solution pruned = solve(p, o);
    expect_valid(p, pruned, instances::to_string(shape));
    EXPECT_EQ(pruned.plans, flood.plans) << instances::to_string(shape);
    EXPECT_EQ(pruned.stats.extra, flood.stats.extra) << instances::to_string(shape);
    EXPECT_EQ(pruned.stats.extra.at("pruned_relays"), 0.0) << instances::to_string(shape);
  }
}

// With 30 % loss a pruned relay is not there to make up for a lost hop;
// the heartbeats repair it and the runs converge.
/// A slow, jittered network that loses 30 % of the transmissions.
Options lossy_network(std::uint64_t seed) {
  Options o;
  o.network.latency = net::parse_latency("1~0.5");
  o.network.loss = 0.3;
  o.network.seed = seed;
  return o;
}

TEST(AcbbaRelay, WithLossTheRunStillConvergesThroughHeartbeats) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const Problem p = instances::generate({.family = Family::uniform, .agents = 8, .tasks = 24, .seed = seed});
    Options o = lossy_network(seed);
    o.relay = Relay::pruned;
    const Solution s = solve(p, o);
    expect_valid(p, s, "seed " + std::to_string(seed));
    EXPECT_GT(s.stats.extra.at("lost"), 0.0);
    EXPECT_GT(s.stats.extra.at("pruned_relays"), 0.0);
  }
}

// Every update of agent 2 to agent 1 is lost on a full network: 1 hears
// 2's bids only from the others, who prune their relays of them, and from
// 2's heartbeats; it converges all the same.
TEST(AcbbaRelay, ALinkThatLosesEveryUpdateIsRepairedByHeartbeats) {
  const Problem p = instances::generate({.family = Family::uniform, .agents = 5, .tasks = 20, .seed = 3});
  Options o;
  o.relay = Relay::pruned;
  o.drop = [](const net::Envelope& e, AgentIndex from, AgentIndex to) {
    return e.kind == kUpdateKind && from == 2 && to == 1;
  };
  const Solution s = solve(p, o);
  expect_valid(p, s, "drop 2 -> 1");
  EXPECT_GT(s.stats.extra.at("lost"), 0.0);
}

// Link flaps: the agents do not know the links of the moment, so pruning
// falls back to flooding; the run is the flooding run, statistic for statistic.
TEST(AcbbaRelay, WithLinkFlapsItIsTheFloodingRun) {
  const Problem p =
      instances::generate({.family = Family::uniform, .agents = 8, .tasks = 24, .seed = 2, .network = NetworkShape::ring});
  Options o;
  o.network.latency = net::parse_latency("1~0.5");
  o.network.loss = 0.05;
  o.network.flaps = net::parse_link_flaps("40:5");
  o.relay = Relay::flood;
  const Solution flood = solve(p, o);
  o.relay = Relay::pruned;
  const Solution pruned = solve(p, o);
  EXPECT_EQ(pruned.plans, flood.plans);
  EXPECT_EQ(pruned.stats.messages, flood.stats.messages);
  EXPECT_EQ(pruned.stats.bytes, flood.stats.bytes);
  EXPECT_EQ(pruned.stats.extra, flood.stats.extra);
  EXPECT_EQ(pruned.stats.extra.at("pruned_relays"), 0.0);
}

}  // namespace
}  // namespace teamtask::acbba

namespace teamtask::acbba {
namespace {

// Flooding against pruning run by run (docs/acbba.md "Relay pruning"; run by
// hand: test_acbba --gtest_also_run_disabled_tests --gtest_filter='*RelayComparison*'):
// 6 families x 6 shapes x 3 sizes x seeds 1-10, per condition of the sweep,
// the runs where pruning converges sooner / later in simulated time and
// sends fewer / more transmissions; both always valid.
TEST(AcbbaRelay, DISABLED_RelayComparison) {
  struct Row {
    const char* name;
    const char* latency;
    double loss;
    const char* flaps;
    int runs = 0, both = 0, only_flood = 0, only_pruned = 0, sooner = 0, later = 0, fewer = 0, more = 0;
    double flood_time = 0.0, pruned_time = 0.0, flood_messages = 0.0, pruned_messages = 0.0;
  };
  Row rows[] = {{"lossless", "1", 0.0, "none"}, {"jitter", "1~0.9", 0.0, "none"}, {"loss10", "1~0.5", 0.1, "none"},
                {"loss30", "exp:0.2:1", 0.3, "none"}, {"flaps", "1~0.5", 0.05, "40:5"}};
  for (const Family f : {Family::uniform, Family::clustered, Family::tight_windows, Family::heterogeneous,
                         Family::return_deadline, Family::tethered}) {
    for (const NetworkShape shape : {NetworkShape::full, NetworkShape::range, NetworkShape::line, NetworkShape::ring,
                                     NetworkShape::star, NetworkShape::tree}) {
      for (const auto& [agents, tasks] : {std::pair{3, 8}, std::pair{6, 20}, std::pair{10, 30}}) {
        for (std::uint64_t seed = 1; seed <= 10; ++seed) {
          const Problem p = instances::generate({.family = f,
                                                 .agents = agents,
                                                 .tasks = f == Family::tethered ? agents : tasks,
                                                 .seed = seed,
                                                 .network = shape,
                                                 .range = 6000.0});
          if (!net::Graph::of(p).connected()) continue;
          for (Row& r : rows) {
            Options o;
            o.network.latency = net::parse_latency(r.latency);
            o.network.loss = r.loss;
            o.network.flaps = net::parse_link_flaps(r.flaps);
            o.network.seed = seed;
            o.max_messages = 20000;
            o.relay = Relay::flood;
            const Solution a = solve(p, o);
            o.relay = Relay::pruned;
            const Solution b = solve(p, o);
            EXPECT_TRUE(verify::check(p, to_record(p, b)).ok()) << p.name() << " " << r.name;
            ++r.runs;
            const bool ca = a.status == Status::converged;
            const bool cb = b.status == Status::converged;
            r.only_flood += ca && !cb ? 1 : 0;
            r.only_pruned += cb && !ca ? 1 : 0;
            if (!ca || !cb) continue;
            ++r.both;
            const double ta = a.stats.extra.at("simulated_time_s");
            const double tb = b.stats.extra.at("simulated_time_s");
            const auto ma = static_cast<double>(a.stats.messages.value_or(0));
            const auto mb = static_cast<double>(b.stats.messages.value_or(0));
            r.sooner += tb < ta ? 1 : 0;
            r.later += tb > ta ? 1 : 0;
            r.fewer += mb < ma ? 1 : 0;
            r.more += mb > ma ? 1 : 0;
            r.flood_time += ta;
            r.pruned_time += tb;
            r.flood_messages += ma;
            r.pruned_messages += mb;
          }
        }
      }
    }
  }
  std::cout << "| condition | runs | converged only flooding / only pruned | both: sooner / later | fewer / more "
               "transmissions | mean time flood -> pruned | mean transmissions flood -> pruned |\n";
  for (const Row& r : rows) {
    std::cout << "| " << r.name << " | " << r.runs << " | " << r.only_flood << " / " << r.only_pruned << " | "
              << r.sooner << " / " << r.later << " | " << r.fewer << " / " << r.more << " | "
              << r.flood_time / r.both << " -> " << r.pruned_time / r.both << " | " << r.flood_messages / r.both
              << " -> " << r.pruned_messages / r.both << " |\n";
  }
}

}  // namespace
}  // namespace teamtask::acbba

namespace teamtask::acbba {
namespace {

// Idle heartbeats (docs/acbba.md "Idle heartbeats"): while every agent is
// busy on a full network with jitter no heartbeat goes out; the run still
// converges to a valid plan, and with 30 % loss the heartbeats of the idle
// agents repair what was lost.
TEST(AcbbaIdleHeartbeat, BusyAgentsSkipTheirHeartbeatsAndTheRunsStillConverge) {
  // Big enough to be busy past the first heartbeat (0.1 s).
  const Problem p = instances::generate({.family = Family::uniform, .agents = 30, .tasks = 300, .seed = 1, .max_bundle = 10});
  Options o;
  o.network.latency = net::parse_latency("0.01~0.005");
  const Solution every = solve(p, o);
  o.idle_heartbeat = true;
  const Solution idle = solve(p, o);
  expect_valid(p, idle, "idle, jitter");
  EXPECT_LT(idle.stats.extra.at("heartbeat_messages"), every.stats.extra.at("heartbeat_messages"));
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const Problem q = instances::generate({.family = Family::uniform, .agents = 8, .tasks = 24, .seed = seed});
    Options lossy = lossy_network(seed);
    lossy.idle_heartbeat = true;
    const Solution s = solve(q, lossy);
    expect_valid(q, s, "idle, loss, seed " + std::to_string(seed));
    EXPECT_GT(s.stats.extra.at("heartbeat_messages"), 0.0);
  }
}

}  // namespace
}  // namespace teamtask::acbba
