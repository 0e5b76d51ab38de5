#pragma once
// The score-function view of a campaign: per task score mode and
// method, the objective relative to SGA's on the same instance, e.g. how much
// eq. 2.2's optimal timing gains over docs/spec.md §3's earliest timing
// (sga[timing=earliest]) and over it --retime.

#include <optional>
#include <vector>

#include "report/results.hpp"
#include "report/tables.hpp"

namespace teamtask::report {

/// nullopt when every row has the default exponential score (nothing to show)
/// or no instance has a plain `sga` row to compare with.
std::optional<Table> score_table(const std::vector<ResultRow>& rows);

}  // namespace teamtask::report
