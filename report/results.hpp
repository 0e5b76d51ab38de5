#pragma once
// The campaign's output files as typed rows (docs/report.md, "Inputs"):
// DIR/results.csv, one row per (instance, method), and the optional
// DIR/scaling.csv of `teamtask bench scaling`.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace teamtask::report {

/// What the `reference` of a row is.
enum class ReferenceKind {
  optimum,  ///< a proved optimum of the instance
  bound,    ///< the best proved upper bound
  none,     ///< no reference: the gap is empty
};
const char* to_string(ReferenceKind kind);

/// A method with its options; rows are grouped by this pair.
struct MethodKey {
  std::string method;   ///< e.g. "cbba"
  std::string options;  ///< "key=value;key=value" or empty
  /// "method" or "method[options]".
  std::string label() const;
  auto operator<=>(const MethodKey&) const = default;
};

/// One line of results.csv. Empty fields are nullopt.
struct ResultRow {
  std::string instance;            ///< instance name
  std::string family;              ///< generator family
  std::string score = "exponential";  ///< task score mode (optional column `score`)
  long long agents = 0;            ///< N_a
  long long tasks = 0;             ///< N_t
  long long max_bundle = 0;        ///< L_t
  std::string seed;                ///< as written (not used in arithmetic)
  std::string fuel_model;          ///< scoring fuel model
  std::string network;             ///< communication network shape
  std::optional<double> diameter;  ///< D of the network (hops)
  MethodKey key;                   ///< method and options
  std::string status;              ///< converged, not_converged, optimal, ...
  std::optional<double> objective;
  std::optional<double> bound;
  std::optional<double> reference;
  ReferenceKind reference_kind = ReferenceKind::none;
  std::optional<double> gap;        ///< (reference - objective) / reference
  std::optional<double> runtime_s;  ///< wall-clock seconds of the solve
  std::optional<double> rounds;     ///< communication rounds (decentralized methods)
  std::optional<double> messages;   ///< messages sent
  std::optional<double> bytes;      ///< bytes sent
  bool verified = false;            ///< `teamtask verify` accepted the solution
  // Solver statistics (format teamtask-results/2; absent in older files).
  std::optional<double> lp_bound;   ///< root LP bound (exact, lp-bound)
  std::optional<double> cg_rounds;  ///< column-generation rounds
  std::optional<double> labels;     ///< labels of the pricing labeling
  std::optional<double> repairs;    ///< plans the repair step changed (CBBA)
  std::string stats;                ///< other statistics, "key=value;..." as written
  std::string reason;               ///< why not verified / why the job failed (format 3)
  /// Tasks of the instance with a non-zero velocity (format 4; 0 in older
  /// formats, whose campaigns could not generate moving targets).
  long long moving_tasks = 0;
  std::size_t line = 0;             ///< line in results.csv, for messages
};

/// One line of scaling.csv.
struct ScalingRow {
  MethodKey key;
  long long agents = 0;
  long long tasks = 0;
  long long max_bundle = 0;
  long long threads = 0;
  std::string seed;
  double runtime_s = 0.0;
  std::optional<double> peak_rss_kb;
  std::string objective;  ///< as written; unused by the report, so not parsed
  std::string status;
  std::optional<double> rounds;
  std::size_t line = 0;
};

/// The statuses results.csv may contain.
/// `error` (format 3): the job failed, the row's `reason` says why.
inline const std::vector<std::string_view> kStatuses = {"converged", "not_converged", "optimal",
                                                        "feasible",  "infeasible",    "bound_only",
                                                        "error"};

/// The results.csv formats this build reads (docs/report.md, "Inputs"):
/// teamtask-results/1 (no campaign.json; `score` and the statistics columns
/// optional), teamtask-results/2 (named by DIR/campaign.json; every column
/// required) and teamtask-results/3 (format 2 plus `reason`, and the columns
/// `format`, on every row the format campaign.json names, and
/// `teamtask_version`) and teamtask-results/4 (format 3 plus `moving_tasks`).
enum class ResultsFormat { v1 = 1, v2 = 2, v3 = 3, v4 = 4 };

/// The format a campaign.json text names. Throws InputError naming `origin`
/// and the JSON path for anything but a known format.
ResultsFormat parse_results_format(const std::string& campaign_json, const std::string& origin);

/// Parses results.csv text; `origin` names it in messages. Throws InputError
/// "<origin>:<line>: column '<c>': <what>" for a missing column, a wrong
/// field count, a malformed number or an unknown status/reference_kind/verified
/// value, and when a gap is given without a reference.
std::vector<ResultRow> parse_results(const std::string& text, const std::string& origin,
                                     ResultsFormat format = ResultsFormat::v1);
/// Reads and parses a results.csv file. Throws InputError.
std::vector<ResultRow> read_results(const std::string& file,
                                    ResultsFormat format = ResultsFormat::v1);

/// Parses scaling.csv text. Throws InputError like parse_results.
std::vector<ScalingRow> parse_scaling(const std::string& text, const std::string& origin);
/// Reads and parses a scaling.csv file. Throws InputError.
std::vector<ScalingRow> read_scaling(const std::string& file);

}  // namespace teamtask::report
