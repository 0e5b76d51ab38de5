#include "report/moving.hpp"

#include <algorithm>

#include "report/format.hpp"
#include "report/stats.hpp"

namespace teamtask::report {
namespace {

/// The gaps of one method on one kind of instance.
struct Side {
  std::vector<double> gaps;
  std::size_t vs_optimum = 0;
  std::size_t vs_bound = 0;
};

std::string gap_count(const Side& s) {
  return std::to_string(s.gaps.size()) + " (" + std::to_string(s.vs_optimum) + " / " +
         std::to_string(s.vs_bound) + ")";
}

}  // namespace

bool has_moving_rows(const std::vector<ResultRow>& rows) {
  return std::any_of(rows.begin(), rows.end(), [](const ResultRow& r) { return r.moving_tasks > 0; });
}

std::optional<Table> moving_table(const std::vector<ResultRow>& rows, const ResultsSummary& summary) {
  if (!has_moving_rows(rows)) return std::nullopt;
  Table t{.title = "Gap with and without moving targets",
          .note = "Per method: the gaps on instances without moving targets (results.csv "
                  "moving_tasks = 0) and on instances with some (moving_tasks > 0), each as rows "
                  "with a gap (against a proved optimum / a bound), mean and worst. 'Moving rows "
                  "left out' counts the method's rows on moving instances that no statistic uses "
                  "(failed, e.g. a method that refuses moving targets, or unverified).",
          .header = {"Method", "Static gaps (opt / bound)", "Static mean gap", "Static worst gap",
                     "Moving gaps (opt / bound)", "Moving mean gap", "Moving worst gap",
                     "Moving rows left out"},
          .numeric = {false, true, true, true, true, true, true, true}};
  for (const MethodSummary& m : summary.methods) {
    Side still, moving;
    std::size_t left_out = 0;
    for (const ResultRow& r : rows) {
      if (!(r.key == m.key)) continue;
      if (!summary.audit.counts(r)) {
        left_out += r.moving_tasks > 0 ? 1 : 0;
        continue;
      }
      if (!r.gap) continue;
      Side& side = r.moving_tasks > 0 ? moving : still;
      side.gaps.push_back(*r.gap);
      ++(r.reference_kind == ReferenceKind::optimum ? side.vs_optimum : side.vs_bound);
    }
    t.rows.push_back({m.key.label(), gap_count(still), format_gap(mean(still.gaps)),
                      format_gap(worst(still.gaps)), gap_count(moving), format_gap(mean(moving.gaps)),
                      format_gap(worst(moving.gaps)), std::to_string(left_out)});
  }
  return t;
}

}  // namespace teamtask::report
