// CNP with moving targets (docs/spec.md §4, docs/cnp.md): zero velocities
// give the static run bit for bit (with sub-contracting and loss too), and
// on moving instances every plan's times are feasible against an
// independent intercept and accepted by the checker, also after
// sub-contracting, whose re-awards never lower the objective.

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "instances/generate.hpp"
#include "scoring/path_score.hpp"
#include "scoring/repair.hpp"
#include "solvers/cnp/cnp.hpp"
#include "tests/scoring/moving_reference.hpp"
#include "tests/scoring/random_problem.hpp"
#include "verify/check.hpp"

namespace teamtask::cnp {
namespace {

using instances::Family;
using instances::NetworkShape;

TEST(CnpMoving, ZeroVelocityIsBitIdenticalToStatic) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    for (const FuelModel fuel : {FuelModel::constant, FuelModel::path}) {
      const Problem p = instances::generate({.family = Family::return_deadline, .agents = 6, .tasks = 24,
                                             .seed = seed, .network = NetworkShape::line, .fuel_model = fuel});
      const Problem zero = teamtask::testing::moving_variant(p, static_cast<unsigned>(seed), 1.0, true);
      for (const bool subcontract : {false, true}) {
        const Options o{.subcontract = subcontract, .message_loss = subcontract ? 0.1 : 0.0, .seed = seed};
        const Solution a = solve(p, o), b = solve(zero, o);
        EXPECT_EQ(a.plans, b.plans) << p.name();
        EXPECT_EQ(a.objective, b.objective) << p.name();
        EXPECT_EQ(a.stats.messages, b.stats.messages) << p.name();
      }
    }
  }
}

TEST(CnpMoving, PlansAreFeasibleAndSubcontractingNeverLowersTheObjective) {
  int served = 0;
  for (const Family family : {Family::uniform, Family::clustered, Family::tight_windows, Family::heterogeneous,
                              Family::return_deadline}) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      for (const FuelModel fuel : {FuelModel::constant, FuelModel::path}) {
        const Problem base = instances::generate({.family = family, .agents = 6, .tasks = 24, .seed = seed,
                                                  .network = NetworkShape::star, .fuel_model = fuel});
        const Problem p = teamtask::testing::moving_variant(base, static_cast<unsigned>(seed) + 3, 0.5);
        const Solution plain = solve(p);
        const Solution sub = solve(p, {.subcontract = true});
        EXPECT_GE(sub.objective, plain.objective - 1e-9) << p.name();
        for (const Solution* s : {&plain, &sub}) {
          EXPECT_EQ(s->status, Status::converged) << p.name();
          EXPECT_NEAR(s->objective, scoring::objective(p, s->plans), 1e-9 * std::max(1.0, std::abs(s->objective)));
          for (AgentIndex i = 0; i < p.num_agents(); ++i) {
            EXPECT_TRUE(scoring::times_feasible(p, i, s->plans[i])) << p.name();
            EXPECT_TRUE(teamtask::testing::reference::times_ok(p, i, s->plans[i].path, s->plans[i].times))
                << p.name();
            for (const TaskIndex j : s->plans[i].path) served += p.moves(j) ? 1 : 0;
          }
          const auto report = verify::check(p, to_record(p, *s));  // the checker's own intercepts
          EXPECT_TRUE(report.ok()) << p.name() << ": " << report.violation->message;
        }
      }
    }
  }
  EXPECT_GT(served, 50);
}

}  // namespace
}  // namespace teamtask::cnp
