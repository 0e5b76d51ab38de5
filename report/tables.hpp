#pragma once
// The report's tables as plain text cells, rendered identically by the
// Markdown and HTML writers.

#include <optional>
#include <string>
#include <vector>

#include "report/scaling.hpp"
#include "report/summary.hpp"

namespace teamtask::report {

struct Table {
  std::string title;                           ///< heading above the table
  std::string note;                            ///< sentence below the heading (may be empty)
  std::vector<std::string> header;             ///< column names
  std::vector<std::vector<std::string>> rows;  ///< cells, one per column
  std::vector<bool> numeric;                   ///< per column: right-aligned
};

/// Per method: rows, mean and worst gap, gaps vs optimum/bound, median
/// runtime, runtime exponent, verified count, statuses.
Table method_table(const ResultsSummary& summary);
/// Per method: mean gap against proved optima and against bounds, separately.
Table reference_gap_table(const ResultsSummary& summary);
/// Mean gap per family (rows) and method (columns).
Table family_table(const ResultsSummary& summary);
/// Per family: instances with a proved optimum, with a bound only, with none.
Table reference_table(const ResultsSummary& summary);
/// The audit's findings (rows left out of the statistics); nullopt when none.
std::optional<Table> findings_table(const ResultsSummary& summary);
/// Per CBBA variant: rows above min(N_t, L_t N_a) D and the largest ratio.
Table rounds_table(const ResultsSummary& summary);
/// Per method and thread count: exponents, memory, speed-up.
Table scaling_table(const std::vector<ScalingSummary>& summary);

}  // namespace teamtask::report
