// exact == compact MILP == brute force on seeded micro-instances built to sit
// on the tolerance edges (micro.hpp): three formulations sharing no solver
// code must agree on the optimum within 1e-6 * max(1, |z|) (docs/exact.md),
// and exact's orders must be feasible at their earliest times; lp-bound's
// bound never below the optimum, its solution never above. Instances with
// time-dependent rewards are checked against the brute force only.
// TEAMTASK_MICRO_COUNT overrides the number of instances (default 3000; the
// sanitizer builds run fewer). The instances where exact was found wrong are
// kept in tests/data/exact_edges.

#include <gtest/gtest.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <string>

#include "brute_force.hpp"
#include "compact_milp.hpp"
#include "io/json_io.hpp"
#include "micro.hpp"
#include "oracle_timing.hpp"
#include "solvers/exact/exact.hpp"
#include "tiny.hpp"

namespace teamtask::testing {
namespace {

constexpr int kDefaultCount = 3000;
constexpr int kPrintedFailures = 25;  // per test; the rest are counted

double tol(double z) { return 1e-6 * std::max(1.0, std::abs(z)); }

std::string num(double v) {
  std::ostringstream out;
  out << std::setprecision(17) << v;
  return out.str();
}

/// TEAMTASK_MICRO_COUNT when set (a positive integer), else the default.
int micro_count() {
  const char* text = std::getenv("TEAMTASK_MICRO_COUNT");
  if (text == nullptr || *text == '\0') return kDefaultCount;
  int value = 0;
  const char* end = text + std::strlen(text);
  const auto [ptr, ec] = std::from_chars(text, end, value);
  if (ec != std::errc() || ptr != end || value < 1) {
    ADD_FAILURE() << "TEAMTASK_MICRO_COUNT: expected a positive integer, got \"" << text << "\"";
    return kDefaultCount;
  }
  return value;
}

/// Collects disagreements: prints the first few with the instance (seed or
/// file) and both numbers, and the first disagreeing instance as JSON.
struct Disagreements {
  int count = 0;
  void add(const std::string& where, const Problem& p, const std::string& what) {
    ++count;
    if (count <= kPrintedFailures) ADD_FAILURE() << where << " (" << p.name() << "): " << what;
    if (count == 1) std::cout << "the first instance that disagrees:\n" << io::problem_to_json(p) << "\n";
  }
  void compare(const std::string& where, const Problem& p, const char* a, double za, const char* b, double zb) {
    if (!(std::abs(za - zb) <= tol(std::max(std::abs(za), std::abs(zb))))) {
      add(where, p, std::string(a) + " " + num(za) + " != " + b + " " + num(zb));
    }
  }
};

/// The oracle's score of a solution's orders (each at its best times);
/// adds a disagreement for an order infeasible at its earliest times.
double rescore(const std::string& where, const Problem& p, const Solution& s, const char* method,
               Disagreements& bad) {
  double total = 0.0;
  for (AgentIndex i = 0; i < static_cast<AgentIndex>(s.plans.size()); ++i) {
    const auto score = oracle::path_score(p, i, s.plans[static_cast<std::size_t>(i)].path);
    if (!score) {
      bad.add(where, p, std::string(method) + "'s order of agent " + std::to_string(p.agent(i).id) +
                            " misses a window or return_by at its earliest times");
    }
    total += score.value_or(0.0);
  }
  return total;
}

struct Checked {
  bool milp = false;  ///< the compact MILP took part
  int cuts = 0;       ///< its routes cut off at the tolerance edge
};

/// Every comparison on one instance: exact (labeling pricing or full
/// enumeration) == brute force (== compact MILP when every reward is its
/// value), exact's bound and orders; lp-bound's bound and solution when asked.
Checked compare_all(const std::string& where, const Problem& p, const BruteForce& brute, bool pricing,
                    bool with_lp_bound, exact::PrimalStart start, Disagreements& bad) {
  const double z = brute.objective;
  exact::Options options{.time_limit_s = 30.0, .start = start};
  if (pricing) options.enumeration_budget = 0;  // labeling pricing, not the full enumeration
  const Solution s = exact::solve(p, options);
  if (s.status != Status::optimal) bad.add(where, p, std::string("exact's status is ") + to_string(s.status));
  bad.compare(where, p, "exact", s.objective, "brute force", z);
  if (const std::string v = violation(p, s); !v.empty()) bad.add(where, p, "exact's solution: " + v);
  // Each order of exact's solution must be feasible at its earliest times
  // (docs/scoring.md), and the orders must score the claimed objective.
  bad.compare(where, p, "exact", s.objective, "the oracle's score of exact's orders",
              rescore(where, p, s, "exact", bad));
  if (!s.bound || *s.bound < z - tol(z)) {
    bad.add(where, p, "exact's bound " + (s.bound ? num(*s.bound) : std::string("(none)")) +
                          " below the brute force " + num(z));
  }
  if (with_lp_bound) {
    const Solution lp = exact::lp_bound(p, options);
    if (!lp.bound || *lp.bound < z - tol(z)) {
      bad.add(where, p, "lp-bound's bound " + (lp.bound ? num(*lp.bound) : std::string("(none)")) +
                            " below the brute force " + num(z));
    }
    if (lp.objective > z + tol(z)) bad.add(where, p, "lp-bound's objective " + num(lp.objective) +
                                                         " above the brute force " + num(z));
    rescore(where, p, lp, "lp-bound", bad);
  }
  Checked out;
  const bool constant_rewards = std::all_of(p.tasks().begin(), p.tasks().end(), [](const Task& t) {
    return t.score.kind == ScoreFunction::Kind::exponential && t.discount == 0.0;
  });
  if (!constant_rewards) return out;
  const CompactMilp milp = compact_milp(p);
  out = {.milp = true, .cuts = milp.cuts};
  bad.compare(where, p, "compact MILP", milp.objective, "brute force", z);
  bad.compare(where, p, "exact", s.objective, "compact MILP", milp.objective);
  return out;
}

/// compare_all, with an exception (e.g. exact's internal error when a proof
/// contradicts a solution) counted as a disagreement of this instance.
Checked cross_check(const std::string& where, const Problem& p, const BruteForce& brute, bool pricing,
                    bool with_lp_bound, exact::PrimalStart start, Disagreements& bad) {
  try {
    return compare_all(where, p, brute, pricing, with_lp_bound, start, bad);
  } catch (const std::exception& e) {
    bad.add(where, p, std::string("threw: ") + e.what() + " (brute force " + num(brute.objective) + ")");
    return {};
  }
}

/// Does an optimal path of the brute force use the tolerance (an earliest
/// time after its window end or a return after return_by, within 1e-6)?
bool uses_tolerance(const Problem& p, const BruteForce& best) {
  for (AgentIndex i = 0; i < p.num_agents(); ++i) {
    const auto& path = best.paths[static_cast<std::size_t>(i)];
    const auto times = oracle::earliest_times(p, i, path);
    if (!times) continue;
    double ready = 0.0;
    for (std::size_t k = 0; k < path.size(); ++k) {
      if ((*times)[k] > p.task(path[k]).end) return true;
      ready = (*times)[k] + p.task(path[k]).duration;
    }
    const Agent& a = p.agent(i);
    if (a.return_by && !path.empty() &&
        ready + p.distance(p.task(path.back()).pos, a.home()) / a.velocity > *a.return_by) {
      return true;
    }
  }
  return false;
}

/// Do the instance's distances break the triangle inequality (some leg longer
/// than a detour through a third point)?
bool breaks_triangle(const Problem& p) {
  std::vector<Point> points;
  for (const Agent& a : p.agents()) {
    points.push_back(a.start);
    points.push_back(a.home());
  }
  for (const Task& t : p.tasks()) points.push_back(t.pos);
  for (const Point& a : points) {
    for (const Point& b : points) {
      for (const Point& c : points) {
        if (p.distance(a, c) > p.distance(a, b) + p.distance(b, c)) return true;
      }
    }
  }
  return false;
}

TEST(MicroCrossCheck, ExactEqualsCompactMilpAndBruteForce) {
  const int count = micro_count();
  Disagreements bad;
  int milp_checked = 0, milp_cuts = 0, at_tolerance = 0, broken_triangle = 0;
  for (std::uint64_t seed = 1; seed <= static_cast<std::uint64_t>(count); ++seed) {
    const bool discounted = seed % 4 == 0;
    const Problem p = micro_problem(seed, {.discounted = discounted});
    const BruteForce brute = brute_force(p);
    at_tolerance += uses_tolerance(p, brute) ? 1 : 0;
    broken_triangle += breaks_triangle(p) ? 1 : 0;
    // Both start incumbents (docs/exact.md "Start solution"): the start
    // prunes, it never changes the optimum or the bound's validity.
    const auto start = seed % 5 < 2 ? exact::PrimalStart::sga : exact::PrimalStart::ils;
    const Checked c =
        cross_check("seed " + std::to_string(seed), p, brute, seed % 2 == 1, seed % 3 == 0, start, bad);
    milp_checked += c.milp ? 1 : 0;
    milp_cuts += c.cuts;
  }
  EXPECT_EQ(bad.count, 0) << "disagreements on " << count << " micro-instances";
  // The families must reach the edges they are built for.
  EXPECT_GT(milp_checked, count / 2);
  EXPECT_LT(milp_checked, count) << "discounted instances (brute force only)";
  EXPECT_GT(at_tolerance, count / 100) << "optima that need the 1e-6 s tolerance";
  EXPECT_GT(broken_triangle, count / 20) << "instances whose distances break the triangle inequality";
  std::cout << count << " micro-instances, " << milp_checked << " with the compact MILP (" << milp_cuts
            << " routes cut off at the 1e-6 s edge), " << at_tolerance
            << " optima within the tolerance, " << broken_triangle << " breaking the triangle inequality\n";
}

/// Micro-instances on which the cross-check found exact wrong, kept as files
/// (tests/data/exact_edges) so that they stay whatever the generator becomes:
/// `cutoff-*` (a better solution within 1e-5), `floor6-*` (distances floored
/// to 6 decimals), `incumbent-*` (an order infeasible at its earliest times),
/// `bound-*` (a Lagrangian bound below the optimum).
TEST(MicroCrossCheck, PinnedEdgeInstances) {
  Disagreements bad;
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(TEAMTASK_TEST_DATA) + "/exact_edges")) {
    const Problem p = io::read_problem(entry.path().string());
    const BruteForce brute = brute_force(p);
    for (const bool pricing : {false, true}) {
      for (const auto start : {exact::PrimalStart::sga, exact::PrimalStart::ils}) {
        cross_check(entry.path().filename().string(), p, brute, pricing, pricing, start, bad);
      }
    }
    ++files;
  }
  EXPECT_GE(files, 13);
  EXPECT_EQ(bad.count, 0);
}

