// ACBBA runs on the network model (docs/acbba.md): on every family and
// network shape, with latency jitter, 0-30 % loss and link flaps, every run
// reaches quiescence with full agreement and conflict-free plans the checker
// accepts; the same seed gives the same run, other seeds other valid runs.

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <string>
#include <tuple>

#include <gtest/gtest.h>

#include "instances/generate.hpp"
#include "model/error.hpp"
#include "net/graph.hpp"
#include "solvers/acbba/acbba.hpp"
#include "solvers/sga/sga.hpp"
#include "verify/check.hpp"

namespace teamtask::acbba {
namespace {

using instances::Family;
using instances::NetworkShape;

/// One network condition of the sweep.
struct Condition {
  const char* name;
  const char* latency;
  double loss;
  const char* flaps;
};

constexpr Condition kConditions[] = {
    {"lossless", "1", 0.0, "none"},
    {"jitter", "1~0.9", 0.0, "none"},
    {"loss10", "1~0.5", 0.1, "none"},
    {"loss30", "exp:0.2:1", 0.3, "none"},
    {"flaps", "1~0.5", 0.05, "40:5"},
};

Options options_for(const Condition& c, std::uint64_t seed) {
  Options o;
  o.network.latency = net::parse_latency(c.latency);
  o.network.loss = c.loss;
  o.network.flaps = net::parse_link_flaps(c.flaps);
  o.network.seed = seed;
  return o;
}

/// Tasks held by more than one plan.
int conflicts(const Solution& s, int num_tasks) {
  std::vector<int> holders(static_cast<std::size_t>(num_tasks), 0);
  int count = 0;
  for (const AgentPlan& plan : s.plans) {
    for (const TaskIndex j : plan.path) count += ++holders[static_cast<std::size_t>(j)] == 2 ? 1 : 0;
  }
  return count;
}

/// Outcome of the runs of one condition in a sweep.
struct Tally {
  int runs = 0;
  int converged = 0;
  std::vector<double> times;    ///< simulated convergence time of the converged runs
  std::vector<double> messages; ///< hop transmissions of the converged runs
};

/// Runs every condition on one instance (budget 20 000 transmissions per
/// run); checks validity of every run (conflict-free, verify accepts) and
/// that a converged run needed no conflict resolution or repair.
void sweep_instance(const Problem& p, std::uint64_t seed, const std::string& shape, Tally (&tally)[5], Relay relay,
                    bool idle_heartbeat, HeartbeatMode mode) {
  for (std::size_t n = 0; n < std::size(kConditions); ++n) {
    const Condition& c = kConditions[n];
    const std::string what = p.name() + " " + shape + " " + c.name;
    Options o = options_for(c, seed);
    o.max_messages = 20000;
    o.relay = relay;
    o.idle_heartbeat = idle_heartbeat;
    o.heartbeat_mode = mode;
    // TEAMTASK_ACBBA_DIGEST_SETTLE: Options::digest_settle_s (by hand, BigSweep).
    if (const char* settle = std::getenv("TEAMTASK_ACBBA_DIGEST_SETTLE")) o.digest_settle_s = std::stod(settle);
    const Solution s = solve(p, o);
    Tally& t = tally[n];
    ++t.runs;
    if (s.status == Status::converged) {
      ++t.converged;
      t.times.push_back(s.stats.extra.at("simulated_time_s"));
      t.messages.push_back(static_cast<double>(s.stats.messages.value_or(0)));
      EXPECT_EQ(s.stats.extra.at("conflicts_dropped"), 0.0) << what;
      EXPECT_EQ(s.stats.extra.at("repairs"), 0.0) << what;
    } else {
      std::cout << "not converged: " << what << "\n";
    }
    EXPECT_EQ(conflicts(s, p.num_tasks()), 0) << what;
    const auto report = verify::check(p, to_record(p, s));
    EXPECT_TRUE(report.ok()) << what << ": " << report.violation->message;
  }
}

/// Sizes x seeds of one family and shape (connected instances only).
void sweep(Family family, NetworkShape shape, std::uint64_t seeds, Tally (&tally)[5], Relay relay = Options{}.relay,
           bool idle_heartbeat = false, HeartbeatMode mode = Options{}.heartbeat_mode) {
  for (const auto& [agents, tasks] : {std::pair{3, 8}, std::pair{6, 20}, std::pair{10, 30}}) {
    for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
      const Problem p = instances::generate({.family = family,
                                             .agents = agents,
                                             .tasks = family == Family::tethered ? agents : tasks,
                                             .seed = seed,
                                             .network = shape,
                                             .range = 6000.0});
      if (!net::Graph::of(p).connected()) continue;
      sweep_instance(p, seed, instances::to_string(shape), tally, relay, idle_heartbeat, mode);
    }
  }
}

class AcbbaOnEveryShape : public ::testing::TestWithParam<std::tuple<Family, NetworkShape>> {};

// Every run converges within the default budgets (docs/acbba.md "Measured
// agreement"): lossless with a fixed latency or jitter, with 10 % and 30 %
// loss, and with 5 % loss and link flaps; every run's plans are
// conflict-free and verified. The code before the whole-view heartbeat,
// reading 4 and the exact hold deadline left 384 of the 1620 runs of this
// sweep not converged.
TEST_P(AcbbaOnEveryShape, ConvergesConflictFreeAndVerified) {
  const auto [family, shape] = GetParam();
  Tally tally[5];
  sweep(family, shape, 3, tally);
  for (std::size_t n = 0; n < std::size(kConditions); ++n) {
    EXPECT_GE(tally[n].runs, 2) << kConditions[n].name;
    EXPECT_EQ(tally[n].converged, tally[n].runs) << kConditions[n].name;
  }
}

// The same sweep with digest heartbeats (docs/acbba.md "Digest heartbeats"):
// every run of every family and shape is conflict-free and verified, with
// loss and link flaps; every lossless run converges, and at least 99 % of
// the lossy ones of each condition (3 of the 317 runs with flaps are
// livelocks, the kind of "Measured agreement"; the whole-view heartbeat
// converges in all 317).
TEST(AcbbaDigest, ConvergesConflictFreeAndVerifiedOnEveryShape) {
  Tally tally[5];
  for (const Family f : {Family::uniform, Family::clustered, Family::tight_windows, Family::heterogeneous,
                         Family::return_deadline, Family::tethered}) {
    for (const NetworkShape s : {NetworkShape::full, NetworkShape::range, NetworkShape::line, NetworkShape::ring,
                                 NetworkShape::star, NetworkShape::tree}) {
      sweep(f, s, 3, tally, Options{}.relay, false, HeartbeatMode::digest);
    }
  }
  for (std::size_t n = 0; n < std::size(kConditions); ++n) {
    const Tally& t = tally[n];
    EXPECT_GE(t.runs, 300) << kConditions[n].name;  // 317: the connected instances
    if (kConditions[n].loss == 0.0) {
      EXPECT_EQ(t.converged, t.runs) << kConditions[n].name;
    } else {
      EXPECT_GE(t.converged * 100, t.runs * 99) << kConditions[n].name;
    }
  }
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// The bigger sweep quoted in docs/acbba.md (run by hand:
// test_acbba --gtest_also_run_disabled_tests --gtest_filter='*BigSweep*';
// TEAMTASK_ACBBA_SEEDS sets the seeds per size, default 10;
// TEAMTASK_ACBBA_RELAY=flood or pruned the relaying, default Options{}.relay;
// TEAMTASK_ACBBA_IDLE_HEARTBEAT=1 idle heartbeats;
// TEAMTASK_ACBBA_HEARTBEAT=digest or full the heartbeat mode, default Options{}.heartbeat_mode;
// TEAMTASK_ACBBA_DIGEST_SETTLE the digest settle time, default Options{}.digest_settle_s).
TEST(AcbbaSweep, DISABLED_BigSweep) {
  const char* env = std::getenv("TEAMTASK_ACBBA_SEEDS");
  const std::uint64_t seeds = env != nullptr ? std::stoull(env) : 10;
  const char* relay_env = std::getenv("TEAMTASK_ACBBA_RELAY");
  Relay relay = Options{}.relay;
  if (relay_env != nullptr) relay = std::string(relay_env) == "flood" ? Relay::flood : Relay::pruned;
  const char* idle_env = std::getenv("TEAMTASK_ACBBA_IDLE_HEARTBEAT");
  const bool idle = idle_env != nullptr && std::string(idle_env) == "1";
  const char* mode_env = std::getenv("TEAMTASK_ACBBA_HEARTBEAT");
  HeartbeatMode mode = Options{}.heartbeat_mode;
  if (mode_env != nullptr) mode = std::string(mode_env) == "digest" ? HeartbeatMode::digest : HeartbeatMode::full;
  Tally tally[5];
  for (const Family f : {Family::uniform, Family::clustered, Family::tight_windows, Family::heterogeneous,
                         Family::return_deadline, Family::tethered}) {
    for (const NetworkShape s : {NetworkShape::full, NetworkShape::range, NetworkShape::line, NetworkShape::ring,
                                 NetworkShape::star, NetworkShape::tree}) {
      sweep(f, s, seeds, tally, relay, idle, mode);
    }
  }
  std::cout << "| condition | converged / runs | median simulated time | median transmissions |\n";
  for (std::size_t n = 0; n < std::size(kConditions); ++n) {
    const Tally& t = tally[n];
    std::cout << "| " << kConditions[n].name << " | " << t.converged << " / " << t.runs << " | " << median(t.times)
              << " | " << median(t.messages) << " |\n";
    // Without loss every run converges; with loss at least 99 % (docs/acbba.md
    // "Measured agreement": the rest is a known livelock, not a lost message).
    if (kConditions[n].loss == 0.0) {
      EXPECT_EQ(t.converged, t.runs) << kConditions[n].name;
    } else {
      EXPECT_GE(t.converged * 100, t.runs * 99) << kConditions[n].name;
    }
  }
}

// How often ACBBA equals SGA (docs/acbba.md "ACBBA and SGA"; run by hand):
// lossless, fixed latency, full network, constant fuel, 5 families x seeds
// 1-10 x {5 x 20, 10 x 40}.
TEST(AcbbaSweep, DISABLED_EqualsSgaCount) {
  int runs = 0;
  int converged = 0;
  int equal = 0;
  for (const Family f :
       {Family::uniform, Family::clustered, Family::tight_windows, Family::heterogeneous, Family::return_deadline}) {
    for (const auto& [agents, tasks] : {std::pair{5, 20}, std::pair{10, 40}}) {
      for (std::uint64_t seed = 1; seed <= 10; ++seed) {
        const Problem p = instances::generate({.family = f, .agents = agents, .tasks = tasks, .seed = seed});
        const Solution s = solve(p);
        ++runs;
        converged += s.status == Status::converged ? 1 : 0;
        if (s.plans == sga::solve(p).plans) {
          ++equal;
        } else {
          std::cout << "differs from SGA: " << p.name() << "\n";
        }
      }
    }
  }
  std::cout << converged << " of " << runs << " converge, " << equal << " equal SGA\n";
  EXPECT_EQ(converged, runs);
}

std::string case_name(const ::testing::TestParamInfo<std::tuple<Family, NetworkShape>>& info) {
  std::string n = std::string(instances::to_string(std::get<0>(info.param))) + "_" +
                  instances::to_string(std::get<1>(info.param));
  std::replace(n.begin(), n.end(), '-', '_');
  return n;
}

INSTANTIATE_TEST_SUITE_P(
    EveryFamilyAndShape, AcbbaOnEveryShape,
    ::testing::Combine(::testing::Values(Family::uniform, Family::clustered, Family::tight_windows,
                                         Family::heterogeneous, Family::return_deadline, Family::tethered),
                       ::testing::Values(NetworkShape::full, NetworkShape::range, NetworkShape::line,
                                         NetworkShape::ring, NetworkShape::star, NetworkShape::tree)),
    case_name);

TEST(Acbba, SameSeedSameRun) {
  const Problem p = instances::generate({.agents = 8, .tasks = 30, .seed = 4, .network = NetworkShape::ring});
  for (const Condition& c : kConditions) {
    Options o = options_for(c, 7);
    o.max_messages = 20000;
    const Solution a = solve(p, o);
    const Solution b = solve(p, o);
    EXPECT_EQ(a.plans, b.plans) << c.name;
    EXPECT_EQ(a.objective, b.objective) << c.name;
    EXPECT_EQ(a.stats.messages, b.stats.messages) << c.name;
    EXPECT_EQ(a.stats.bytes, b.stats.bytes) << c.name;
    EXPECT_EQ(a.stats.extra, b.stats.extra) << c.name;
  }
}

TEST(Acbba, OtherSeedsOtherRunsAllValid) {
  const Problem p = instances::generate({.agents = 8, .tasks = 30, .seed = 4, .network = NetworkShape::ring});
  const Condition c = kConditions[3];  // 30 % loss, exponential latency
  int distinct = 0;
  Options o = options_for(c, 1);
  o.max_messages = 20000;
  const Solution first = solve(p, o);
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    o.network.seed = seed;
    const Solution s = solve(p, o);
    EXPECT_EQ(conflicts(s, p.num_tasks()), 0) << seed;
    EXPECT_TRUE(verify::check(p, to_record(p, s)).ok()) << seed;
    if (s.stats.messages != first.stats.messages || s.stats.extra != first.stats.extra) ++distinct;
  }
  EXPECT_GE(distinct, 5);  // the seed drives latency and loss draws
}

// Lossless, fixed latency, full network, constant fuel: ACBBA settles on
// SGA's assignment in 97 of 100 instances (docs/acbba.md "ACBBA and SGA");
// it is not guaranteed: here it agrees on a valid assignment that differs.
TEST(Acbba, CanAgreeOnAnAssignmentOtherThanSga) {
  const Problem p = instances::generate({.family = Family::heterogeneous, .agents = 5, .tasks = 20, .seed = 2});
  const Solution s = solve(p);
  EXPECT_EQ(s.status, Status::converged);
  EXPECT_TRUE(verify::check(p, to_record(p, s)).ok());
  EXPECT_NE(s.plans, sga::solve(p).plans);
}

TEST(Acbba, UsuallyEqualsSgaOnAFullLosslessNetwork) {
  int equal = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const Problem p = instances::generate({.family = Family::uniform, .agents = 10, .tasks = 40, .seed = seed});
    const Solution s = solve(p);
    EXPECT_EQ(s.status, Status::converged) << seed;
    equal += s.plans == sga::solve(p).plans ? 1 : 0;
  }
  EXPECT_EQ(equal, 10);  // uniform 10 x 40, seeds 1..10: all equal (docs/acbba.md)
}

}  // namespace
}  // namespace teamtask::acbba

