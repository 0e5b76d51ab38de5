#pragma once
// DIR/campaign.json, the sidecar of results.csv (docs/campaign.md,
// "campaign.json"): the results format, the campaign and its config, and one
// entry per run of `teamtask campaign` on the folder (tool version, git
// commit, host, start and end, ranks and threads), so that a resumed
// campaign says which builds and machines produced it. Written by rank 0,
// atomically. results.csv itself holds no date or host, so that two runs of a
// campaign write the same file apart from the runtime columns.

#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

namespace teamtask::cli::campaign {

/// What one run records about itself.
struct RunInfo {
  int ranks = 1;
  int threads = 1;
  std::size_t jobs = 0;      ///< jobs of the campaign
  std::size_t pending = 0;   ///< jobs this run had to do
};

class Metadata {
 public:
  /// Reads `file` when it exists (an InputError names it when it is not a
  /// campaign.json), then appends this run, started now.
  Metadata(std::string file, const std::string& campaign, const std::string& preset,
           const std::string& config_json, const RunInfo& run);
  /// The number of jobs this run has to do.
  void set_pending(std::size_t pending);
  /// Writes the file (atomically).
  void write() const;
  /// Records the end of this run and writes the file.
  void finish(std::size_t failed, std::size_t findings);

 private:
  std::string file_;
  nlohmann::json doc_;
};

/// Now as UTC ISO 8601, "2026-12-17T17:50:00Z".
std::string utc_now();
/// This machine's host name ("unknown" when it cannot be read).
std::string host_name();

}  // namespace teamtask::cli::campaign
