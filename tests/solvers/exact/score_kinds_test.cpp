// Per-task score functions in exact, lp-bound and assignment:
// exact == brute force (which re-times every order with its own oracle_timing)
// for every accepted kind, on random tiny instances and every family, with
// both column sources; lp-bound never below the optimum; no heuristic above
// it; refused kinds throw UnsupportedError with a message naming the task.

#include <gtest/gtest.h>

#include <random>

#include "brute_force.hpp"
#include "oracle_timing.hpp"
#include "model/error.hpp"
#include "scoring/path_score.hpp"
#include "solvers/exact/exact.hpp"
#include "solvers/sga/sga.hpp"
#include "tiny.hpp"
#include "timing/retime.hpp"
#include "verify/check.hpp"
#ifdef TEAMTASK_TEST_CBBA
#include "solvers/cbba/cbba.hpp"
#endif
#ifdef TEAMTASK_TEST_CNP
#include "solvers/cnp/cnp.hpp"
#endif

namespace teamtask::testing {
namespace {

double tol(double z) { return 1e-6 * std::max(1.0, std::abs(z)); }

/// verify::check's first violation (empty: the independent checker accepts
/// the solution, objective included: it has its own rewards of every kind).
std::string infeasibility(const Problem& p, const Solution& s) {
  const verify::CheckReport r = verify::check(p, to_record(p, s));
  return r.ok() ? "" : r.violation->message;
}

/// Does some plan start a task later than its earliest feasible time?
bool waits(const Problem& p, const Solution& s) {
  for (AgentIndex i = 0; i < static_cast<AgentIndex>(s.plans.size()); ++i) {
    const AgentPlan& plan = s.plans[static_cast<std::size_t>(i)];
    if (plan.path.empty()) continue;
    const auto earliest = scoring::earliest_times(p, i, plan.path);
    if (!earliest) continue;
    for (std::size_t k = 0; k < plan.times.size(); ++k) {
      if (plan.times[k] > (*earliest)[k] + 1e-6) return true;
    }
  }
  return false;
}

/// Every check of the suite on one instance; returns whether its optimum waits.
bool check_instance(const Problem& p, bool heuristics = true) {
  SCOPED_TRACE(p.name());
  const double optimum = brute_force(p).objective;
  bool waited = false;
  for (const long long budget : {50'000LL, 0LL}) {  // full enumeration, labeling pricing
    SCOPED_TRACE(budget == 0 ? "pricing" : "enumeration");
    const Solution s = exact::solve(p, {.time_limit_s = 30.0, .enumeration_budget = budget});
    EXPECT_EQ(s.status, Status::optimal);
    EXPECT_NEAR(s.objective, optimum, tol(optimum));
    EXPECT_TRUE(s.bound.has_value() && *s.bound >= optimum - tol(optimum));
    EXPECT_EQ(infeasibility(p, s), "");
    EXPECT_NEAR(scoring::objective(p, s.plans), s.objective, tol(optimum));
    const Solution lp = exact::lp_bound(p, {.time_limit_s = 30.0, .enumeration_budget = budget});
    EXPECT_TRUE(lp.bound.has_value() && *lp.bound >= optimum - tol(optimum));
    EXPECT_LE(lp.objective, optimum + tol(optimum));
    EXPECT_EQ(infeasibility(p, lp), "");
    waited = waited || waits(p, s);
  }
  if (heuristics) {
    EXPECT_LE(sga::solve(p).objective, optimum + tol(optimum)) << "sga";
#ifdef TEAMTASK_TEST_CBBA
    EXPECT_LE(cbba::solve(p).objective, optimum + tol(optimum)) << "cbba";
#endif
#ifdef TEAMTASK_TEST_CNP
    EXPECT_LE(cnp::solve(p).objective, optimum + tol(optimum)) << "cnp";
#endif
  }
  return waited;
}

struct KindCase {
  ScoreMix mix;
  FuelModel fuel;
};

std::string kind_name(const ::testing::TestParamInfo<KindCase>& info) {
  return std::string(to_string(info.param.mix)) + (info.param.fuel == FuelModel::path ? "_path" : "_constant");
}

class ScoreKinds : public ::testing::TestWithParam<KindCase> {};

TEST_P(ScoreKinds, ExactEqualsBruteForceOnTinyInstances) {
  const KindCase& c = GetParam();
  int waited = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const Problem base = tiny_problem(seed * 6007 + static_cast<std::uint64_t>(c.mix),
                                      {.max_agents = 3, .max_tasks = 6,
                                       .max_bundle = 2 + static_cast<int>(seed % 2), .fuel = c.fuel});
    const Problem p = with_scores(base, c.mix, seed);
    waited += check_instance(p) ? 1 : 0;
  }
  // The kinds whose rewards rise must make some optimum wait past the
  // earliest times (otherwise this suite would not test re-timing).
  if (c.mix == ScoreMix::non_increasing || c.mix == ScoreMix::linear_falling) {
    EXPECT_EQ(waited, 0);
  } else {
    EXPECT_GT(waited, 0);
  }
}

std::vector<KindCase> kind_cases() {
  std::vector<KindCase> out;
  for (const ScoreMix mix : {ScoreMix::linear_rising, ScoreMix::linear_falling, ScoreMix::triangular_one,
                             ScoreMix::triangular_two, ScoreMix::piecewise, ScoreMix::mixed,
                             ScoreMix::non_increasing}) {
    for (const FuelModel fuel : {FuelModel::constant, FuelModel::path}) out.push_back({mix, fuel});
  }
  return out;
}

INSTANTIATE_TEST_SUITE_P(Exact, ScoreKinds, ::testing::ValuesIn(kind_cases()), kind_name);

TEST(ScoreKindsFamily, ExactEqualsBruteForceOnEveryFamily) {
  for (const std::string& name : instances::family_names()) {
    const instances::Family family = *instances::parse_family(name);
    const bool tethered = family == instances::Family::tethered;
    for (const ScoreMix mix : {ScoreMix::linear_rising, ScoreMix::triangular_one, ScoreMix::triangular_two,
                               ScoreMix::piecewise, ScoreMix::mixed}) {
      for (std::uint64_t seed = 1; seed <= 4; ++seed) {
        const int agents = tethered ? 3 + static_cast<int>(seed % 2) : 2 + static_cast<int>(seed % 2);
        const int tasks = tethered ? agents : 4 + static_cast<int>(seed % 3);
        const int bundle = tethered ? 0 : 2 + static_cast<int>(seed % 2);
        const FuelModel fuel = seed % 2 == 0 ? FuelModel::path : FuelModel::constant;
        SCOPED_TRACE(name + " " + to_string(mix));
        check_instance(with_scores(family_problem(family, agents, tasks, seed, fuel, bundle), mix, seed));
      }
    }
  }
}

TEST(ScoreKinds, LongBundlesUseEveryOrder) {
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const Problem p = with_scores(tiny_problem(seed * 101, {.max_agents = 2, .max_tasks = 6, .max_bundle = 6,
                                                            .fuel = seed % 2 ? FuelModel::path : FuelModel::constant}),
                                  seed % 3 == 0 ? ScoreMix::mixed : ScoreMix::triangular_two, seed);
    check_instance(p, false);
  }
}

/// A two-agent instance: agent 0 ("quad") may do tasks 0-2, agent 1 ("car") tasks 3-5.
Problem split_problem(const ScoreFunction& quad_score, const ScoreFunction& car_score, double discount) {
  Problem::Data d{.name = "split", .max_bundle = 3};
  d.agents.push_back(Agent{.id = 0, .type = "quad", .start = {0, 0, 0}, .velocity = 2});
  d.agents.push_back(Agent{.id = 1, .type = "car", .start = {50, 50, 0}, .velocity = 2});
  for (int j = 0; j < 6; ++j) {
    Task t{.id = j, .type = j < 3 ? "track" : "rescue", .value = 20.0 + 5 * j, .start = 5.0 * j,
           .end = 5.0 * j + 80, .duration = 3, .pos = {10.0 * j, 40.0 - 6 * j, 0}, .discount = discount};
    t.score = j < 3 ? quad_score : car_score;
    d.tasks.push_back(t);
  }
  d.compatibility = std::map<std::string, std::vector<std::string>>{{"quad", {"track"}}, {"car", {"rescue"}}};
  return Problem(std::move(d));
}

ScoreFunction rising() {
  ScoreFunction f;
  f.kind = ScoreFunction::Kind::linear;
  f.slope = -0.4;
  return f;
}

ScoreFunction gaussian() {
  ScoreFunction f;
  f.kind = ScoreFunction::Kind::revisit;
  f.shape = ScoreFunction::Shape::gaussian;
  f.peaks = {{.time = 30, .width = 10}, {.time = 60, .width = 5, .weight = 0.5}};
  return f;
}

TEST(ScoreKindsRefusal, GaussianRevisitIsRefusedWithTheTaskAndTheAcceptedKinds) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const Problem p = with_scores(tiny_problem(seed, {.max_agents = 2, .max_tasks = 5, .max_bundle = 2}),
                                  ScoreMix::gaussian, seed);
    if (p.num_tasks() == 0 || p.rewards_non_increasing()) continue;
    for (const auto& run : {+[](const Problem& q) { return exact::solve(q); },
                            +[](const Problem& q) { return exact::lp_bound(q); }}) {
      try {
        run(p);
        ADD_FAILURE() << p.name() << ": not refused";
      } catch (const UnsupportedError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("gaussian"), std::string::npos) << what;
        EXPECT_NE(what.find("task "), std::string::npos) << what;
        EXPECT_NE(what.find("piecewise-linear"), std::string::npos) << what;
        EXPECT_NE(what.find("never increase"), std::string::npos) << what;
      }
    }
  }
}

