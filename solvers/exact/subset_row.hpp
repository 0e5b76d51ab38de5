#pragma once
// Subset-row inequalities (Jepsen, Petersen, Spoorendonk & Pisinger 2008,
// "Subset-row inequalities applied to the vehicle-routing problem with time
// windows", Operations Research 56(2)) over task triples S:
//   sum_k floor(|P_k ∩ S| / 2) x_k <= 1,
// valid for every conflict-free integer solution (two columns that each
// hold two tasks of S share one). The restricted master carries them as
// rows (MasterLp::add_cuts); their duals sigma_c >= 0 enter the reduced cost
// of a column as - sum_c sigma_c floor(|P ∩ S_c| / 2), which the labeling
// charges on a path's second visit to S_c (docs/exact.md "Subset-row cuts").

#include <array>
#include <vector>

#include "model/problem.hpp"
#include "solvers/exact/column.hpp"

namespace teamtask::exact {

struct SubsetRowCut {
  std::array<TaskIndex, 3> tasks{};  ///< the triple S, sorted
};

/// Cuts with their duals (sigma[c] >= 0 for cuts[c]); what pricing reads.
struct CutDuals {
  std::vector<SubsetRowCut> cuts;
  std::vector<double> sigma;
  bool empty() const { return cuts.empty(); }
};

/// floor(|order ∩ S| / 2): 1 when the task set holds two or three tasks of S.
int cut_coefficient(const SubsetRowCut& cut, const std::vector<TaskIndex>& order);

/// sum_c sigma_c floor(|order ∩ S_c| / 2), the cuts' share of the reduced cost.
double cut_penalty(const CutDuals& duals, const std::vector<TaskIndex>& order);

struct SeparationOptions {
  double min_violation = 0.05;  ///< a cut is added when its left side exceeds 1 by more
  int max_cuts = 50;            ///< most violated first, at most this many
};

/// The most violated subset-row cuts of the LP solution `values` of
/// `columns` over the triples of tasks that fractional columns (0 < x < 1)
/// hold, skipping `known` cuts; most violated first (ties: the
/// lexicographically smaller triple), deterministic.
std::vector<SubsetRowCut> separate_subset_rows(int num_tasks, const std::vector<Column>& columns,
                                               const std::vector<double>& values,
                                               const std::vector<SubsetRowCut>& known,
                                               const SeparationOptions& options);

}  // namespace teamtask::exact
