#pragma once
// The check every ACBBA run test ends with (docs/acbba.md "Quiescence"):
// converged, every agent agreeing, no conflict left to resolve, and the
// plans accepted by the independent checker.

#include <string>

#include <gtest/gtest.h>

#include "model/problem.hpp"
#include "model/solution.hpp"
#include "verify/check.hpp"

namespace teamtask::acbba::testing {

/// Converged, conflict-free, verified, no conflict resolution needed.
inline void expect_valid(const Problem& p, const Solution& s, const std::string& what) {
  EXPECT_EQ(s.status, Status::converged) << what;
  EXPECT_EQ(s.stats.extra.at("disagreements"), 0.0) << what;
  EXPECT_EQ(s.stats.extra.at("conflicts_dropped"), 0.0) << what;
  const auto report = verify::check(p, to_record(p, s));
  EXPECT_TRUE(report.ok()) << what << ": " << (report.ok() ? "" : report.violation->message);
}

}  // namespace teamtask::acbba::testing
