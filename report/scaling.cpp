// Scaling summaries and plots.

#include "report/scaling.hpp"

#include <algorithm>
#include <map>
#include <tuple>

#include "report/format.hpp"
#include "report/plots.hpp"
#include "report/summary.hpp"

namespace teamtask::report {
namespace {

using RunKey = std::tuple<long long, long long, long long, std::string>;  // N_a, N_t, L_t, seed

RunKey run_key(const ScalingRow& row) { return {row.agents, row.tasks, row.max_bundle, row.seed}; }

/// Method keys in the same order as the results tables.
std::vector<MethodKey> scaling_methods(const std::vector<ScalingRow>& rows, const MethodOrder& order) {
  std::vector<ResultRow> keys;
  for (const ScalingRow& row : rows) keys.push_back(ResultRow{.key = row.key});
  return ordered_methods(keys, order);
}

std::string thread_label(long long threads) {
  return std::to_string(threads) + (threads == 1 ? " thread" : " threads");
}

}  // namespace

double scaling_size(const ScalingRow& row) {
  return static_cast<double>(row.agents) * static_cast<double>(row.tasks);
}

long long size_bundle(const std::vector<ScalingRow>& rows, const MethodKey& key) {
  std::map<long long, std::size_t> counts;
  for (const ScalingRow& row : rows) {
    if (row.key == key) ++counts[row.max_bundle];
  }
  long long best = 0;
  std::size_t best_count = 0;
  for (const auto& [bundle, n] : counts) {  // ascending L_t: a tie keeps the smallest
    if (n > best_count) {
      best = bundle;
      best_count = n;
    }
  }
  return best;
}

std::vector<ScalingSummary> summarise_scaling(const std::vector<ScalingRow>& rows,
                                              const std::vector<std::string>& method_order) {
  std::vector<ScalingSummary> out;
  for (const MethodKey& key : scaling_methods(rows, method_order)) {
    std::map<long long, std::vector<const ScalingRow*>> by_threads;
    for (const ScalingRow& row : rows) {
      if (row.key == key) by_threads[row.threads].push_back(&row);
    }
    std::map<RunKey, std::vector<double>> single;  // runtimes with 1 thread
    if (by_threads.count(1) != 0) {
      for (const ScalingRow* row : by_threads[1]) single[run_key(*row)].push_back(row->runtime_s);
    }
    const long long bundle = size_bundle(rows, key);
    for (const auto& [threads, group] : by_threads) {
      ScalingSummary s{.key = key, .threads = threads, .runs = group.size(), .size_bundle = bundle};
      std::vector<double> x, t, mx, mem, speedups;
      for (const ScalingRow* row : group) {
        s.largest_size = std::max(s.largest_size, row->agents * row->tasks);
        const bool on_sweep = row->max_bundle == bundle;
        if (on_sweep && row->runtime_s > 0.0 && scaling_size(*row) > 0.0) {
          x.push_back(scaling_size(*row));
          t.push_back(row->runtime_s);
        }
        if (row->peak_rss_kb && *row->peak_rss_kb > 0.0) {
          s.max_peak_rss_kb = std::max(s.max_peak_rss_kb.value_or(0.0), *row->peak_rss_kb);
          if (on_sweep && scaling_size(*row) > 0.0) {
            mx.push_back(scaling_size(*row));
            mem.push_back(*row->peak_rss_kb);
          }
        }
        if (threads != 1 && row->runtime_s > 0.0) {
          const auto it = single.find(run_key(*row));
          if (it != single.end()) speedups.push_back(*median(it->second) / row->runtime_s);
        }
      }
      s.runtime_fit = fit_power_law(x, t);
      s.memory_fit = fit_power_law(mx, mem);
      s.median_speedup = median(speedups);
      s.speedup_pairs = speedups.size();
      out.push_back(std::move(s));
    }
  }
  return out;
}

namespace {

std::vector<LogLogSeries> scaling_series(const std::vector<ScalingRow>& rows,
                                         const std::vector<ScalingSummary>& summary, bool memory) {
  std::vector<MethodKey> methods;
  for (const ScalingSummary& s : summary) {
    if (methods.empty() || methods.back() != s.key) methods.push_back(s.key);
  }
  std::vector<LogLogSeries> series;
  for (const ScalingSummary& s : summary) {
    const auto m = static_cast<std::size_t>(std::find(methods.begin(), methods.end(), s.key) -
                                            methods.begin());
    LogLogSeries one{.title = s.key.label() + ", " + thread_label(s.threads),
                     .colour = series_colour(m),
                     .dash = s.threads == 1 ? 1 : 2,
                     .point = s.threads == 1 ? 7 : 6};
    if (!memory && s.median_speedup) {
      one.title += ", speed-up " + format_number(s.median_speedup) + "x";
    }
    for (const ScalingRow& row : rows) {
      if (row.key != s.key || row.threads != s.threads || row.max_bundle != s.size_bundle ||
          scaling_size(row) <= 0.0) {
        continue;
      }
      if (memory) {
        if (!row.peak_rss_kb || *row.peak_rss_kb <= 0.0) continue;
        one.x.push_back(scaling_size(row));
        one.y.push_back(*row.peak_rss_kb / 1024.0);
      } else if (row.runtime_s > 0.0) {
        one.x.push_back(scaling_size(row));
        one.y.push_back(row.runtime_s);
      }
    }
    series.push_back(std::move(one));
  }
  return series;
}

}  // namespace

std::optional<PlotSpec> plot_scaling_runtime(const std::vector<ScalingRow>& rows,
                                             const std::vector<ScalingSummary>& summary) {
  return loglog_plot("scaling_runtime", "Scaling: runtime against N_a N_t (log-log)",
                     "One series per method and thread count (solid: 1 thread, dashed: more) at "
                     "the method's most frequent L_t (see the table); b is the fitted exponent, "
                     "the speed-up the median of 1-thread over multi-thread runtime on the same "
                     "instance.",
                     "size N_a N_t (agent-task pairs)", "runtime (s)",
                     scaling_series(rows, summary, false));
}

std::optional<PlotSpec> plot_scaling_bundle(const std::vector<ScalingRow>& rows,
                                            const std::vector<ScalingSummary>& summary) {
  std::vector<MethodKey> methods;
  for (const ScalingSummary& s : summary) {
    if (methods.empty() || methods.back() != s.key) methods.push_back(s.key);
  }
  std::vector<LogLogSeries> series;
  for (const ScalingSummary& s : summary) {
    const auto m = static_cast<std::size_t>(std::find(methods.begin(), methods.end(), s.key) -
                                            methods.begin());
    std::map<std::pair<long long, long long>, LogLogSeries> by_size;  // (N_a, N_t) -> runs
    for (const ScalingRow& row : rows) {
      if (row.key != s.key || row.threads != s.threads || row.runtime_s <= 0.0 ||
          row.max_bundle <= 0) {
        continue;
      }
      LogLogSeries& one = by_size[{row.agents, row.tasks}];
      one.x.push_back(static_cast<double>(row.max_bundle));
      one.y.push_back(row.runtime_s);
    }
    for (auto& [size, one] : by_size) {
      const auto [lo, hi] = std::minmax_element(one.x.begin(), one.x.end());
      if (*lo == *hi) continue;  // one L_t only: a point of the size sweep
      one.title = s.key.label() + ", N_a=" + std::to_string(size.first) +
                  " N_t=" + std::to_string(size.second) + ", " + thread_label(s.threads);
      one.colour = series_colour(m);
      one.dash = s.threads == 1 ? 1 : 2;
      one.point = s.threads == 1 ? 7 : 6;
      series.push_back(std::move(one));
    }
  }
  if (series.empty()) return std::nullopt;
  return loglog_plot("scaling_bundle", "Scaling: runtime against the bundle limit L_t (log-log)",
                     "Runs at one (N_a, N_t) with several L_t; b is the fitted exponent of "
                     "runtime ~ L_t^b.",
                     "bundle limit L_t", "runtime (s)", series);
}

std::optional<PlotSpec> plot_scaling_memory(const std::vector<ScalingRow>& rows,
                                            const std::vector<ScalingSummary>& summary) {
  return loglog_plot("scaling_memory", "Scaling: peak memory against N_a N_t (log-log)",
                     "Peak resident set size of the run; b is the fitted exponent.",
                     "size N_a N_t (agent-task pairs)", "peak RSS (MiB)",
                     scaling_series(rows, summary, true));
}

}  // namespace teamtask::report