/// One agent on a line, windows of width 0: task A (1.0) alone, or B (0.6)
/// then C (0.400005), 5e-6 better. SGA starts at A's 1.0.
TEST(MicroCrossCheck, RewardSumsThatTieTo1e5) {
  Problem::Data d{.name = "tie-1e-5", .max_bundle = 3};
  d.agents.push_back(Agent{.id = 0, .start = {0, 0, 0}, .velocity = 1});
  d.tasks.push_back(Task{.id = 0, .value = 1.0, .start = 10, .end = 10, .pos = {10, 0, 0}});
  d.tasks.push_back(Task{.id = 1, .value = 0.6, .start = 5, .end = 5, .pos = {-5, 0, 0}});
  d.tasks.push_back(Task{.id = 2, .value = 0.400005, .start = 10, .end = 10, .pos = {-10, 0, 0}});
  const Problem p(std::move(d));
  const double expected = 0.6 + 0.400005;
  EXPECT_NEAR(brute_force(p).objective, expected, 1e-12);
  EXPECT_NEAR(compact_milp(p).objective, expected, 1e-9);
  for (const long long budget : {50'000LL, 0LL}) {
    const Solution s = exact::solve(p, {.enumeration_budget = budget});
    EXPECT_EQ(s.status, Status::optimal);
    EXPECT_NEAR(s.objective, expected, 1e-9) << "budget " << budget;
  }
}

/// The compact MILP against the brute force on the general tiny instances
/// (3 agents, 7 tasks, types, avail, return_to, floored distances), every
/// reward its value.
TEST(CompactMilp, EqualsBruteForceOnTinyInstances) {
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    const Problem base = tiny_problem(seed * 4241 + 5, {.max_agents = 3, .max_tasks = 6,
                                                        .fuel = seed % 2 ? FuelModel::path : FuelModel::constant});
    Problem::Data d = base.data();
    for (Task& t : d.tasks) t.discount = 0.0;
    const Problem p(std::move(d));
    SCOPED_TRACE(p.name());
    const BruteForce brute = brute_force(p);
    const CompactMilp milp = compact_milp(p);
    EXPECT_NEAR(milp.objective, brute.objective, tol(brute.objective));
    EXPECT_GE(milp.bound, milp.objective - tol(milp.objective));
  }
}

