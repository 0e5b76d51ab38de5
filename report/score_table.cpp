#include "report/score_table.hpp"

#include <algorithm>
#include <map>

#include "report/format.hpp"

namespace teamtask::report {

std::optional<Table> score_table(const std::vector<ResultRow>& rows) {
  const bool general = std::any_of(rows.begin(), rows.end(), [](const ResultRow& r) { return r.score != "exponential"; });
  if (!general) return std::nullopt;
  std::map<std::string, double> sga;  // instance -> plain SGA objective
  for (const ResultRow& r : rows) {
    if (r.key.method == "sga" && r.key.options.empty() && r.objective && r.verified) sga[r.instance] = *r.objective;
  }
  struct Acc {
    std::size_t n = 0;
    double sum = 0.0, lo = 0.0, hi = 0.0;
  };
  std::map<std::pair<std::string, std::string>, Acc> acc;  // (score, method label)
  for (const ResultRow& r : rows) {
    const auto base = sga.find(r.instance);
    if (base == sga.end() || !(base->second > 0.0) || !r.objective || !r.verified) continue;
    const double ratio = *r.objective / base->second;
    Acc& a = acc[{r.score, r.key.label()}];
    a.lo = a.n == 0 ? ratio : std::min(a.lo, ratio);
    a.hi = a.n == 0 ? ratio : std::max(a.hi, ratio);
    a.sum += ratio;
    ++a.n;
  }
  if (acc.empty()) return std::nullopt;
  Table t{.title = "Score functions: objective relative to SGA",
          .note = "Per task score mode (generate --score) and method: the verified objective divided by "
                  "plain SGA's on the same instance. sga[timing=earliest] uses docs/spec.md §3's t = lo instead of "
                  "eq. 2.2's best time; retime=true re-times the final paths optimally (docs/timing.md).",
          .header = {"Score mode", "Method", "Instances", "Mean ratio", "Min ratio", "Max ratio"},
          .numeric = {false, false, true, true, true, true}};
  for (const auto& [key, a] : acc) {
    t.rows.push_back({key.first, key.second, std::to_string(a.n), format_number(a.sum / static_cast<double>(a.n), 4),
                      format_number(a.lo, 4), format_number(a.hi, 4)});
  }
  return t;
}

}  // namespace teamtask::report
