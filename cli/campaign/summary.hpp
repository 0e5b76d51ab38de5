#pragma once
// The table a campaign prints at the end: per method (with options), the
// number of rows, mean and worst gap, median runtime and verified count,
// computed from the results.csv text so the two always agree.

#include <string>

namespace teamtask::cli::campaign {

std::string summary_table(const std::string& results_csv);

}  // namespace teamtask::cli::campaign
