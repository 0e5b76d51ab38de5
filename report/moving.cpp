#include "report/moving.hpp"

#include <algorithm>
#include <map>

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

std::string static_twin_name(const std::string& instance) {
  const std::size_t mv = instance.rfind("-mv");
  if (mv == std::string::npos) return instance;
  const std::size_t rest = instance.find("-L", mv);
  return instance.substr(0, mv) + (rest == std::string::npos ? std::string() : instance.substr(rest));
}

bool has_moving_rows(const std::vector<ResultRow>& rows) {
  return std::any_of(rows.begin(), rows.end(), [](const ResultRow& r) { return r.moving_tasks > 0; });
}

std::optional<Table> moving_table(const std::vector<ResultRow>& rows, const ResultsSummary& summary) {
  if (!has_moving_rows(rows)) return std::nullopt;
  Table t{.title = "Gap with and without moving targets",
          .note = "Per method: the gaps on instances without moving targets (results.csv "
                  "moving_tasks = 0) and on instances with some (moving_tasks > 0), each as rows "
                  "with a gap (against a proved optimum / a bound), mean and worst. A pair is a "
                  "moving instance and its static twin, the instance of the same name without "
                  "'-mv<F>[-ts<LO>-<HI>]' (the same agents, tasks and windows, generate --moving "
                  "0), both with a gap; the change is the mean over pairs of the moving gap minus "
                  "the static one. 'Moving rows left out' counts the method's rows on moving instances that no statistic uses "
                  "(failed, e.g. a method that refuses moving targets, or unverified).",
          .header = {"Method", "Static gaps (opt / bound)", "Static mean gap", "Static worst gap",
                     "Moving gaps (opt / bound)", "Moving mean gap", "Moving worst gap",
                     "Pairs with a static twin", "Mean gap change on pairs", "Moving rows left out"},
          .numeric = {false, true, true, true, true, true, true, true, true, true}};
  for (const MethodSummary& m : summary.methods) {
    Side still, moving;
    std::size_t left_out = 0;
    std::map<std::string, double> static_gaps;  // instance -> gap, static counted rows
    std::vector<std::pair<std::string, double>> moving_gaps;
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
      if (r.moving_tasks > 0) {
        moving_gaps.emplace_back(static_twin_name(r.instance), *r.gap);
      } else {
        static_gaps[r.instance] = *r.gap;
      }
    }
    std::vector<double> changes;  // moving gap - its static twin's gap
    for (const auto& [twin, gap] : moving_gaps) {
      const auto it = static_gaps.find(twin);
      if (it != static_gaps.end()) changes.push_back(gap - it->second);
    }
    t.rows.push_back({m.key.label(), gap_count(still), format_gap(mean(still.gaps)),
                      format_gap(worst(still.gaps)), gap_count(moving), format_gap(mean(moving.gaps)),
                      format_gap(worst(moving.gaps)), std::to_string(changes.size()),
                      format_gap(mean(changes)), std::to_string(left_out)});
  }
  return t;
}

}  // namespace teamtask::report
