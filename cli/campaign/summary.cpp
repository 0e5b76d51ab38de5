#include "cli/campaign/summary.hpp"

#include <cstdio>

#include "cli/method_flags.hpp"
#include "report/format.hpp"
#include "report/results.hpp"
#include "report/summary.hpp"
#include "verify/check.hpp"

namespace teamtask::cli::campaign {
namespace {

static_assert(report::kObjectiveTolerance == verify::kObjectiveTolerance,
              "the report's audit and the checker must use one objective tolerance");

/// "12.34%" or "-" (plain ASCII for the terminal).
std::string percent(const std::optional<double>& gap) {
  if (!gap) return "-";
  char text[32];
  std::snprintf(text, sizeof text, "%.2f%%", 100 * *gap);
  return text;
}

}  // namespace

std::string summary_table(const std::string& results_csv, const std::string& origin) {
  const report::ResultsSummary summary =
      report::summarise(report::parse_results(results_csv, origin), method_order());
  std::string out;
  char row[320];
  std::snprintf(row, sizeof row, "%-34s %5s %10s %10s %8s %13s %9s %9s\n", "method", "rows",
                "mean gap", "worst gap", "vs opt", "median time", "verified", "left out");
  out += row;
  for (const report::MethodSummary& m : summary.methods) {
    char vs[32], time[32] = "-", ver[32];
    std::snprintf(vs, sizeof vs, "%zu/%zu", m.gaps_vs_optimum, m.gaps);
    if (m.median_runtime) std::snprintf(time, sizeof time, "%.3g s", *m.median_runtime);
    std::snprintf(ver, sizeof ver, "%zu/%zu", m.verified, m.rows);
    std::snprintf(row, sizeof row, "%-34s %5zu %10s %10s %8s %13s %9s %9zu\n",
                  m.key.label().c_str(), m.rows, percent(m.mean_gap).c_str(),
                  percent(m.worst_gap).c_str(), vs, time, ver, m.left_out);
    out += row;
  }
  return out;
}

std::vector<report::Finding> audit_findings(const std::string& results_csv,
                                            const std::string& origin) {
  return report::audit_results(report::parse_results(results_csv, origin)).findings;
}

}  // namespace teamtask::cli::campaign
