// The audit of results.csv rows (report/audit.hpp): unverified rows and
// objectives above a proved optimum or bound are findings, and every
// statistic leaves them out.

#include "report/audit.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "report/summary.hpp"

namespace teamtask::report {
namespace {

using ::testing::HasSubstr;

ResultRow row(const std::string& instance, const std::string& method, double objective,
              std::optional<double> gap, bool verified = true) {
  static std::size_t line = 1;
  return ResultRow{.instance = instance,
                   .family = "uniform",
                   .agents = 2,
                   .tasks = 4,
                   .max_bundle = 2,
                   .key = {.method = method},
                   .status = method == "exact" ? "optimal" : "converged",
                   .objective = objective,
                   .reference = 10.0,
                   .reference_kind = ReferenceKind::optimum,
                   .gap = gap,
                   .runtime_s = 0.5,
                   .verified = verified,
                   .line = ++line};
}

const MethodSummary& method(const ResultsSummary& s, const std::string& name) {
  for (const MethodSummary& m : s.methods) {
    if (m.key.method == name) return m;
  }
  throw std::logic_error("no method " + name);
}

TEST(Audit, UnverifiedRowIsLeftOutOfEveryStatistic) {
  const std::vector<ResultRow> rows = {row("a", "exact", 10.0, 0.0), row("a", "sga", 9.0, 0.1),
                                       row("b", "exact", 10.0, 0.0),
                                       row("b", "sga", 5.0, 0.5, /*verified=*/false)};
  const ResultsSummary s = summarise(rows, {});
  const MethodSummary& sga = method(s, "sga");
  EXPECT_EQ(sga.rows, 2u);
  EXPECT_EQ(sga.verified, 1u);
  EXPECT_EQ(sga.left_out, 1u);
  EXPECT_EQ(sga.gaps, 1u);
  EXPECT_DOUBLE_EQ(*sga.mean_gap, 0.1);
  EXPECT_DOUBLE_EQ(*sga.worst_gap, 0.1);
  ASSERT_EQ(s.audit.findings.size(), 1u);
  EXPECT_EQ(s.audit.findings[0].kind, FindingKind::unverified);
  EXPECT_EQ(s.audit.findings[0].instance, "b");
  EXPECT_THAT(s.audit.findings[0].message, HasSubstr("not verified"));
  EXPECT_EQ(counted_rows(rows, s.audit).size(), 3u);
}

TEST(Audit, ObjectiveAboveAProvedOptimumIsAFindingNamingBothNumbers) {
  const std::vector<ResultRow> rows = {row("a", "exact", 1.0, 0.0),
                                       row("a", "sga", 1.000005, -0.000005),
                                       row("b", "exact", 10.0, 0.0), row("b", "sga", 9.0, 0.1)};
  const ResultsSummary s = summarise(rows, {});
  ASSERT_EQ(s.audit.findings.size(), 1u);
  const Finding& f = s.audit.findings[0];
  EXPECT_EQ(f.kind, FindingKind::above_optimum);
  EXPECT_EQ(f.instance, "a");
  EXPECT_EQ(f.method, "sga");
  EXPECT_THAT(f.message, HasSubstr("objective 1.000005 exceeds"));
  EXPECT_THAT(f.message, HasSubstr("optimum 1 proved by exact"));
  EXPECT_TRUE(s.audit.contradicted.contains("a"));
  // Every row of the contradicted instance is left out, the optimal one too.
  EXPECT_EQ(method(s, "exact").left_out, 1u);
  EXPECT_DOUBLE_EQ(*method(s, "sga").mean_gap, 0.1);
  EXPECT_EQ(s.references.front().contradicted, 1u);
  EXPECT_EQ(s.references.front().with_optimum, 1u);
}

TEST(Audit, ObjectiveAboveAProvedBoundIsAFinding) {
  ResultRow bound = row("a", "lp-bound", 8.0, 0.2);
  bound.status = "bound_only";
  bound.bound = 9.5;
  const std::vector<ResultRow> rows = {bound, row("a", "sga", 9.6, 0.04)};
  const Audit audit = audit_results(rows);
  ASSERT_EQ(audit.findings.size(), 1u);
  EXPECT_EQ(audit.findings[0].kind, FindingKind::above_bound);
  EXPECT_THAT(audit.findings[0].message, HasSubstr("objective 9.6 exceeds"));
  EXPECT_THAT(audit.findings[0].message, HasSubstr("bound 9.5 proved by lp-bound"));
}

TEST(Audit, WithinTheToleranceIsNoFinding) {
  // 1e-6 * max(1, |z|): 1000 + 0.0009 is within, 1000 + 0.0011 is not.
  EXPECT_TRUE(audit_results({row("a", "exact", 1000.0, 0.0), row("a", "sga", 1000.0009, 0.0)})
                  .findings.empty());
  EXPECT_EQ(audit_results({row("a", "exact", 1000.0, 0.0), row("a", "sga", 1000.0011, 0.0)})
                .findings.size(),
            1u);
  // Below 1 the tolerance is absolute 1e-6.
  EXPECT_TRUE(audit_results({row("a", "exact", 0.5, 0.0), row("a", "sga", 0.5000009, 0.0)})
                  .findings.empty());
}

TEST(Audit, AnUnverifiedRowProvesNothing) {
  // An unverified "optimal" row is no reference: the heuristic above it is fine.
  const std::vector<ResultRow> rows = {row("a", "exact", 1.0, 0.0, /*verified=*/false),
                                       row("a", "sga", 2.0, std::nullopt)};
  const Audit audit = audit_results(rows);
  ASSERT_EQ(audit.findings.size(), 1u);
  EXPECT_EQ(audit.findings[0].kind, FindingKind::unverified);
}

TEST(Audit, NegativeWorstGapIsShown) {
  // The worst gap of a method whose every gap is negative is the largest of them.
  const std::vector<ResultRow> rows = {row("a", "sga", 9.0, -0.2), row("b", "sga", 9.0, -0.1)};
  const ResultsSummary s = summarise(rows, {});
  EXPECT_DOUBLE_EQ(*method(s, "sga").worst_gap, -0.1);
}

}  // namespace
}  // namespace teamtask::report