/// exact == the compact MILP beyond the brute force's reach: 3 agents x 9
/// tasks of every generated family (rewards their values, L_t 3). 3 x 12 takes CBC minutes per instance on this weak big-M model.
TEST(CompactMilp, EqualsExactAtThreeAgentsNineTasks) {
  using instances::Family;
  int runs = 0;
  for (const Family family : {Family::uniform, Family::clustered, Family::tight_windows,
                              Family::heterogeneous, Family::return_deadline}) {
    {
      // One fuel model per family keeps the test at seconds (path fuel is
      // cross-checked on the tiny instances above).
      const FuelModel fuel = family == Family::clustered || family == Family::return_deadline
                                 ? FuelModel::path
                                 : FuelModel::constant;
      const Problem base = family_problem(family, 3, 9, 1, fuel, 3);
      Problem::Data d = base.data();
      for (Task& t : d.tasks) t.discount = 0.0;
      const Problem p(std::move(d));
      SCOPED_TRACE(p.name());
      const Solution s = exact::solve(p, {.time_limit_s = 60.0});
      ASSERT_EQ(s.status, Status::optimal);
      const CompactMilp milp = compact_milp(p);
      EXPECT_NEAR(s.objective, milp.objective, tol(milp.objective));
      ++runs;
    }
  }
  EXPECT_EQ(runs, 5);
}

TEST(CompactMilp, RefusesTimeDependentRewards) {
  Problem::Data d{.name = "discounted", .max_bundle = 1};
  d.agents.push_back(Agent{.id = 0});
  d.tasks.push_back(Task{.id = 0, .value = 1.0, .end = 10, .discount = 0.1});
  EXPECT_THROW(compact_milp(Problem(std::move(d))), std::invalid_argument);
}

}  // namespace
}  // namespace teamtask::testing
