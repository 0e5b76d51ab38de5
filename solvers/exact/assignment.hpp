#pragma once
// Internal: single-task columns of the L_t = 1 problem (CBAA, tethered UAVs).

#include <vector>

#include "model/problem.hpp"
#include "solvers/exact/column.hpp"

namespace teamtask::exact::detail {

/// For every agent i and compatible task j that i can do alone with a
/// positive score: the column {j} at its best time (earliest for a
/// non-increasing reward, else timing::best_time's closed form on the
/// feasible window), exact score.
std::vector<Column> single_task_columns(const Problem& problem);

/// Throws UnsupportedError unless max_bundle == 1, targets are static and every
/// task some agent may perform has a closed-form best time (timing::has_closed_form).
void require_assignment(const Problem& problem, const std::string& method);

}  // namespace teamtask::exact::detail
