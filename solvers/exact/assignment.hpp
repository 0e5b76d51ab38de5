#pragma once
// Internal: single-task columns of the L_t = 1 problem (CBAA, tethered UAVs).

#include <vector>

#include "model/problem.hpp"
#include "solvers/exact/column.hpp"

namespace teamtask::exact::detail {

/// For every agent i and compatible task j that i can do alone with a
/// positive score: the column {j} (earliest time, exact score).
std::vector<Column> single_task_columns(const Problem& problem);

/// Throws UnsupportedError unless max_bundle == 1 and targets are static.
void require_assignment(const Problem& problem, const std::string& method);

}  // namespace teamtask::exact::detail
