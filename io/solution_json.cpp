// teamtask-solution/1 (docs/spec.md §5): structure and types only; whether the paths
// and times make sense for the instance is the checker's business (verify/).

#include <string>
#include <utility>

#include "io/json_io.hpp"
#include "io/json_reader.hpp"
#include "model/error.hpp"
#include "teamtask/version.hpp"

namespace teamtask::io {
namespace {

using detail::Json;
using detail::Node;
using detail::number;
using detail::quoted;

constexpr const char* kSolutionFormat = "teamtask-solution/1";

AgentRecord read_agent(const Node& n) {
  n.expect_object("an agent object {\"id\", \"path\", \"times\"}");
  n.only_keys({"id", "path", "times"});
  AgentRecord a{.id = n["id"].as_int(), .path = {}, .times = {}};
  const Node path = n["path"];
  const std::size_t path_size = path.array_size("an array of task ids");
  for (std::size_t k = 0; k < path_size; ++k) a.path.push_back(path[k].as_int());
  const Node times = n["times"];
  const std::size_t times_size = times.array_size("an array of start times");
  for (std::size_t k = 0; k < times_size; ++k) a.times.push_back(times[k].as_number());
  return a;
}

std::optional<long long> read_counter(const Node& n) {
  if (!n.present() || n.is_null()) return std::nullopt;
  const long long v = n.as_int64();
  if (v < 0) n.fail("a non-negative integer or null", n.json().dump());
  return v;
}

Stats read_stats(const Node& n) {
  n.expect_object("a statistics object");
  Stats s;
  if (const Node t = n["runtime_s"]; t.present()) s.runtime_s = t.as_number();
  s.rounds = read_counter(n["rounds"]);
  s.messages = read_counter(n["messages"]);
  s.bytes = read_counter(n["bytes"]);
  for (const auto& [key, unused] : n.json().items()) {
    if (key == "runtime_s" || key == "rounds" || key == "messages" || key == "bytes") continue;
    s.extra.emplace(key, n[key].as_number());
  }
  return s;
}

std::map<std::string, std::string> read_options(const Node& n) {
  n.expect_object("an object of strings");
  std::map<std::string, std::string> options;
  for (const auto& [key, unused] : n.json().items()) options.emplace(key, n[key].as_string());
  return options;
}

/// The "x-insertions" extension (docs/formats.md): one object per insertion.
std::vector<InsertionRecord> read_insertions(const Node& n) {
  std::vector<InsertionRecord> out;
  const std::size_t size = n.array_size("an array of insertion objects");
  for (std::size_t k = 0; k < size; ++k) {
    const Node e = n[k];
    e.expect_object("an insertion {\"agent\", \"task\", \"lo\", \"hi\", \"time\", \"reward\"}");
    e.only_keys({"agent", "task", "lo", "hi", "time", "reward"});
    out.push_back({.agent = e["agent"].as_int(), .task = e["task"].as_int(), .lo = e["lo"].as_number(),
                   .hi = e["hi"].as_number(), .time = e["time"].as_number(), .reward = e["reward"].as_number()});
  }
  return out;
}

Json counter(const std::optional<long long>& v) { return v ? Json(*v) : Json(nullptr); }

}  // namespace

SolutionRecord parse_solution(const std::string& text, const std::string& origin) {
  const Json doc = detail::parse_document(text, origin);
  const Node root(doc, origin);
  root.expect_object("a solution object");
  const Node format = root["format"];
  if (const std::string tag = format.as_string(); tag != kSolutionFormat) {
    format.fail(quoted(kSolutionFormat), quoted(tag));
  }
  root.only_keys({"format", "instance", "method", "objective", "agents", "status", "bound", "stats",
                  "options"},
                 /*allow_extensions=*/true);

  SolutionRecord r;
  r.instance = root["instance"].as_string();
  r.method = root["method"].as_string();
  r.objective = root["objective"].as_number();
  const Node agents = root["agents"];
  const std::size_t num_agents = agents.array_size("an array of agents");
  for (std::size_t k = 0; k < num_agents; ++k) r.agents.push_back(read_agent(agents[k]));
  const Node status = root["status"];
  const std::string name = status.as_string();
  const std::optional<Status> parsed = parse_status(name);
  if (!parsed) {
    status.fail(
        "one of \"converged\", \"not_converged\", \"optimal\", \"feasible\", \"infeasible\", "
        "\"bound_only\"",
        quoted(name));
  }
  r.status = *parsed;
  r.bound = root["bound"].as_number_or_null();
  if (const Node n = root["stats"]; n.present()) r.stats = read_stats(n);
  if (const Node n = root["options"]; n.present()) r.options = read_options(n);
  if (const Node n = root["x-insertions"]; n.present()) r.insertions = read_insertions(n);
  return r;
}

SolutionRecord read_solution(const std::string& file) {
  return parse_solution(read_file(file), file);
}

std::string solution_to_json(const SolutionRecord& solution) {
  Json root = Json::object();
  root["format"] = kSolutionFormat;
  // The teamtask that wrote the file (docs/formats.md): an "x-" key, so every
  // teamtask-solution/1 reader reads the file (extensions are ignored).
  root["x-teamtask-version"] = kVersion;
  root["instance"] = solution.instance;
  root["method"] = solution.method;
  root["objective"] = number(solution.objective);
  Json agents = Json::array();
  for (const AgentRecord& a : solution.agents) {
    Json times = Json::array();
    for (const double t : a.times) times.push_back(number(t));
    agents.push_back(Json{{"id", a.id}, {"path", a.path}, {"times", std::move(times)}});
  }
  root["agents"] = std::move(agents);
  root["status"] = to_string(solution.status);
  root["bound"] = solution.bound ? number(*solution.bound) : Json(nullptr);
  Json stats = Json::object();
  stats["runtime_s"] = number(solution.stats.runtime_s);
  stats["rounds"] = counter(solution.stats.rounds);
  stats["messages"] = counter(solution.stats.messages);
  stats["bytes"] = counter(solution.stats.bytes);
  for (const auto& [key, value] : solution.stats.extra) {
    if (!stats.contains(key)) stats[key] = number(value);
  }
  root["stats"] = std::move(stats);
  if (!solution.options.empty()) root["options"] = solution.options;
  if (!solution.insertions.empty()) {
    Json log = Json::array();
    for (const InsertionRecord& e : solution.insertions) {
      log.push_back({{"agent", e.agent}, {"task", e.task}, {"lo", number(e.lo)}, {"hi", number(e.hi)},
                     {"time", number(e.time)}, {"reward", number(e.reward)}});
    }
    root["x-insertions"] = std::move(log);
  }
  return root.dump(2) + "\n";
}

}  // namespace teamtask::io