namespace teamtask::report {
namespace {

// The display order is the one passed in (the CLI passes the method
// registry's order): listed methods first in that order, others after them
// alphabetically, the plain method before its variants.
TEST(MethodOrder, ComesFromTheCaller) {
  std::vector<ResultRow> rows = {row("a", "zeta", 1.0, 0.1), row("a", "cnp", 9.0, 0.1),
                                 row("a", "sga", 9.0, 0.1), row("a", "alpha", 9.0, 0.1),
                                 row("a", "exact", 10.0, 0.0)};
  rows.push_back(rows[2]);
  rows.back().key.options = "timing=earliest";
  auto names = [](const std::vector<MethodKey>& keys) {
    std::vector<std::string> out;
    for (const MethodKey& k : keys) out.push_back(k.method + (k.options.empty() ? "" : "[" + k.options + "]"));
    return out;
  };
  EXPECT_EQ(names(ordered_methods(rows, {"exact", "sga", "cnp"})),
            (std::vector<std::string>{"exact", "sga", "sga[timing=earliest]", "cnp", "alpha", "zeta"}));
  EXPECT_EQ(names(ordered_methods(rows, {"cnp", "sga", "exact"})),
            (std::vector<std::string>{"cnp", "sga", "sga[timing=earliest]", "exact", "alpha", "zeta"}));
  const ResultsSummary s = summarise(rows, {"sga", "exact"});
  ASSERT_EQ(s.methods.size(), 6u);
  EXPECT_EQ(s.methods[0].key.method, "sga");
  EXPECT_EQ(s.methods[2].key.method, "exact");
}

}  // namespace
}  // namespace teamtask::report
