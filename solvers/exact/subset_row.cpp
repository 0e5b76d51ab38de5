// Separation of subset-row cuts by enumeration of task triples
// (subset_row.hpp; Jepsen et al. 2008 separate the 3-row cuts the same way).

#include "solvers/exact/subset_row.hpp"

#include <algorithm>
#include <set>

namespace teamtask::exact {
namespace {

/// Values within this of 0 or 1 are taken as integral.
constexpr double kFractional = 1e-6;

}  // namespace

int cut_coefficient(const SubsetRowCut& cut, const std::vector<TaskIndex>& order) {
  int hits = 0;
  for (const TaskIndex j : order) {
    hits += (j == cut.tasks[0] || j == cut.tasks[1] || j == cut.tasks[2]) ? 1 : 0;
  }
  return hits / 2;
}

double cut_penalty(const CutDuals& duals, const std::vector<TaskIndex>& order) {
  double penalty = 0.0;
  for (std::size_t c = 0; c < duals.cuts.size(); ++c) {
    if (duals.sigma[c] > 0.0) penalty += duals.sigma[c] * cut_coefficient(duals.cuts[c], order);
  }
  return penalty;
}

std::vector<SubsetRowCut> separate_subset_rows(int num_tasks, const std::vector<Column>& columns,
                                               const std::vector<double>& values,
                                               const std::vector<SubsetRowCut>& known,
                                               const SeparationOptions& options) {
  // Columns in the LP support, and the tasks of its fractional columns: a
  // violated cut needs one (columns at 1 holding two tasks of S each would
  // share a task). Coverage alone does not tell: x = 1/2 on {a,b}, {a,c},
  // {b,c} covers each task once and violates the cut on {a,b,c} by 1/2.
  std::vector<char> in_fractional(static_cast<std::size_t>(num_tasks), 0);
  std::vector<std::size_t> support;
  for (std::size_t k = 0; k < columns.size() && k < values.size(); ++k) {
    if (values[k] <= kFractional) continue;
    support.push_back(k);
    if (values[k] >= 1.0 - kFractional) continue;
    for (const TaskIndex j : columns[k].order) in_fractional[static_cast<std::size_t>(j)] = 1;
  }
  std::vector<TaskIndex> fractional;
  for (TaskIndex j = 0; j < num_tasks; ++j) {
    if (in_fractional[static_cast<std::size_t>(j)] != 0) fractional.push_back(j);
  }
  // Per fractional task (by rank), the support columns that hold it.
  const auto nf = fractional.size();
  std::vector<int> rank(static_cast<std::size_t>(num_tasks), -1);
  for (std::size_t r = 0; r < nf; ++r) rank[static_cast<std::size_t>(fractional[r])] = static_cast<int>(r);
  // pair[a][b] (a < b): sum of x over support columns holding both.
  std::vector<double> pair(nf * nf, 0.0);
  std::vector<std::vector<std::size_t>> holding(nf);
  std::vector<int> ranks;
  for (const std::size_t k : support) {
    ranks.clear();
    for (const TaskIndex j : columns[k].order) {
      if (rank[static_cast<std::size_t>(j)] >= 0) ranks.push_back(rank[static_cast<std::size_t>(j)]);
    }
    std::sort(ranks.begin(), ranks.end());
    for (std::size_t p = 0; p < ranks.size(); ++p) {
      holding[static_cast<std::size_t>(ranks[p])].push_back(k);
      for (std::size_t q = p + 1; q < ranks.size(); ++q) {
        pair[static_cast<std::size_t>(ranks[p]) * nf + static_cast<std::size_t>(ranks[q])] += values[k];
      }
    }
  }
  // lhs(a, b, c) = pair(a,b) + pair(a,c) + pair(b,c) - 2 * triple(a,b,c):
  // a column holding all three counts once, not three times.
  std::set<std::array<TaskIndex, 3>> seen;
  for (const SubsetRowCut& cut : known) seen.insert(cut.tasks);
  std::vector<std::pair<double, std::array<TaskIndex, 3>>> found;
  std::vector<char> in_a(columns.size(), 0);
  for (std::size_t a = 0; a < nf; ++a) {
    for (const std::size_t k : holding[a]) in_a[k] = 1;
    for (std::size_t b = a + 1; b < nf; ++b) {
      const double ab = pair[a * nf + b];
      for (std::size_t c = b + 1; c < nf; ++c) {
        const double sum = ab + pair[a * nf + c] + pair[b * nf + c];
        if (sum <= 1.0 + options.min_violation) continue;  // triples only lower it
        double triple = 0.0;
        for (const std::size_t k : holding[c]) {
          if (in_a[k] == 0) continue;
          const std::vector<TaskIndex>& o = columns[k].order;
          if (std::find(o.begin(), o.end(), fractional[b]) != o.end()) triple += values[k];
        }
        const double lhs = sum - 2.0 * triple;
        if (lhs <= 1.0 + options.min_violation) continue;
        const std::array<TaskIndex, 3> s{fractional[a], fractional[b], fractional[c]};
        if (seen.count(s) == 0) found.emplace_back(lhs - 1.0, s);
      }
    }
    for (const std::size_t k : holding[a]) in_a[k] = 0;
  }
  std::sort(found.begin(), found.end(), [](const auto& x, const auto& y) {
    return x.first > y.first || (x.first == y.first && x.second < y.second);
  });
  if (static_cast<int>(found.size()) > options.max_cuts) found.resize(static_cast<std::size_t>(options.max_cuts));
  std::vector<SubsetRowCut> out;
  out.reserve(found.size());
  for (const auto& [violation, s] : found) out.push_back(SubsetRowCut{s});
  return out;
}

}  // namespace teamtask::exact
