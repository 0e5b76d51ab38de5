// General score functions (docs/timing.md) across the decentralized methods: on generated instances of every
// score mode (instances/scores.hpp) and several families,
//  - the checker accepts every solution, and every insertion SGA, CBBA and
//    CNP recorded scores within 1e-6 of the independent re-solve of eq. 2.2
//    (verify/timing.hpp);
//  - with constant fuel CBBA still equals SGA: with the path's times fixed an
//    insertion window only shrinks as the path grows, so the best reward over
//    it (hence c_ij) never increases, whatever the shape of the score;
//  - with path fuel and bid warping CBBA converges conflict-free;
//  - --retime never lowers the objective and keeps the solution feasible.

#include <gtest/gtest.h>

#include <tuple>

#include "instances/generate.hpp"
#include "io/json_io.hpp"
#include "scoring/path_score.hpp"
#include "scoring/retime_plans.hpp"
#include "solvers/cbba/cbba.hpp"
#include "solvers/cnp/cnp.hpp"
#include "solvers/sga/sga.hpp"
#include "verify/check.hpp"
#include "verify/timing.hpp"

namespace teamtask {
namespace {

using instances::Family;
using instances::ScoreMode;

Problem make(Family family, ScoreMode score, std::uint64_t seed, FuelModel fuel, int agents = 6, int tasks = 24) {
  return instances::generate({.family = family, .agents = agents, .tasks = tasks, .seed = seed,
                              .fuel_model = fuel, .score = score});
}

/// The record a solution file would hold (ids), through the JSON writer and reader.
SolutionRecord as_file(const Problem& p, const Solution& s) {
  return io::parse_solution(io::solution_to_json(to_record(p, s)), "solution.json");
}

void expect_verified_with_sound_timing(const Problem& p, const Solution& s) {
  const SolutionRecord r = as_file(p, s);
  const verify::CheckReport report = verify::check(p, r);
  EXPECT_TRUE(report.ok()) << s.method << " on " << p.name() << ": " << report.violation->message;
  ASSERT_FALSE(r.insertions.empty()) << s.method << " on " << p.name();
  const verify::InsertionAudit audit = verify::audit_insertions(p, r, {.tolerance = 1e-6, .samples = 500});
  EXPECT_TRUE(audit.ok()) << s.method << " on " << p.name() << ": " << audit.violation->message;
  EXPECT_EQ(audit.checked, r.insertions.size());
}

class ScoreModes : public ::testing::TestWithParam<std::tuple<ScoreMode, Family>> {};

TEST_P(ScoreModes, InsertionsSolveEq22AndCbbaEqualsSga) {
  const auto [mode, family] = GetParam();
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const Problem p = make(family, mode, seed, FuelModel::constant);
    const Solution sga = sga::solve(p, {.record_insertions = true});
    const Solution cbba = cbba::solve(p, {.record_insertions = true});
    const Solution cnp = cnp::solve(p, {.record_insertions = true});
    for (const Solution* s : {&sga, &cbba, &cnp}) expect_verified_with_sound_timing(p, *s);
    EXPECT_EQ(cbba.status, Status::converged);
    EXPECT_EQ(cbba.plans, sga.plans) << p.name();
    const Solution two = cbba::solve(p, {.threads = 2});
    EXPECT_EQ(two.plans, cbba.plans) << p.name();
  }
}

TEST_P(ScoreModes, WarpedCbbaConvergesWithPathFuel) {
  const auto [mode, family] = GetParam();
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const Problem p = make(family, mode, seed, FuelModel::path);
    const Solution s = cbba::solve(p, {.bid_warping = true, .record_insertions = true});
    EXPECT_EQ(s.status, Status::converged) << p.name();
    expect_verified_with_sound_timing(p, s);
  }
}

TEST_P(ScoreModes, RetimingNeverLowersTheObjective) {
  const auto [mode, family] = GetParam();
  const Problem p = make(family, mode, 7, FuelModel::constant);
  Solution s = sga::solve(p);
  const double before = s.objective;
  const double gain = scoring::retime_plans(p, s.plans);
  s.objective = scoring::objective(p, s.plans);
  EXPECT_GE(gain, 0.0);
  EXPECT_NEAR(s.objective, before + gain, 1e-6 * std::max(1.0, before));
  EXPECT_TRUE(verify::check(p, as_file(p, s)).ok());
}

INSTANTIATE_TEST_SUITE_P(
    Modes, ScoreModes,
    ::testing::Combine(::testing::Values(ScoreMode::linear, ScoreMode::revisit_gaussian, ScoreMode::revisit_triangular,
                                         ScoreMode::piecewise, ScoreMode::mixed),
                       ::testing::Values(Family::uniform, Family::tight_windows, Family::return_deadline,
                                         Family::heterogeneous)),
    [](const auto& p) {
      std::string n = std::string(instances::to_string(std::get<0>(p.param))) + "_" +
                      instances::to_string(std::get<1>(p.param));
      for (char& c : n) {
        if (c == '-') c = '_';
      }
      return n;
    });

TEST(ScoreModesTiming, EarliestTimingIsAuditedAsShortOnRevisitTasks) {
  // The audit can fail: docs/spec.md §3's t = lo leaves reward on the table when the
  // peak lies inside the window.
  const Problem p = make(Family::uniform, ScoreMode::revisit_gaussian, 2, FuelModel::constant);
  const Solution s = sga::solve(p, {.timing = scoring::InsertionTiming::earliest, .record_insertions = true});
  const verify::InsertionAudit audit = verify::audit_insertions(p, as_file(p, s));
  ASSERT_FALSE(audit.ok());
  EXPECT_EQ(audit.violation->kind, verify::ViolationKind::insertion_shortfall);
  EXPECT_GT(audit.worst_shortfall, 1.0);
}

}  // namespace
}  // namespace teamtask