TEST(ScoreKindsRefusal, DiscountedExponentialMixedWithRisingRewardsOnOneAgent) {
  // Agent 0 may do discounted exponential tasks (quad_score default) and,
  // with a common type, rising ones: refused, naming both tasks.
  Problem::Data d = split_problem(ScoreFunction{}, rising(), 0.02).data();
  d.compatibility = std::nullopt;  // everyone does everything
  const Problem p(std::move(d));
  try {
    exact::solve(p);
    ADD_FAILURE() << "not refused";
  } catch (const UnsupportedError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("task 0's exponential"), std::string::npos) << what;
    EXPECT_NE(what.find("task 3's linear"), std::string::npos) << what;
  }
  EXPECT_THROW(exact::lp_bound(p), UnsupportedError);
}

TEST(ScoreKinds, AgentsWithSeparateScoreRegimesAreAccepted) {
  // Agent 0 only does discounted exponential tasks (earliest times exact),
  // agent 1 only rising ones (re-timed): accepted and optimal.
  for (const double discount : {0.0, 0.03}) {
    for (const FuelModel fuel : {FuelModel::constant, FuelModel::path}) {
      Problem::Data d = split_problem(ScoreFunction{}, rising(), discount).data();
      d.fuel_model = fuel;
      d.agents[0].fuel = d.agents[1].fuel = 0.1;
      d.agents[1].return_by = 200.0;
      const Problem p(std::move(d));
      EXPECT_TRUE(check_instance(p));
    }
  }
}

