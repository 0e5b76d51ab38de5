#pragma once
// The moving-target view of a campaign (docs/report.md, "Moving targets"):
// per method, the gaps on instances with moving targets (results.csv
// `moving_tasks` > 0, format teamtask-results/4) next to those on instances
// without.

#include <optional>
#include <string>
#include <vector>

#include "report/results.hpp"
#include "report/summary.hpp"
#include "report/tables.hpp"

namespace teamtask::report {

/// Does some row have moving targets? (The section is shown only then.)
bool has_moving_rows(const std::vector<ResultRow>& rows);

/// The name of the static version of a moving instance: `instance` without
/// its "-mv<F>[-ts<LO>-<HI>]" part (instances/generate.hpp names; the
/// campaign's "-L<l>-<fuel>-<network>" suffix is kept). A name without
/// "-mv" is returned as it is.
std::string static_twin_name(const std::string& instance);

/// Per method of `summary` (in its order): gaps, mean and worst gap on static
/// and on moving instances, over the rows `summary.audit` counts; the pairs
/// of a moving instance and its static twin with their mean gap change; and
/// the moving rows the audit leaves out (failed or unverified jobs). nullopt
/// when no row has moving targets.
std::optional<Table> moving_table(const std::vector<ResultRow>& rows, const ResultsSummary& summary);

}  // namespace teamtask::report
