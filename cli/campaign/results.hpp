#pragma once
// results.csv, format `teamtask-results/3` (docs/campaign.md, "results.csv"):
// one row per finished job, in job order, with the per-instance reference and
// gap, the solver statistics (lp_bound, cg_rounds, labels, repairs and
// every other deterministic stats entry), and the format and teamtask version
// that wrote the file.

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace teamtask::cli::campaign {

/// The format this build writes: results.csv's columns and campaign.json.
inline constexpr const char* kResultsFormat = "teamtask-results/3";

/// One line of results.csv before the per-instance reference is known.
struct Row {
  std::size_t job = 0;  ///< position in the job list (the row order)
  std::string instance, family, score, fuel_model, network, method, options, status;
  int agents = 0, tasks = 0, max_bundle = 0, diameter = 0;
  std::uint64_t seed = 0;
  double objective = 0.0;
  std::optional<double> bound;
  double runtime_s = 0.0;
  std::optional<long long> rounds, messages, bytes;
  std::map<std::string, double> extra;  ///< the solution's stats entries
  bool verified = false;
  std::string violation;  ///< the checker's reason when not verified (not in results.csv)
};

/// The header line of results.csv (without the newline).
std::string results_header();

/// results.csv text: the rows in job order, with reference, reference_kind
/// and gap computed per instance from its verified rows (proved optimum, else
/// the best bound); an unverified row gets no gap.
std::string results_csv(std::vector<Row> rows);

}  // namespace teamtask::cli::campaign