TEST(ScoreKindsAssignment, FlowEqualsCbcEqualsBruteForce) {
  for (const ScoreMix mix : {ScoreMix::linear_rising, ScoreMix::triangular_two, ScoreMix::piecewise, ScoreMix::mixed,
                             ScoreMix::non_increasing}) {
    for (std::uint64_t seed = 1; seed <= 25; ++seed) {
      const Problem p = with_scores(
          tiny_problem(seed * 37 + 2, {.max_agents = 4, .max_tasks = 6, .max_bundle = 1,
                                       .fuel = seed % 2 == 0 ? FuelModel::path : FuelModel::constant}),
          mix, seed);
      SCOPED_TRACE(p.name() + " " + to_string(mix));
      const double optimum = brute_force(p).objective;
      const Solution flow = exact::assignment_flow(p);
      const Solution cbc = exact::assignment_cbc(p);
      EXPECT_EQ(flow.status, Status::optimal);
      EXPECT_NEAR(flow.objective, optimum, tol(optimum));
      EXPECT_NEAR(cbc.objective, optimum, tol(optimum));
      EXPECT_EQ(infeasibility(p, flow), "");
      EXPECT_EQ(infeasibility(p, cbc), "");
      EXPECT_NEAR(exact::solve(p).objective, optimum, tol(optimum));
    }
  }
}

