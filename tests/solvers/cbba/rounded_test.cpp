// Rounded legs (docs/spec.md §1 `distance`) can break the triangle inequality: a task
// out of reach on the direct leg can be reached through another task. CBBA
// must then keep every task at every bundle depth, as SGA does
// (docs/cbba.md, "Rounded distances").

#include <iostream>
#include <limits>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "instances/generate.hpp"
#include "scoring/insertion.hpp"
#include "solvers/cbba/cbba.hpp"
#include "solvers/sga/sga.hpp"
#include "verify/check.hpp"

namespace teamtask::cbba {
namespace {

/// One agent at the origin (v = 1 m/s, no fuel cost), legs floored to whole
/// metres. Task 0 at x = 0.6 (leg 0, value 10, window [0, 100]); task 1 at
/// x = 1.2 (value 5, window [0, 0.5]): its direct leg is 1 m, too long for its
/// window, but the legs 0 -> 0.6 -> 1.2 are 0 m each, so after task 0 (at t = 0)
/// it fits at t = 0. The greedy takes both: 15.
Problem detour_problem(FuelModel fuel) {
  Problem::Data d{.name = "floored-detour", .max_bundle = 2, .fuel_model = fuel};
  d.agents.push_back(Agent{.id = 0, .type = "u", .start = {0, 0, 0}, .velocity = 1});
  d.tasks.push_back(Task{.id = 0, .type = "t", .value = 10, .start = 0, .end = 100, .pos = {0.6, 0, 0}});
  d.tasks.push_back(Task{.id = 1, .type = "t", .value = 5, .start = 0, .end = 0.5, .pos = {1.2, 0, 0}});
  d.distance = DistanceRule{.round = Rounding::floor, .decimals = 0};
  return Problem(std::move(d));
}

TEST(RoundedLegs, ATaskOutOfReachAloneIsBidOnAfterTheDetourOpens) {
  for (const FuelModel fuel : {FuelModel::constant, FuelModel::path}) {
    const Problem p = detour_problem(fuel);
    const Solution greedy = sga::solve(p);
    ASSERT_EQ(greedy.objective, 15.0);
    const Solution s = solve(p);
    EXPECT_EQ(s.status, Status::converged);
    EXPECT_EQ(s.objective, 15.0);  // was 10: task 1 dropped for good at depth 0
    EXPECT_EQ(s.plans, greedy.plans);
    EXPECT_TRUE(verify::check(p, to_record(p, s)).ok());
  }
}

TEST(RoundedLegs, UnroundedLegsKeepTheFastPath) {
  // The same instance without rounding: task 1 is out of reach for good and
  // both methods stop at 10 (the lazy cache drops it, correctly).
  Problem::Data d = detour_problem(FuelModel::constant).data();
  d.distance = {};
  const Problem p(std::move(d));
  EXPECT_EQ(sga::solve(p).objective, 10.0);
  EXPECT_EQ(solve(p).objective, 10.0);
}

/// A micro-instance on a few square metres with legs floored to whole metres,
/// so that the triangle inequality fails often: `agents` agents and `tasks`
/// tasks at random points of [0, 4]^2, v = 1 m/s, windows of width 0-2 s.
Problem floored_micro(std::uint32_t seed, int agents, int tasks, FuelModel fuel) {
  std::mt19937 rng(seed);
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  Problem::Data d{.name = "floored-micro-" + std::to_string(seed), .max_bundle = 3, .fuel_model = fuel};
  for (int i = 0; i < agents; ++i) {
    d.agents.push_back(Agent{.id = i, .type = "u", .start = {uniform(0, 4), uniform(0, 4), 0},
                             .velocity = 1, .fuel = uniform(0, 0.5)});
  }
  for (int j = 0; j < tasks; ++j) {
    const double start = uniform(0, 3);
    d.tasks.push_back(Task{.id = j, .type = "t", .value = uniform(1, 10), .start = start,
                           .end = start + uniform(0, 2), .duration = uniform(0, 0.5),
                           .pos = {uniform(0, 4), uniform(0, 4), 0}, .discount = uniform(0, 0.2)});
  }
  d.distance = DistanceRule{.round = Rounding::floor, .decimals = 0};
  return Problem(std::move(d));
}

/// Does inserting a task (at its best gap, as bundle building does) into a
/// prefix that bundle building could reach raise another task's c_ij or make
/// it feasible? Then marginal gains do not diminish, the premise of Theorem 1
/// (Choi, Brunet & How 2009) fails, and CBBA need not reach SGA's assignment.
bool insertion_raises_a_bid(const Problem& p, const scoring::PathState& path, int room) {
  if (room <= 1) return false;
  for (TaskIndex k = 0; k < p.num_tasks(); ++k) {
    if (path.contains(k) || !p.compatible(path.agent(), k)) continue;
    const scoring::Insertion first = path.best_insertion(k);
    if (!first.feasible()) continue;
    scoring::PathState longer = path;
    longer.insert(k, first.position, first.time);
    for (TaskIndex j = 0; j < p.num_tasks(); ++j) {
      if (longer.contains(j) || !p.compatible(path.agent(), j)) continue;
      const scoring::Insertion before = path.best_insertion(j);
      const scoring::Insertion after = longer.best_insertion(j);
      if (after.feasible() && (!before.feasible() || after.marginal > before.marginal)) return true;
    }
    if (insertion_raises_a_bid(p, longer, room - 1)) return true;
  }
  return false;
}

bool some_insertion_raises_a_bid(const Problem& p) {
  for (AgentIndex i = 0; i < p.num_agents(); ++i) {
    if (insertion_raises_a_bid(p, scoring::PathState(p, i), p.max_bundle())) return true;
  }
  return false;
}

TEST(RoundedLegs, MicroInstancesWithFlooredLegs) {
  // One agent: CBBA is that agent's greedy, exactly SGA. Several agents:
  // CBBA == SGA wherever gains diminish; the few departures (another
  // assignment, or no convergence) all come with a bid that an insertion
  // raised (docs/cbba.md, "Rounded distances").
  int raised = 0;
  int differ = 0;
  int cycling = 0;
  for (std::uint32_t seed = 1; seed <= 3000; ++seed) {
    const int agents = 1 + static_cast<int>(seed % 3);
    const Problem p = floored_micro(seed, agents, 3 + static_cast<int>(seed % 4), FuelModel::constant);
    const Solution greedy = sga::solve(p);
    const Solution s = solve(p, {.max_rounds = 200});
    EXPECT_TRUE(verify::check(p, to_record(p, s)).ok()) << p.name();
    const bool rises = some_insertion_raises_a_bid(p);
    raised += rises ? 1 : 0;
    if (s.status != Status::converged) {
      // Growing gains can make CBBA cycle, as under the `path` model.
      ++cycling;
      EXPECT_GT(agents, 1) << p.name();
      EXPECT_TRUE(rises) << p.name() << ": not converged without any raised bid";
      continue;
    }
    EXPECT_EQ(s.stats.extra.at("repairs"), 0.0) << p.name();
    if (s.plans == greedy.plans) continue;
    ++differ;
    EXPECT_GT(agents, 1) << p.name() << ": with one agent CBBA must equal SGA";
    EXPECT_TRUE(rises) << p.name() << ": CBBA " << s.objective << ", SGA " << greedy.objective
                       << " without any raised bid";
  }
  std::cout << "floored micro-instances: 3000, " << raised << " with a raised bid, " << differ
            << " converged where CBBA != SGA, " << cycling << " not converged in 200 rounds\n";
  EXPECT_GT(raised, 100);  // the premise does fail often here
  EXPECT_LT(differ + cycling, 30);
}

TEST(RoundedLegs, TheSameMicroInstancesUnroundedEqualSga) {
  // Control: without rounding gains diminish and Theorem 1 holds exactly.
  for (std::uint32_t seed = 1; seed <= 3000; ++seed) {
    Problem::Data d = floored_micro(seed, 1 + static_cast<int>(seed % 3), 3 + static_cast<int>(seed % 4),
                                    FuelModel::constant).data();
    d.distance = {};
    const Problem p(std::move(d));
    const Solution s = solve(p);
    ASSERT_EQ(s.status, Status::converged) << p.name();
    EXPECT_EQ(s.plans, sga::solve(p).plans) << p.name();
    EXPECT_FALSE(some_insertion_raises_a_bid(p)) << p.name();
  }
}

TEST(HugeBundleLimit, AllocatesByTheTaskCountNotByLt) {
  // L_t = 2^31 - 1 used to size the per-depth caches (std::bad_alloc).
  for (const FuelModel fuel : {FuelModel::constant, FuelModel::path}) {
    for (const Rounding round : {Rounding::none, Rounding::floor}) {
      instances::GeneratorOptions o{.family = instances::Family::uniform, .agents = 4, .tasks = 12,
                                    .seed = 3, .max_bundle = std::numeric_limits<int>::max(),
                                    .fuel_model = fuel};
      o.distance.round = round;
      const Problem p = instances::generate(o);
      const Solution greedy = sga::solve(p);
      const Solution s = solve(p, {.bid_warping = fuel == FuelModel::path});
      EXPECT_EQ(s.status, Status::converged) << p.name();
      if (fuel == FuelModel::constant) {
        EXPECT_EQ(s.plans, greedy.plans) << p.name();
      }
      EXPECT_LT(s.stats.runtime_s, 5.0) << p.name();
      EXPECT_TRUE(verify::check(p, to_record(p, s)).ok()) << p.name();
    }
  }
}

}  // namespace
}  // namespace teamtask::cbba
