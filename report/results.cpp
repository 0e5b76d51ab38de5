// Typed reading of results.csv and scaling.csv.

#include "report/results.hpp"

#include <nlohmann/json.hpp>

#include "io/json_io.hpp"
#include "model/error.hpp"
#include "report/csv.hpp"

namespace teamtask::report {

const char* to_string(ReferenceKind kind) {
  switch (kind) {
    case ReferenceKind::optimum:
      return "optimum";
    case ReferenceKind::bound:
      return "bound";
    case ReferenceKind::none:
      return "none";
  }
  return "none";
}

std::string MethodKey::label() const {
  return options.empty() ? method : method + "[" + options + "]";
}

ResultsFormat parse_results_format(const std::string& campaign_json, const std::string& origin) {
  const nlohmann::json doc = nlohmann::json::parse(campaign_json, nullptr, false);
  if (doc.is_discarded() || !doc.is_object()) {
    throw InputError(origin + ": $: expected a JSON object (campaign.json)");
  }
  const std::string expected =
      ": format: expected \"teamtask-results/1\", \"teamtask-results/2\", \"teamtask-results/3\" or "
      "\"teamtask-results/4\"";
  if (!doc.contains("format") || !doc.at("format").is_string()) throw InputError(origin + expected);
  const std::string format = doc.at("format").get<std::string>();
  if (format == "teamtask-results/1") return ResultsFormat::v1;
  if (format == "teamtask-results/2") return ResultsFormat::v2;
  if (format == "teamtask-results/3") return ResultsFormat::v3;
  if (format == "teamtask-results/4") return ResultsFormat::v4;
  throw InputError(origin + expected + ", got \"" + format + "\" (written by a newer teamtask?)");
}

std::vector<ResultRow> parse_results(const std::string& text, const std::string& origin,
                                     ResultsFormat format) {
  std::vector<std::string_view> required = {
      "instance",   "family",   "agents",    "tasks",          "max_bundle", "seed",
      "fuel_model", "network",  "diameter",  "method",         "options",    "status",
      "objective",  "bound",    "reference", "reference_kind", "gap",        "runtime_s",
      "rounds",     "messages", "bytes",     "verified"};
  if (format != ResultsFormat::v1) {
    for (const std::string_view c : {"score", "lp_bound", "cg_rounds", "labels", "repairs", "stats"}) {
      required.push_back(c);
    }
  }
  if (format == ResultsFormat::v4) required.push_back("moving_tasks");
  if (format == ResultsFormat::v3 || format == ResultsFormat::v4) {
    required.push_back("reason");
    required.push_back("format");
    required.push_back("teamtask_version");
  }
  const CsvTable table = parse_csv(text, origin, required);
  std::vector<ResultRow> rows;
  rows.reserve(table.cells.size());
  for (std::size_t i = 0; i < table.cells.size(); ++i) {
    const CsvRow csv(table, i);
    ResultRow row{
        .instance = csv.required_text("instance"),
        .family = csv.required_text("family"),
        .agents = csv.required_count("agents"),
        .tasks = csv.required_count("tasks"),
        .max_bundle = csv.required_count("max_bundle"),
        .seed = csv.text("seed"),
        .fuel_model = csv.text("fuel_model"),
        .network = csv.text("network"),
        .diameter = csv.number("diameter"),
        .key = {.method = csv.required_text("method"), .options = csv.text("options")},
        .status = csv.one_of("status", kStatuses),
        .objective = csv.number("objective"),
        .bound = csv.number("bound"),
        .reference = csv.number("reference"),
        .gap = csv.number("gap"),
        .runtime_s = csv.number("runtime_s"),
        .rounds = csv.number("rounds"),
        .messages = csv.number("messages"),
        .bytes = csv.number("bytes"),
        .verified = csv.one_of("verified", {"yes", "no"}) == "yes",
        .line = csv.line(),
    };
    // Formats 3 and 4 name the format on every row: it must be the one campaign.json names.
    if (format == ResultsFormat::v3) (void)csv.one_of("format", {"teamtask-results/3"});
    if (format == ResultsFormat::v4) {
      (void)csv.one_of("format", {"teamtask-results/4"});
      row.moving_tasks = csv.required_count("moving_tasks");
      if (row.moving_tasks > row.tasks) {
        csv.fail("moving_tasks", "expected at most the row's " + std::to_string(row.tasks) + " tasks, got " +
                                     std::to_string(row.moving_tasks));
      }
    }
    const std::string& kind = csv.one_of("reference_kind", {"optimum", "bound", "none"});
    row.reference_kind = kind == "optimum" ? ReferenceKind::optimum
                         : kind == "bound" ? ReferenceKind::bound
                                           : ReferenceKind::none;
    if (row.gap && row.reference_kind == ReferenceKind::none) {
      csv.fail("gap", "a gap needs a reference, but reference_kind is 'none'");
    }
    if (row.reference_kind != ReferenceKind::none && !row.reference) {
      csv.fail("reference", "expected a number since reference_kind is '" + kind + "'");
    }
    if (csv.has("score") && !csv.text("score").empty()) row.score = csv.text("score");
    if (csv.has("lp_bound")) row.lp_bound = csv.number("lp_bound");
    if (csv.has("cg_rounds")) row.cg_rounds = csv.number("cg_rounds");
    if (csv.has("labels")) row.labels = csv.number("labels");
    if (csv.has("repairs")) row.repairs = csv.number("repairs");
    if (csv.has("stats")) row.stats = csv.text("stats");
    if (csv.has("reason")) row.reason = csv.text("reason");
    rows.push_back(std::move(row));
  }
  return rows;
}

std::vector<ResultRow> read_results(const std::string& file, ResultsFormat format) {
  return parse_results(io::read_file(file), file, format);
}

std::vector<ScalingRow> parse_scaling(const std::string& text, const std::string& origin) {
  const CsvTable table =
      parse_csv(text, origin,
                {"method", "options", "agents", "tasks", "max_bundle", "threads", "seed",
                 "runtime_s", "peak_rss_kb", "objective", "status", "rounds"});
  std::vector<ScalingRow> rows;
  rows.reserve(table.cells.size());
  for (std::size_t i = 0; i < table.cells.size(); ++i) {
    const CsvRow csv(table, i);
    ScalingRow row{
        .key = {.method = csv.required_text("method"), .options = csv.text("options")},
        .agents = csv.required_count("agents"),
        .tasks = csv.required_count("tasks"),
        .max_bundle = csv.required_count("max_bundle"),
        .threads = csv.required_count("threads"),
        .seed = csv.text("seed"),
        .runtime_s = csv.required_number("runtime_s"),
        .peak_rss_kb = csv.number("peak_rss_kb"),
        .objective = csv.text("objective"),
        .status = csv.text("status"),
        .rounds = csv.number("rounds"),
        .line = csv.line(),
    };
    if (row.threads == 0) csv.fail("threads", "expected at least 1 thread, got 0");
    rows.push_back(std::move(row));
  }
  return rows;
}

std::vector<ScalingRow> read_scaling(const std::string& file) {
  return parse_scaling(io::read_file(file), file);
}

}  // namespace teamtask::report
