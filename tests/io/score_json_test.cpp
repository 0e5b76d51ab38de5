// The optional task "score" object (docs/formats.md) and the solution's
// "x-insertions" extension: exact round trips and the documented messages.

#include <gtest/gtest.h>

#include "data_equal.hpp"
#include "instances/generate.hpp"
#include "io/json_io.hpp"
#include "model/error.hpp"

namespace teamtask {
namespace {

std::string error_of(const std::string& task_score) {
  const std::string text = R"({"format": "teamtask-instance/1", "name": "one", "max_bundle": 1,
    "fuel_model": "constant", "agents": [{"id": 0, "type": "q", "avail": 0, "x": 0, "y": 0, "z": 0,
    "velocity": 1, "fuel": 0}], "tasks": [{"id": 0, "type": "t", "value": 1, "start": 0, "end": 9,
    "duration": 0, "x": 0, "y": 0, "z": 0, "discount": 0, "score": )" + task_score + "}]}";
  try {
    (void)io::parse_problem(text, "x.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ScoreJson, EveryModeRoundTripsExactly) {
  for (const std::string& name : instances::score_mode_names()) {
    SCOPED_TRACE(name);
    const Problem p = instances::generate({.agents = 3, .tasks = 12, .seed = 4,
                                           .score = *instances::parse_score_mode(name)});
    const std::string text = io::problem_to_json(p);
    const Problem back = io::parse_problem(text, "x.json");
    test::expect_same_data(p.data(), back.data());
    EXPECT_EQ(io::problem_to_json(back), text);
    EXPECT_EQ(text.find("\"score\"") != std::string::npos, name != "exponential");
  }
}

TEST(ScoreJson, MessagesNameTheField) {
  EXPECT_EQ(error_of(R"({"kind": "linear", "slope": 1})"), "(no error)");
  EXPECT_EQ(error_of(R"({"kind": "linear"})"), "x.json: tasks[0].score.slope: expected a number (field is missing)");
  EXPECT_EQ(error_of(R"("fast")").substr(0, 26), "x.json: tasks[0].score: ex");
  EXPECT_EQ(error_of(R"({"kind": "piecewise", "points": [[1, 2, 3]]})"),
            "x.json: tasks[0].score.points[0]: expected a pair [time, reward], got an array of 3");
  EXPECT_EQ(error_of(R"({"kind": "revisit", "peaks": [{"time": 1}]})"),
            "x.json: tasks[0].score.peaks[0].width: expected a number (field is missing)");
  EXPECT_EQ(error_of(R"({"kind": "revisit", "peaks": []})"),
            "x.json: tasks[0].score.peaks: expected at least one peak");
}

TEST(InsertionsJson, RoundTripExactly) {
  SolutionRecord r{.instance = "i", .method = "sga"};
  r.agents = {{.id = 3, .path = {7}, .times = {12.5}}};
  r.insertions = {{.agent = 3, .task = 7, .lo = 10.0, .hi = 20.25, .time = 12.5, .reward = 0.1 + 0.2}};
  const SolutionRecord back = io::parse_solution(io::solution_to_json(r), "s.json");
  test::expect_same_record(r, back);
}

}  // namespace
}  // namespace teamtask