TEST(ScoreKindsAssignment, OnePeakGaussianAcceptedTwoPeaksRefused) {
  Problem::Data d = split_problem(gaussian(), gaussian(), 0.0).data();
  d.max_bundle = 1;
  const Problem two(d);
  EXPECT_THROW(exact::assignment(two), UnsupportedError);
  EXPECT_THROW(exact::solve(two), UnsupportedError);
  for (Task& t : d.tasks) t.score.peaks.resize(1);
  const Problem one(std::move(d));
  const Solution flow = exact::assignment_flow(one);
  const Solution cbc = exact::assignment_cbc(one);
  EXPECT_EQ(flow.status, Status::optimal);
  EXPECT_NEAR(flow.objective, cbc.objective, tol(cbc.objective));
  EXPECT_EQ(infeasibility(one, flow), "");
  // Each chosen task at its peak when the window allows it: no single-task
  // time on a fine grid scores more.
  for (AgentIndex i = 0; i < one.num_agents(); ++i) {
    const AgentPlan& plan = flow.plans[static_cast<std::size_t>(i)];
    if (plan.path.empty()) continue;
    const TaskIndex path[] = {plan.path[0]};
    const auto chain = timing::make_chain(one, i, path);
    ASSERT_TRUE(chain.has_value());
    const double best = reward_at(one.task(path[0]), plan.times[0]);
    for (int k = 0; k <= 1000; ++k) {
      const double t = chain->lower[0] + (chain->upper[0] - chain->lower[0]) * k / 1000.0;
      EXPECT_LE(reward_at(one.task(path[0]), t), best + 1e-9);
    }
  }
}

// timing::retime_path (dp) and the oracle's own re-timing (oracle_timing.cpp:
// a dynamic programme over vertex candidates) against a third, plain one:
// for piecewise-linear rewards some optimal schedule is a vertex, where
// every start time equals an "anchor" (a breakpoint, a window end, the first
// arrival or the latest return) of some position shifted by the minimal
// separations in between. Enumerating those candidates finds the optimum.
TEST(ScoreKindsRetiming, DynamicProgrammeEqualsVertexEnumeration) {
  int compared = 0;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    const Problem p = with_scores(tiny_problem(seed * 71 + 9, {.max_agents = 1, .max_tasks = 3, .max_bundle = 3}),
                                  seed % 2 ? ScoreMix::mixed : ScoreMix::triangular_two, seed);
    std::vector<TaskIndex> order;
    for (TaskIndex j = 0; j < p.num_tasks(); ++j) order.push_back(j);
    do {
      const auto chain = timing::make_chain(p, 0, order);
      if (!chain) continue;
      const auto dp = timing::retime_path(p, 0, order, timing::RetimeMethod::dp);
      ASSERT_TRUE(dp.has_value());
      const int m = chain->size();
      std::vector<std::vector<double>> anchors(static_cast<std::size_t>(m));
      for (int k = 0; k < m; ++k) {
        const Task& t = p.task(order[static_cast<std::size_t>(k)]);
        anchors[k] = {chain->lower[k], chain->upper[k], t.start, t.end};
        for (const ScorePoint& b : reward_breakpoints(t)) anchors[k].push_back(b.t);
      }
      std::vector<std::vector<double>> cand(static_cast<std::size_t>(m));
      for (int k = 0; k < m; ++k) {
        for (int i = 0; i < m; ++i) {
          double offset = 0.0;  // tau_k - tau_i when every separation between them is tight
          for (int q = std::min(i, k); q < std::max(i, k); ++q) offset += chain->gap[q];
          if (i > k) offset = -offset;
          for (const double a : anchors[i]) cand[k].push_back(a + offset);
        }
      }
      double best = -1.0;
      std::vector<std::size_t> pick(static_cast<std::size_t>(m), 0);
      while (true) {
        bool ok = true;
        double reward = 0.0;
        for (int k = 0; k < m && ok; ++k) {
          const double tau = cand[k][pick[k]];
          ok = tau >= chain->lower[k] - 1e-9 && tau <= chain->upper[k] + 1e-9 &&
               (k == 0 || tau >= cand[k - 1][pick[k - 1]] + chain->gap[k - 1] - 1e-9);
          reward += reward_at(p.task(order[static_cast<std::size_t>(k)]), tau);
        }
        if (ok) best = std::max(best, reward);
        int k = 0;
        while (k < m && ++pick[k] == cand[k].size()) pick[k++] = 0;
        if (k == m) break;
      }
      ASSERT_GE(best, 0.0);
      EXPECT_NEAR(dp->reward, best, 1e-6 * std::max(1.0, best)) << p.name();
      const auto own = oracle::best_times(p, 0, order);
      ASSERT_TRUE(own.has_value());
      EXPECT_NEAR(own->reward, best, 1e-6 * std::max(1.0, best)) << p.name();
      ++compared;
    } while (std::next_permutation(order.begin(), order.end()));
  }
  EXPECT_GT(compared, 50);
}

}  // namespace
}  // namespace teamtask::testing
