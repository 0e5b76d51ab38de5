#pragma once
// The scaling section, from scaling.csv: runtime and peak memory against
// size N_a * N_t on log-log axes, 1 thread against more.

#include <optional>
#include <vector>

#include "report/gnuplot.hpp"
#include "report/results.hpp"
#include "report/stats.hpp"

namespace teamtask::report {

/// Per (method, options) and thread count.
struct ScalingSummary {
  MethodKey key;
  long long threads = 1;
  std::size_t runs = 0;                 ///< rows
  long long size_bundle = 0;            ///< L_t of the size sweep (the method's modal L_t)
  long long largest_size = 0;           ///< largest N_a * N_t
  std::optional<PowerFit> runtime_fit;  ///< runtime ~ (N_a N_t)^b at L_t = size_bundle
  std::optional<PowerFit> memory_fit;   ///< peak RSS ~ (N_a N_t)^b
  std::optional<double> max_peak_rss_kb;
  /// Median over matching runs (same N_a, N_t, L_t, seed) of runtime with 1
  /// thread / runtime with `threads`; nullopt for threads == 1 or no pair.
  std::optional<double> median_speedup;
  std::size_t speedup_pairs = 0;  ///< matched pairs behind median_speedup
};

/// The size used on the x axis of the scaling plots: N_a * N_t.
double scaling_size(const ScalingRow& row);

/// The L_t at which a method's size sweep is read: the most frequent L_t of
/// its rows (the smallest on a tie), so that an L_t sweep at one size does
/// not pile up on the runtime-vs-size plot. 0 when the method has no row.
long long size_bundle(const std::vector<ScalingRow>& rows, const MethodKey& key);

/// One entry per (method, options, threads), methods in display order.
std::vector<ScalingSummary> summarise_scaling(const std::vector<ScalingRow>& rows,
                                              const std::vector<std::string>& method_order);

/// Runtime against size, one series per method and thread count; nullopt
/// when no run has a positive runtime.
std::optional<PlotSpec> plot_scaling_runtime(const std::vector<ScalingRow>& rows,
                                             const std::vector<ScalingSummary>& summary);
/// Runtime against L_t for every (method, threads, N_a, N_t) measured at two
/// or more L_t; nullopt when there is none.
std::optional<PlotSpec> plot_scaling_bundle(const std::vector<ScalingRow>& rows,
                                            const std::vector<ScalingSummary>& summary);
/// Peak resident memory against size; nullopt when no row has peak_rss_kb.
std::optional<PlotSpec> plot_scaling_memory(const std::vector<ScalingRow>& rows,
                                            const std::vector<ScalingSummary>& summary);

}  // namespace teamtask::report
