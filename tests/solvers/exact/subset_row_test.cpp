// Subset-row cuts (solvers/exact/subset_row.hpp, docs/exact.md "Subset-row
// cuts"): exact with cuts equals exact without, the brute force and (for
// time-independent rewards) the compact MILP on random tiny instances of
// every family and score kind, by the pool, the labeling and
// branch-and-price; the root bound with cuts lies between the optimum and
// the bound without; a hand-built instance whose LP is the classic 1/2
// triangle gets its cut and the optimum as its root bound; the pricing with
// cut duals equals the best over the full enumeration, and the parity
// state pays and dominates as the rule says.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "brute_force.hpp"
#include "compact_milp.hpp"
#include "solvers/exact/exact.hpp"
#include "solvers/exact/labeling.hpp"
#include "solvers/exact/labeling_cuts.hpp"
#include "solvers/exact/subset_row.hpp"
#include "tiny.hpp"

namespace teamtask::testing {
namespace {

double tol(double z) { return 1e-6 * std::max(1.0, std::abs(z)); }

double extra(const Solution& s, const std::string& key) {
  const auto it = s.stats.extra.find(key);
  return it == s.stats.extra.end() ? 0.0 : it->second;
}

/// The ways exact reaches its proof: the full pool, the labeling pricing with
/// the gap enumeration, branch-and-price.
std::vector<std::pair<std::string, exact::Options>> paths() {
  return {{"pool", {.time_limit_s = 30.0}},
          {"labeling", {.time_limit_s = 30.0, .enumeration_budget = 0}},
          {"branch-and-price", {.time_limit_s = 30.0, .enumeration_budget = 0, .branching = true}}};
}

/// exact with and without cuts, by every path, proves `optimum`; the root
/// bound with cuts is at most the one without and at least the optimum.
/// Returns the cuts added over the paths.
/// `tree`: also by branch-and-price, which may leave a node open when an
/// agent re-times (rising rewards: docs/exact.md "Branch-and-price").
int expect_same_optimum(const Problem& p, double optimum, bool tree = true) {
  int cuts = 0;
  for (auto [name, options] : paths()) {
    if (!tree && options.branching) continue;
    SCOPED_TRACE(name);
    options.cuts = exact::Cuts::none;
    const Solution plain = exact::solve(p, options);
    options.cuts = exact::Cuts::subset_row;
    const Solution cut = exact::solve(p, options);
    EXPECT_EQ(plain.status, Status::optimal);
    EXPECT_EQ(cut.status, Status::optimal);
    EXPECT_NEAR(plain.objective, optimum, tol(optimum));
    EXPECT_NEAR(cut.objective, optimum, tol(optimum));
    EXPECT_EQ(violation(p, cut), "");
    EXPECT_EQ(plain.options.count("cuts"), 0U);
    EXPECT_EQ(cut.options.at("cuts"), "subset-row");
    const double with = extra(cut, "lp_bound"), without = extra(plain, "lp_bound");
    EXPECT_LE(with, without + tol(without));
    EXPECT_GE(with, optimum - tol(optimum));
    // Both roots converge to the plain LP before the first cuts.
    EXPECT_NEAR(extra(cut, "lp_bound_before_cuts"), without, tol(without));
    if (extra(cut, "cuts_added") > 0) {
      EXPECT_GE(extra(cut, "cut_rounds"), 1.0);
      ++cuts;
    }
  }
  return cuts;
}

TEST(SubsetRow, TeamsEqualWithoutCutsBruteForceAndCompactMilp) {
  int cut_runs = 0;
  for (int m = 2; m <= 4; ++m) {
    for (std::uint64_t seed = 1; seed <= 8; ++seed) {
      const Problem p(identical_team(seed * 7919 + static_cast<std::uint64_t>(m), m, 7,
                                     seed % 2 ? FuelModel::path : FuelModel::constant));
      SCOPED_TRACE(p.name());
      const double optimum = brute_force(p).objective;
      EXPECT_NEAR(compact_milp(p).objective, optimum, tol(optimum));
      cut_runs += expect_same_optimum(p, optimum);
    }
  }
  EXPECT_GT(cut_runs, 0);  // the cuts were exercised
}

TEST(SubsetRow, TinyInstancesEqualWithoutCutsAndBruteForce) {
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    const Problem p = tiny_problem(seed * 104729 + 11, {.max_agents = 3, .max_tasks = 8,
                                                        .fuel = seed % 2 ? FuelModel::path : FuelModel::constant});
    SCOPED_TRACE(p.name());
    // Heterogeneous tiny agents rarely leave a fractional triangle (none of
    // these 60 does): the teams above exercise the cuts.
    expect_same_optimum(p, brute_force(p).objective);
  }
}

TEST(SubsetRow, EveryFamilyAndScoreKindEqualsBruteForce) {
  for (const std::string& name : instances::family_names()) {
    const instances::Family family = *instances::parse_family(name);
    const bool tethered = family == instances::Family::tethered;
    for (const ScoreMix mix : {ScoreMix::linear_rising, ScoreMix::linear_falling, ScoreMix::triangular_one,
                               ScoreMix::triangular_two, ScoreMix::piecewise, ScoreMix::mixed,
                               ScoreMix::non_increasing}) {
      for (std::uint64_t seed = 1; seed <= 2; ++seed) {
        const int agents = tethered ? 3 : 2 + static_cast<int>(seed % 2);
        const int tasks = tethered ? agents : 5 + static_cast<int>(seed % 2);
        const int bundle = tethered ? 0 : 2 + static_cast<int>(seed % 2);
        const FuelModel fuel = seed % 2 == 0 ? FuelModel::path : FuelModel::constant;
        SCOPED_TRACE(name + " " + to_string(mix) + " seed " + std::to_string(seed));
        const Problem p = with_scores(family_problem(family, agents, tasks, seed, fuel, bundle), mix, seed);
        const bool falling = mix == ScoreMix::linear_falling || mix == ScoreMix::non_increasing;
        expect_same_optimum(p, brute_force(p).objective, falling);
      }
    }
  }
}

/// Three tasks next to each other far from the depot, L_t = 2, path fuel:
/// a task alone scores below 0, each pair about 19, the LP takes the three
/// pairs at 1/2 (bound about 28.5) while any solution holds one pair. The subset-row
/// cut on the triple (sum of the pairs <= 1) closes the gap.
Problem triangle(int agents) {
  Problem::Data d;
  d.name = "sr-triangle";
  d.max_bundle = 2;
  d.fuel_model = FuelModel::path;
  for (int k = 0; k < agents; ++k) {
    Agent a;
    a.id = k;
    a.fuel = 1.0;
    a.return_by = 10'000.0;
    d.agents.push_back(a);
  }
  const Point where[3] = {{100.0, 0.0, 0.0}, {100.0, 1.0, 0.0}, {101.0, 0.0, 0.0}};
  for (int j = 0; j < 3; ++j) {
    Task t;
    t.id = j;
    t.value = 110.0;
    t.start = 0.0;
    t.end = 10'000.0;
    t.pos = where[j];
    d.tasks.push_back(t);
  }
  return Problem(std::move(d));
}

TEST(SubsetRow, TriangleCutRaisesTheBoundToTheOptimum) {
  for (const int agents : {2, 3}) {
    const Problem p = triangle(agents);
    SCOPED_TRACE(agents);
    const double optimum = brute_force(p).objective;
    ASSERT_GT(optimum, 15.0);
    for (auto [name, options] : paths()) {
      SCOPED_TRACE(name);
      options.cuts = exact::Cuts::subset_row;
      const Solution s = exact::solve(p, options);
      ASSERT_EQ(s.status, Status::optimal);
      EXPECT_NEAR(s.objective, optimum, tol(optimum));
      EXPECT_GE(extra(s, "cuts_added"), 1.0);
      // Before the cut: the three pairs at 1/2 (about 1.5 times a pair's
      // score; the pairs' scores differ by their legs).
      EXPECT_GT(extra(s, "lp_bound_before_cuts"), 1.4 * optimum);
      EXPECT_NEAR(extra(s, "lp_bound"), optimum, tol(optimum));
      options.cuts = exact::Cuts::none;
      const Solution plain = exact::solve(p, options);
      EXPECT_NEAR(extra(plain, "lp_bound"), extra(s, "lp_bound_before_cuts"), tol(optimum));
    }
  }
}

TEST(SubsetRow, SeparationFindsTheHalfTriangle) {
  std::vector<exact::Column> columns(4);
  columns[0].order = {0, 1};
  columns[1].order = {0, 2};
  columns[2].order = {1, 2};
  columns[3].order = {3};
  const std::vector<double> half{0.5, 0.5, 0.5, 1.0};
  const auto found = exact::separate_subset_rows(4, columns, half, {}, {});
  ASSERT_EQ(found.size(), 1U);
  EXPECT_EQ(found[0].tasks, (std::array<TaskIndex, 3>{0, 1, 2}));
  // Known cuts are not found again; below the violation threshold none is.
  EXPECT_TRUE(exact::separate_subset_rows(4, columns, half, found, {}).empty());
  const std::vector<double> low{0.35, 0.35, 0.35, 1.0};  // lhs 1.05: not above 1 + 0.05
  EXPECT_TRUE(exact::separate_subset_rows(4, columns, low, {}, {}).empty());
  // A column holding all three tasks counts once: {0,1,2} at 1/2 with {0,1} at 1/2 gives lhs 1.
  std::vector<exact::Column> two(2);
  two[0].order = {0, 1, 2};
  two[1].order = {1, 0};
  EXPECT_TRUE(exact::separate_subset_rows(3, two, {0.5, 0.5}, {}, {}).empty());
  EXPECT_EQ(exact::cut_coefficient(found[0], {2, 5, 0}), 1);
  EXPECT_EQ(exact::cut_coefficient(found[0], {0, 1, 2}), 1);
  EXPECT_EQ(exact::cut_coefficient(found[0], {1, 4}), 0);
}

/// The parity state: a second visit to S pays sigma, a third does not, and
/// the dominance correction counts the cuts where one label is odd and the
/// other even.
TEST(SubsetRow, LabelParityPaysAndCorrectsDominance) {
  Problem::Data d;
  d.name = "sr-parity";
  d.agents.push_back(Agent{});
  for (int j = 0; j < 6; ++j) {
    Task t;
    t.id = j;
    t.value = 1.0;
    t.end = 100.0;
    d.tasks.push_back(t);
  }
  const Problem p(std::move(d));
  const exact::AgentGraph g = exact::build_agent_graph(p, 0);
  exact::CutDuals duals;
  duals.cuts = {{{0, 1, 2}}, {{1, 3, 4}}, {{2, 4, 5}}};
  duals.sigma = {5.0, 0.0, 7.0};  // the second cut is inactive (sigma 0)
  exact::detail::CutParity parity(g, &duals);
  ASSERT_TRUE(parity.active());
  // Label 0: path (0): cut 0 odd. Label 1: path (0, 1): cut 0 even, paid 5.
  parity.first(0);
  parity.store();
  EXPECT_EQ(parity.extend(0, 1), 5.0);
  parity.store();
  // Label 2: path (0, 1, 2): cut 0 odd again (no pay), cut 2 odd.
  EXPECT_EQ(parity.extend(1, 2), 0.0);
  parity.store();
  // Label 3: path (0, 1, 2, 4): cut 2 even, pays 7 (cut 1 has no dual).
  EXPECT_EQ(parity.extend(2, 4), 7.0);
  parity.store();
  // Scratch = label 3's parity (cut 0 odd, cut 2 even). Label 2 (cuts 0
  // and 2 odd) over the scratch: odd on cut 2 only.
  EXPECT_EQ(parity.odd_over_scratch(2), 7.0);
  EXPECT_EQ(parity.scratch_over(2), 0.0);
  // Label 1 (all even) vs the scratch: the scratch is odd on cut 0.
  EXPECT_EQ(parity.odd_over_scratch(1), 0.0);
  EXPECT_EQ(parity.scratch_over(1), 5.0);
  // No duals: inactive, nothing paid.
  exact::detail::CutParity none(g, nullptr);
  EXPECT_FALSE(none.active());
  EXPECT_EQ(none.extend(0, 1), 0.0);
}

/// price() and price_elementary() with cut duals: the best adjusted path
/// (score - pi - sum sigma_c floor(|P ∩ S_c| / 2)) equals the best over every
/// column of the full enumeration, and the returned adjusted scores are the
/// columns' own. Without the parity correction the dominance would drop the
/// path that pays less on a later visit.
TEST(SubsetRow, PricingWithCutDualsMatchesEnumeration) {
  std::mt19937_64 rng(11);
  int penalised = 0;
  for (std::uint64_t seed = 1; seed <= 120; ++seed) {
    const Problem p = tiny_problem(seed * 31 + 5, {.max_agents = 2, .max_tasks = 8,
                                                   .fuel = seed % 2 ? FuelModel::path : FuelModel::constant});
    SCOPED_TRACE(p.name());
    const int n = p.num_tasks();
    if (n < 3) continue;
    std::vector<double> pi(static_cast<std::size_t>(n));
    for (double& v : pi) v = std::uniform_real_distribution<double>(0, 40)(rng);
    exact::CutDuals duals;
    std::uniform_int_distribution<int> task(0, n - 1);
    for (int c = 0; c < 6; ++c) {
      std::array<TaskIndex, 3> s{task(rng), task(rng), task(rng)};
      std::sort(s.begin(), s.end());
      if (s[0] == s[1] || s[1] == s[2]) continue;
      duals.cuts.push_back({s});
      duals.sigma.push_back(c % 3 == 0 ? 0.0 : std::uniform_real_distribution<double>(0, 60)(rng));
    }
    const exact::Deadline deadline(30.0);
    for (AgentIndex i = 0; i < p.num_agents(); ++i) {
      const exact::AgentGraph g = exact::build_agent_graph(p, i);
      const exact::EnumerationResult all =
          exact::enumerate(g, pi, -std::numeric_limits<double>::infinity(), deadline, 1'000'000);
      ASSERT_TRUE(all.complete);
      double best = 0.0;  // the empty path
      for (const exact::Column& c : all.columns) {
        double a = c.optimistic - exact::cut_penalty(duals, c.order);
        for (const TaskIndex j : c.order) a -= pi[static_cast<std::size_t>(j)];
        if (exact::cut_penalty(duals, c.order) > 0.0) ++penalised;
        best = std::max(best, a);
      }
      for (const exact::PricingResult& r :
           {exact::price(g, pi, 0.0, 3, deadline, 1'000'000, 0, nullptr, &duals),
            exact::price_elementary(g, pi, 0.0, 3, deadline, 1'000'000, 0, &duals)}) {
        ASSERT_TRUE(r.complete);
        const double found = r.columns.empty() ? 0.0 : r.adjusted.front();
        EXPECT_NEAR(found, best, 1e-9 * std::max(1.0, best));
        EXPECT_GE(std::max(0.0, r.upper_bound), best - 1e-9 * std::max(1.0, best));
        for (std::size_t k = 0; k < r.columns.size(); ++k) {
          double a = r.columns[k].optimistic - exact::cut_penalty(duals, r.columns[k].order);
          for (const TaskIndex j : r.columns[k].order) a -= pi[static_cast<std::size_t>(j)];
          EXPECT_NEAR(r.adjusted[k], a, 1e-9 * std::max(1.0, std::abs(a)));
        }
      }
      // Cut short by a beam: the bound stays valid.
      const exact::PricingResult beam = exact::price(g, pi, 0.0, 3, deadline, 1'000'000, 2, nullptr, &duals);
      EXPECT_GE(std::max(0.0, beam.upper_bound), best - 1e-9 * std::max(1.0, best));
    }
  }
  EXPECT_GT(penalised, 0);
}

}  // namespace
}  // namespace teamtask::testing
