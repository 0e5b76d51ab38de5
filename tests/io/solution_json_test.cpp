// teamtask-solution/1 reading and writing (docs/spec.md §5): structure and types are
// checked, contents are left to the checker; round trips are exact.

#include <gtest/gtest.h>

#include <string>

#include "data_equal.hpp"
#include "io/json_io.hpp"
#include "model/error.hpp"
#include "teamtask/version.hpp"

namespace teamtask {
namespace {

const std::string kData = TEAMTASK_TEST_DATA;

std::string error_of(const std::string& text) {
  try {
    (void)io::parse_solution(text, "s.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// A valid solution document with `agents` and `tail` (further members) replaceable.
std::string doc(const std::string& agents = R"([{"id": 0, "path": [1], "times": [2.5]}])",
                const std::string& tail = "") {
  return R"({"format": "teamtask-solution/1", "instance": "i", "method": "cbba",
             "objective": 10, "agents": )" +
         agents + R"(, "status": "converged")" + tail + "}";
}

TEST(SolutionJson, ParsesSmallSolution) {
  const SolutionRecord r = io::read_solution(kData + "/good/solution_small.json");
  EXPECT_EQ(r.instance, "small");
  EXPECT_EQ(r.method, "sga");
  EXPECT_EQ(r.objective, 285.5458073982107);
  ASSERT_EQ(r.agents.size(), 3u);
  EXPECT_EQ(r.agents[0].path, (std::vector<int>{0, 3}));
  EXPECT_EQ(r.agents[0].times, (std::vector<double>{24.5, 100}));
  EXPECT_TRUE(r.agents[2].path.empty());
  EXPECT_EQ(r.status, Status::converged);
  EXPECT_FALSE(r.bound.has_value());
  EXPECT_EQ(r.stats.runtime_s, 0.0012);
  EXPECT_EQ(r.stats.rounds, 3);
  EXPECT_EQ(r.stats.messages, 12);
  EXPECT_EQ(r.stats.bytes, 480);
  EXPECT_EQ(r.options, (std::map<std::string, std::string>{{"seed", "1"}}));
}

TEST(SolutionJson, SolutionSmallNamesOnlyIdsOfSmallInstance) {
  const Problem p = io::read_problem(kData + "/good/small.json");
  const SolutionRecord r = io::read_solution(kData + "/good/solution_small.json");
  EXPECT_EQ(r.instance, p.name());
  ASSERT_EQ(static_cast<int>(r.agents.size()), p.num_agents());
  for (std::size_t k = 0; k < r.agents.size(); ++k) {
    EXPECT_EQ(r.agents[k].id, p.agent(static_cast<AgentIndex>(k)).id);  // id order
    EXPECT_EQ(r.agents[k].path.size(), r.agents[k].times.size());
    for (const int id : r.agents[k].path) EXPECT_NE(p.task_index(id), kNone);
  }
}

TEST(SolutionJson, RoundTripIsExact) {
  // Built member by member: GCC 12 warns (falsely) on the nested designated initialiser.
  SolutionRecord r;
  r.instance = "inst";
  r.method = "exact";
  r.objective = 1.0 / 3.0;
  r.agents = {{.id = 0, .path = {4, 1}, .times = {0.1, 1e-7}}, {.id = 3, .path = {}, .times = {}}};
  r.status = Status::feasible;
  r.bound = 0.5;
  r.stats.runtime_s = 12.25;
  r.stats.messages = 0;
  r.stats.bytes = 123456789012LL;
  r.stats.extra = {{"gap", 0.02}, {"nodes", 1500}};
  r.options = {{"time-limit", "10"}, {"threads", "2"}};
  const std::string text = io::solution_to_json(r);
  EXPECT_EQ(text.back(), '\n');
  EXPECT_NE(text.find("\"rounds\": null"), std::string::npos) << text;
  EXPECT_NE(text.find("\"gap\": 0.02"), std::string::npos) << text;
  const SolutionRecord back = io::parse_solution(text, "s.json");
  test::expect_same_record(back, r);
  EXPECT_EQ(io::solution_to_json(back), text);
}

TEST(SolutionJson, RecordsTheWritersVersionAsAnExtension) {
  // docs/formats.md "Versions": the format stays teamtask-solution/1; the
  // version of the writer is the "x-teamtask-version" extension, right after
  // "format", which every reader of the format ignores.
  SolutionRecord r;
  r.instance = "inst";
  const std::string text = io::solution_to_json(r);
  const std::string expected = std::string("{\n  \"format\": \"teamtask-solution/1\",\n  \"x-teamtask-version\": \"") +
                               kVersion + "\",\n";
  EXPECT_EQ(text.substr(0, expected.size()), expected) << text;
  EXPECT_EQ(io::parse_solution(text, "s.json").instance, "inst");
  // A file without it (an older writer, another program) reads the same.
  EXPECT_EQ(io::parse_solution(doc(), "s.json").method, "cbba");
}

TEST(SolutionJson, EveryStatusRoundTrips) {
  for (const Status s : {Status::converged, Status::not_converged, Status::optimal,
                         Status::feasible, Status::infeasible, Status::bound_only}) {
    SolutionRecord r;
    r.status = s;
    EXPECT_EQ(io::parse_solution(io::solution_to_json(r), "s.json").status, s) << to_string(s);
  }
}

TEST(SolutionJson, WrittenFromSolutionUsesIdsInIdOrder) {
  Problem::Data d;
  d.name = "ids";
  d.agents = {Agent{.id = 8, .type = "q"}, Agent{.id = 2, .type = "q"}};
  d.tasks = {Task{.id = 30, .type = "t", .end = 100}, Task{.id = 10, .type = "t", .end = 100}};
  const Problem p(d);
  Solution s;
  s.instance = p.name();
  s.method = "sga";
  s.plans = {AgentPlan{.path = {1, 0}, .times = {5, 9}}, AgentPlan{}};  // agent id 2: tasks 30, 10
  const SolutionRecord r = io::parse_solution(io::solution_to_json(to_record(p, s)), "s.json");
  ASSERT_EQ(r.agents.size(), 2u);
  EXPECT_EQ(r.agents[0].id, 2);
  EXPECT_EQ(r.agents[0].path, (std::vector<int>{30, 10}));
  EXPECT_EQ(r.agents[1].id, 8);
}

TEST(SolutionJson, ContentsAreNotChecked) {
  // Unknown task ids, mismatched lengths: the checker's business, not a parse error.
  const SolutionRecord r =
      io::parse_solution(doc(R"([{"id": 99, "path": [5, 5, 7], "times": []}])"), "s.json");
  EXPECT_EQ(r.agents[0].path.size(), 3u);
}

TEST(SolutionJson, OptionalMembersDefault) {
  const SolutionRecord r = io::parse_solution(doc(), "s.json");
  EXPECT_FALSE(r.bound.has_value());
  EXPECT_EQ(r.stats.runtime_s, 0.0);
  EXPECT_FALSE(r.stats.rounds.has_value());
  EXPECT_TRUE(r.options.empty());
}

TEST(SolutionJson, StructureAndTypeErrors) {
  EXPECT_EQ(error_of(R"({"format": "teamtask-instance/1"})"),
            "s.json: format: expected \"teamtask-solution/1\", got \"teamtask-instance/1\"");
  EXPECT_EQ(error_of(doc(R"([{"id": 0, "path": [1, "2"], "times": [1, 2]}])")),
            "s.json: agents[0].path[1]: expected an integer, got string");
  EXPECT_EQ(error_of(doc(R"([{"id": 0, "path": [1]}])")),
            "s.json: agents[0].times: expected an array of start times (field is missing)");
  EXPECT_EQ(error_of(doc(R"([{"id": 0, "path": [1], "times": [1], "cost": 3}])")),
            "s.json: agents[0].cost: expected one of the keys id, path, times, got unknown key "
            "\"cost\"");
  EXPECT_EQ(error_of(doc(R"({"id": 0})")),
            "s.json: agents: expected an array of agents, got object");
  EXPECT_EQ(error_of(R"({"format": "teamtask-solution/1", "instance": "i", "method": "m",
      "objective": 1, "agents": [], "status": "done"})"),
            "s.json: status: expected one of \"converged\", \"not_converged\", \"optimal\", "
            "\"feasible\", \"infeasible\", \"bound_only\", got \"done\"");
  EXPECT_EQ(error_of(doc(R"([])", R"(, "bound": "1")")),
            "s.json: bound: expected a number or null, got string");
  EXPECT_EQ(error_of(doc(R"([])", R"(, "stats": {"runtime_s": 1, "rounds": 2.5})")),
            "s.json: stats.rounds: expected an integer, got 2.5");
  EXPECT_EQ(error_of(doc(R"([])", R"(, "stats": {"messages": -1})")),
            "s.json: stats.messages: expected a non-negative integer or null, got -1");
  EXPECT_EQ(error_of(doc(R"([])", R"(, "stats": {"phase": "two"})")),
            "s.json: stats.phase: expected a number, got string");
  EXPECT_EQ(error_of(doc(R"([])", R"(, "options": {"seed": 1})")),
            "s.json: options.seed: expected a string, got number");
  EXPECT_EQ(error_of(doc(R"([])", R"(, "gap": 1)")).substr(0, 12), "s.json: gap:");
  EXPECT_EQ(error_of(R"({"format": "teamtask-solution/1", "instance": "i", "method": "m",
      "agents": [], "status": "optimal"})"),
            "s.json: objective: expected a number (field is missing)");
  EXPECT_EQ(error_of(R"({"format": "teamtask-solution/1",)").substr(0, 29),
            "s.json: invalid JSON at byte ");
}

TEST(SolutionJson, ExtensionMembersAreAccepted) {
  EXPECT_NO_THROW((void)io::parse_solution(doc(R"([])", R"(, "x-note": {"by": "me"})"), "s.json"));
}

}  // namespace
}  // namespace teamtask
