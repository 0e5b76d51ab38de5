#pragma once
// Runs a campaign: writes DIR/instances, DIR/solutions (one verified solution
// file per job) and DIR/results.csv. Resumable: a finished job is a solution
// file (written atomically), so a rerun skips it, and an interrupted run loses
// only the jobs in flight. Under MPI the pending jobs are sharded across ranks
// and only rank 0 writes.

#include <string>

#include "cli/campaign/config.hpp"

namespace teamtask::cli::campaign {

struct RunOptions {
  std::string out_dir;
  int jobs = 1;                  ///< worker threads per process
  bool skip_unknown_methods = false;  ///< presets: leave out methods not in this build
  bool quiet = false;            ///< no progress output
};

/// Runs the campaign; returns the number of jobs that failed (threw).
/// Throws InputError for bad configurations.
int run_campaign(const Config& config, const RunOptions& options);

}  // namespace teamtask::cli::campaign
