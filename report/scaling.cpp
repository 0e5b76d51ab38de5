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
std::vector<MethodKey> scaling_methods(const std::vector<ScalingRow>& rows) {
  std::vector<ResultRow> keys;
  for (const ScalingRow& row : rows) keys.push_back(ResultRow{.key = row.key});
  return ordered_methods(keys);
}

std::string thread_label(long long threads) {
  return std::to_string(threads) + (threads == 1 ? " thread" : " threads");
}

}  // namespace

double scaling_size(const ScalingRow& row) {
  return static_cast<double>(row.agents) * static_cast<double>(row.tasks);
}

std::vector<ScalingSummary> summarise_scaling(const std::vector<ScalingRow>& rows) {
  std::vector<ScalingSummary> out;
  for (const MethodKey& key : scaling_methods(rows)) {
    std::map<long long, std::vector<const ScalingRow*>> by_threads;
    for (const ScalingRow& row : rows) {
      if (row.key == key) by_threads[row.threads].push_back(&row);
    }
    std::map<RunKey, std::vector<double>> single;  // runtimes with 1 thread
    if (by_threads.count(1) != 0) {
      for (const ScalingRow* row : by_threads[1]) single[run_key(*row)].push_back(row->runtime_s);
    }
    for (const auto& [threads, group] : by_threads) {
      ScalingSummary s{.key = key, .threads = threads, .runs = group.size()};
      std::vector<double> x, t, mx, mem, speedups;
      for (const ScalingRow* row : group) {
        s.largest_size = std::max(s.largest_size, row->agents * row->tasks);
        if (row->runtime_s > 0.0 && scaling_size(*row) > 0.0) {
          x.push_back(scaling_size(*row));
          t.push_back(row->runtime_s);
        }
        if (row->peak_rss_kb && *row->peak_rss_kb > 0.0 && scaling_size(*row) > 0.0) {
          mx.push_back(scaling_size(*row));
          mem.push_back(*row->peak_rss_kb);
          s.max_peak_rss_kb = std::max(s.max_peak_rss_kb.value_or(0.0), *row->peak_rss_kb);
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
      if (row.key != s.key || row.threads != s.threads || scaling_size(row) <= 0.0) continue;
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
                     "One series per method and thread count (solid: 1 thread, dashed: more); "
                     "b is the fitted exponent, the speed-up the median of 1-thread over "
                     "multi-thread runtime on the same instance.",
                     "size N_a N_t (agent-task pairs)", "runtime (s)",
                     scaling_series(rows, summary, false));
}

std::optional<PlotSpec> plot_scaling_memory(const std::vector<ScalingRow>& rows,
                                            const std::vector<ScalingSummary>& summary) {
  return loglog_plot("scaling_memory", "Scaling: peak memory against N_a N_t (log-log)",
                     "Peak resident set size of the run; b is the fitted exponent.",
                     "size N_a N_t (agent-task pairs)", "peak RSS (MiB)",
                     scaling_series(rows, summary, true));
}

}  // namespace teamtask::report