namespace teamtask::acbba {
namespace {

// docs/acbba.md "Reordering and batching": with jitter the table alone ran
// away (2 000 000 transmissions within 0.08 simulated s on this instance,
// still growing); in-order delivery per sender and batching settle it.
TEST(Acbba, SettlesUnderJitterAndReordering) {
  const Problem p = instances::generate({.family = Family::uniform, .agents = 10, .tasks = 20, .seed = 1});
  const Solution sga = sga::solve(p);
  for (const char* latency : {"0.01~0.005", "exp:0.002:0.008"}) {
    Options o;
    o.network.latency = net::parse_latency(latency);
    o.max_messages = 20000;
    const Solution s = solve(p, o);
    EXPECT_EQ(s.status, Status::converged) << latency;
    EXPECT_LT(s.stats.messages.value_or(0), 5000) << latency;
    EXPECT_DOUBLE_EQ(s.objective, sga.objective) << latency;
  }
  // Held messages are counted; a fixed latency holds none.
  Options fixed;
  fixed.network.latency = net::parse_latency("0.01");
  EXPECT_EQ(solve(p, fixed).stats.extra.at("reordered"), 0.0);
}

TEST(Acbba, BatchDefaultsToTheLatencySpread) {
  EXPECT_EQ(default_batch(net::parse_latency("0.01")), 0.0);
  EXPECT_DOUBLE_EQ(default_batch(net::parse_latency("0.01~0.005")), 0.01);
  EXPECT_DOUBLE_EQ(default_batch(net::parse_latency("exp:0.002:0.008")), 0.008);
  EXPECT_DOUBLE_EQ(hold_time(net::parse_latency("0.01"), 0.1), 0.03);
}

}  // namespace
}  // namespace teamtask::acbba
