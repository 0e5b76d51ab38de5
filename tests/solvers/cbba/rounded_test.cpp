// Rounded legs (SPEC 1 `distance`) can break the triangle inequality: a task
// out of reach on the direct leg can be reached through another task. CBBA
// must then keep every task at every bundle depth, as SGA does
// (docs/cbba.md, "Rounded distances").

#include <limits>

#include <gtest/gtest.h>

#include "instances/generate.hpp"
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
