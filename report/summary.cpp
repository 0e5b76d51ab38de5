// Summary tables from results.csv rows.

#include "report/summary.hpp"

#include <algorithm>
#include <array>
#include <map>
#include <set>
#include <string_view>

namespace teamtask::report {
namespace {

std::size_t method_rank(const MethodOrder& order, const std::string& method) {
  return static_cast<std::size_t>(std::find(order.begin(), order.end(), method) - order.begin());
}

MethodSummary summarise_method(const MethodKey& key, const std::vector<const ResultRow*>& rows,
                               const Audit& audit) {
  MethodSummary s{.key = key, .rows = rows.size()};
  std::vector<double> gaps, vs_optimum, vs_bound, runtimes, fit_x, fit_y, per_task;
  std::map<std::string, std::size_t> statuses;
  for (const ResultRow* row : rows) {
    if (row->verified) ++s.verified;
    ++statuses[row->status];
    if (!audit.counts(*row)) {
      ++s.left_out;
      continue;
    }
    if (row->gap) {
      gaps.push_back(*row->gap);
      (row->reference_kind == ReferenceKind::optimum ? vs_optimum : vs_bound).push_back(*row->gap);
    }
    if (row->runtime_s) {
      runtimes.push_back(*row->runtime_s);
      if (*row->runtime_s > 0.0 && row->tasks > 0) {
        fit_x.push_back(static_cast<double>(row->tasks));
        fit_y.push_back(*row->runtime_s);
      }
    }
    if (row->messages && row->tasks > 0) {
      per_task.push_back(*row->messages / static_cast<double>(row->tasks));
    }
  }
  s.gaps = gaps.size();
  s.gaps_vs_optimum = vs_optimum.size();
  s.gaps_vs_bound = vs_bound.size();
  s.mean_gap = mean(gaps);
  s.worst_gap = worst(gaps);
  s.mean_gap_vs_optimum = mean(vs_optimum);
  s.mean_gap_vs_bound = mean(vs_bound);
  s.median_runtime = median(runtimes);
  s.runtime_fit = fit_power_law(fit_x, fit_y);
  s.mean_messages_per_task = mean(per_task);
  for (const std::string_view status : kStatuses) {
    const auto it = statuses.find(std::string(status));
    if (it != statuses.end()) s.statuses.emplace_back(it->first, it->second);
  }
  return s;
}

}  // namespace

std::vector<MethodKey> ordered_methods(const std::vector<ResultRow>& rows, const MethodOrder& order) {
  std::set<MethodKey> keys;
  for (const ResultRow& row : rows) keys.insert(row.key);
  std::vector<MethodKey> ordered(keys.begin(), keys.end());
  std::stable_sort(ordered.begin(), ordered.end(), [&](const MethodKey& l, const MethodKey& r) {
    return method_rank(order, l.method) < method_rank(order, r.method);
  });
  return ordered;
}

std::optional<double> cbba_round_bound(const ResultRow& row) {
  if (!row.diameter) return std::nullopt;
  const long long n_min = std::min(row.tasks, row.max_bundle * row.agents);
  return static_cast<double>(n_min) * *row.diameter;
}

ResultsSummary summarise(const std::vector<ResultRow>& rows, const MethodOrder& order) {
  ResultsSummary out{.rows = rows.size(), .audit = audit_results(rows)};
  const Audit& audit = out.audit;
  const std::vector<MethodKey> keys = ordered_methods(rows, order);
  std::map<MethodKey, std::vector<const ResultRow*>> by_method;
  std::map<std::string, std::map<MethodKey, std::vector<double>>> by_family;
  std::map<std::string, std::map<std::string, ReferenceKind>> instance_refs;  // family -> instance
  for (const ResultRow& row : rows) {
    by_method[row.key].push_back(&row);
    auto& cell = by_family[row.family][row.key];
    const auto it = instance_refs[row.family].try_emplace(row.instance, ReferenceKind::none).first;
    if (!audit.counts(row)) continue;
    if (row.gap) cell.push_back(*row.gap);
    // The strongest reference any counted row gives: optimum, then bound, then none.
    if (static_cast<int>(row.reference_kind) < static_cast<int>(it->second)) {
      it->second = row.reference_kind;
    }
  }
  for (const MethodKey& key : keys) {
    out.methods.push_back(summarise_method(key, by_method[key], audit));
  }

  std::set<std::string> instances;
  for (const auto& [family, refs] : instance_refs) {
    out.families.push_back(family);
    FamilyReferences fr{.family = family, .instances = refs.size()};
    for (const auto& [instance, kind] : refs) {
      instances.insert(instance);
      if (audit.contradicted.contains(instance)) {
        ++fr.contradicted;
        continue;
      }
      if (kind == ReferenceKind::optimum) ++fr.with_optimum;
      if (kind == ReferenceKind::bound) ++fr.with_bound;
      if (kind == ReferenceKind::none) ++fr.without;
    }
    out.references.push_back(fr);
    std::vector<FamilyCell> cells;
    for (const MethodKey& key : keys) {
      const auto& gaps = by_family[family][key];
      cells.push_back({.mean_gap = mean(gaps), .gaps = gaps.size()});
    }
    out.family_gaps.push_back(std::move(cells));
  }
  out.instances = instances.size();

  for (const MethodKey& key : keys) {
    if (key.method != "cbba") continue;
    RoundsCheck check{.key = key};
    for (const ResultRow* row : by_method[key]) {
      const std::optional<double> bound = cbba_round_bound(*row);
      if (!audit.counts(*row) || !row->rounds || !bound) continue;
      ++check.rows;
      if (*row->rounds > *bound) ++check.above_bound;
      if (*bound > 0.0) {
        const double ratio = *row->rounds / *bound;
        check.max_ratio = std::max(check.max_ratio.value_or(ratio), ratio);
      }
    }
    out.cbba_rounds.push_back(check);
  }
  return out;
}

}  // namespace teamtask::report
