#pragma once
// The table a campaign prints at the end: per method (with options), the
// number of rows, mean and worst gap, median runtime, verified count and the
// rows left out, computed by report/ from the results.csv text so that the
// campaign, `teamtask report` and results.csv always agree.

#include <string>
#include <vector>

#include "report/audit.hpp"

namespace teamtask::cli::campaign {

/// The summary table of a results.csv text (`origin` names it in errors).
std::string summary_table(const std::string& results_csv, const std::string& origin);

/// The rows of a results.csv text that are errors (report::audit_results).
std::vector<report::Finding> audit_findings(const std::string& results_csv,
                                            const std::string& origin);

}  // namespace teamtask::cli::campaign
