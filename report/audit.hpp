#pragma once
// Which rows of results.csv the statistics may use (docs/report.md, "Rows
// left out"): a row counts when it is verified and no verified objective of
// its instance exceeds a proved optimum or a proved bound of that instance.
// Everything else is a finding, listed with its numbers; a campaign that has
// findings exits with status 1 (docs/campaign.md).

#include <set>
#include <string>
#include <vector>

#include "report/results.hpp"

namespace teamtask::report {

/// Relative tolerance of every objective comparison: a value z' exceeds z
/// when z' > z + kObjectiveTolerance * max(1, |z|), the tolerance of
/// docs/verify.md and docs/exact.md.
inline constexpr double kObjectiveTolerance = 1e-6;

enum class FindingKind {
  unverified,     ///< `teamtask verify` rejected the solution
  above_optimum,  ///< a verified objective above another row's proved optimum
  above_bound,    ///< a verified objective above another row's proved bound
};
const char* to_string(FindingKind kind);

/// One offending row, with the numbers that make it one.
struct Finding {
  FindingKind kind = FindingKind::unverified;
  std::size_t line = 0;      ///< the row's line in results.csv
  std::string instance;
  std::string method;        ///< MethodKey::label() of the row
  std::string message;       ///< one sentence naming both numbers and the other row
};

struct Audit {
  std::vector<Finding> findings;           ///< in row order (unverified, then contradictions per row)
  std::set<std::string> contradicted;      ///< instances with an objective above a proved optimum or bound
  /// May the statistics use this row?
  bool counts(const ResultRow& row) const;
};

/// Checks every row. Never throws.
Audit audit_results(const std::vector<ResultRow>& rows);

/// The rows the statistics use (those for which Audit::counts holds), in order.
std::vector<ResultRow> counted_rows(const std::vector<ResultRow>& rows, const Audit& audit);

}  // namespace teamtask::report
