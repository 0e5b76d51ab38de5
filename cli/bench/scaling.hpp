#pragma once
// `teamtask bench scaling`: runtime and peak memory of each method as N_a,
// N_t and L_t grow, 1 vs 2 threads. Each point runs in a child process so
// that its peak resident set size (getrusage of the child) is its own.

#include <string>

namespace teamtask::cli::bench {

struct ScalingOptions {
  std::string out_dir = "out/scaling";
  bool quick = false;        ///< a small grid (seconds) instead of the full one (minutes)
  double time_limit_s = 60;  ///< for exact / lp-bound points
  /// > 0: every point runs twice, on the static instance and on its twin with
  /// this fraction of moving targets (generate --moving, docs/instances.md);
  /// the twin's rows carry `moving=F` in the options column, so the report
  /// plots them as series of their own. In [0, 1].
  double moving = 0.0;
};

/// Writes DIR/scaling.csv (columns: method, options (`moving=F` on the
/// moving twins, empty otherwise), agents, tasks,
/// max_bundle, threads, seed, runtime_s, peak_rss_kb, objective, status,
/// rounds), rewritten atomically after every point. Returns the number of
/// points that failed.
int run_scaling(const ScalingOptions& options);

}  // namespace teamtask::cli::bench
