// Hostile input found by fuzzing (docs/formats.md, "Limits"): deep nesting,
// numbers that overflow or exceed the magnitude limits, keys that would break
// or flood a one-line message. Each gives one InputError naming the file and
// the place, never a crash.

#include <gtest/gtest.h>

#include <string>

#include "io/json_io.hpp"
#include "model/error.hpp"
#include "model/problem.hpp"

namespace teamtask {
namespace {

std::string problem_error(const std::string& text) {
  try {
    (void)io::parse_problem(text, "x.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string solution_error(const std::string& text) {
  try {
    (void)io::parse_solution(text, "s.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

const std::string kAgent = R"({"id": 0, "type": "quad", "avail": 0, "x": 0, "y": 0, "z": 0,
    "velocity": 10, "fuel": 0.01})";
const std::string kTask = R"({"id": 0, "type": "track", "value": 100, "start": 0, "end": 300,
    "duration": 10, "x": 5, "y": 5, "z": 0, "discount": 0.01})";

std::string doc(const std::string& extra = "", const std::string& agent = kAgent,
                const std::string& task = kTask) {
  return R"({"format": "teamtask-instance/1", "name": "one", "max_bundle": 2,
             "fuel_model": "constant", "agents": [)" +
         agent + R"(], "tasks": [)" + task + "]" + extra + "}";
}

// `base` with the first occurrence of `from` replaced by `to`.
std::string with(std::string base, const std::string& from, const std::string& to) {
  const auto at = base.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return base.replace(at, from.size(), to);
}

TEST(HostileInput, DeepNestingIsRefusedWithItsByte) {
  // 70,000 levels crashed solve and verify (stack overflow) before the limit.
  const std::string deep(70000, '[');
  EXPECT_EQ(problem_error(deep),
            "x.json: invalid JSON at byte 65: expected at most 64 nested arrays and objects "
            "(line 1, column 65)");
  EXPECT_EQ(solution_error(deep),
            "s.json: invalid JSON at byte 65: expected at most 64 nested arrays and objects "
            "(line 1, column 65)");
  // Brackets inside strings do not count; 64 levels are fine.
  EXPECT_EQ(problem_error(doc(R"(, "x-text": ")" + std::string(100, '[') + "\"")), "(no error)");
  const std::string levels63 = std::string(63, '[') + std::string(63, ']');
  EXPECT_EQ(problem_error(doc(", \"x-deep\": " + levels63)), "(no error)");
  const std::string levels64 = std::string(64, '[') + std::string(64, ']');
  const std::string too_deep = doc(", \"x-deep\": " + levels64);
  EXPECT_NE(problem_error(too_deep).find("expected at most 64 nested arrays and objects"),
            std::string::npos);
}

TEST(HostileInput, NumberOverflowNamesByteLineAndColumn) {
  EXPECT_EQ(problem_error("{\"format\":\n  1e999}"),
            "x.json: invalid JSON at byte 18: number overflow parsing '1e999' (line 2, column 7)");
  EXPECT_EQ(solution_error("[-1e400]"),
            "s.json: invalid JSON at byte 7: number overflow parsing '-1e400' (line 1, column 7)");
}

TEST(HostileInput, KeysAreEscapedAndTruncatedInMessages) {
  const std::string msg = problem_error(doc(R"(, "a\"b\nc": 1)"));
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  EXPECT_EQ(msg.rfind("x.json: $[\"a\\\"b\\nc\"]: expected one of the keys", 0), 0u) << msg;
  EXPECT_NE(msg.find("got unknown key \"a\\\"b\\nc\""), std::string::npos) << msg;

  const std::string huge(10'000'000, 'k');
  const std::string flood = problem_error(doc(", \"" + huge + "\": 1"));
  EXPECT_LT(flood.size(), 600u);
  EXPECT_NE(flood.find("$[\"" + std::string(64, 'k') + "...\"]"), std::string::npos);

  // A compatibility key with a space and a control character.
  const std::string compat =
      problem_error(doc(R"(, "compatibility": {"my\u0001quad": ["track", 5]})"));
  EXPECT_EQ(compat, "x.json: compatibility[\"my\\u0001quad\"][1]: expected a string, got number");
}

TEST(HostileInput, MagnitudesBeyondTheLimitsAreRefused) {
  struct Case {
    std::string text;
    std::string message;
  };
  const std::string big = "1e25";
  const std::vector<Case> cases{
      {doc("", with(kAgent, "\"x\": 0", "\"x\": " + big)),
       "x.json: agents[0].x: expected a coordinate between -1e9 and 1e9, got 1e25"},
      {doc("", with(kAgent, "\"avail\": 0", "\"avail\": -" + big)),
       "x.json: agents[0].avail: expected a time between -1e9 and 1e9, got -1e25"},
      {doc("", with(kAgent, "\"velocity\": 10", "\"velocity\": " + big)),
       "x.json: agents[0].velocity: expected a velocity between 1e-6 and 1e9, got 1e25"},
      {doc("", with(kAgent, "\"velocity\": 10", "\"velocity\": 1e-300")),
       "x.json: agents[0].velocity: expected a velocity between 1e-6 and 1e9, got 1e-300"},
      {doc("", with(kAgent, "\"fuel\": 0.01", "\"fuel\": " + big)),
       "x.json: agents[0].fuel: expected a fuel cost between 0 and 1000, got 1e25"},
      {doc("", with(kAgent, "\"fuel\": 0.01", "\"fuel\": 0.01, \"return_by\": " + big)),
       "x.json: agents[0].return_by: expected a time between -1e9 and 1e9, got 1e25"},
      {doc("", with(kAgent, "\"fuel\": 0.01",
                    "\"fuel\": 0.01, \"return_to\": {\"x\": 0, \"y\": " + big + ", \"z\": 0}")),
       "x.json: agents[0].return_to.y: expected a coordinate between -1e9 and 1e9, got 1e25"},
      {doc("", kAgent, with(kTask, "\"value\": 100", "\"value\": " + big)),
       "x.json: tasks[0].value: expected a value between 0 and 1e9, got 1e25"},
      {doc("", kAgent, with(kTask, "\"start\": 0", "\"start\": -" + big)),
       "x.json: tasks[0].start: expected a time between -1e9 and 1e9, got -1e25"},
      {doc("", kAgent, with(kTask, "\"end\": 300", "\"end\": " + big)),
       "x.json: tasks[0].end: expected a time between -1e9 and 1e9, got 1e25"},
      {doc("", kAgent, with(kTask, "\"duration\": 10", "\"duration\": " + big)),
       "x.json: tasks[0].duration: expected a duration between 0 and 1e9, got 1e25"},
      {doc("", kAgent, with(kTask, "\"z\": 0", "\"z\": " + big)),
       "x.json: tasks[0].z: expected a coordinate between -1e9 and 1e9, got 1e25"},
      {doc("", kAgent, with(kTask, "\"discount\": 0.01", "\"discount\": " + big)),
       "x.json: tasks[0].discount: expected a discount between 0 and 1000, got 1e25"},
      {doc("", kAgent,
           with(kTask, "\"discount\": 0.01", "\"discount\": 0.01, \"vx\": 0, \"vy\": " + big + ", \"vz\": 0")),
       "x.json: tasks[0].vy: expected a velocity between -1e9 and 1e9, got 1e25"},
      {doc("", kAgent,
           with(kTask, "\"discount\": 0.01", R"("discount": 0.01, "score": {"kind": "linear", "slope": 1e25})")),
       "x.json: tasks[0].score.slope: expected a slope between -1e9 and 1e9, got 1e25"},
      {doc("", kAgent,
           with(kTask, "\"discount\": 0.01", R"("discount": 0.01, "score": {"kind": "linear", "slope": -1e7})")),
       "x.json: tasks[0].score.slope: expected the reward at the window's end, value - slope * "
       "(end - start), <= 1e9, got 3e9"},
      {doc("", kAgent,
           with(kTask, "\"discount\": 0.01",
                R"("discount": 0.01, "score": {"kind": "revisit", "peaks": [{"time": 1e25, "width": 1}]})")),
       "x.json: tasks[0].score.peaks[0].time: expected a time between -1e9 and 1e9, got 1e25"},
      {doc("", kAgent,
           with(kTask, "\"discount\": 0.01",
                R"("discount": 0.01, "score": {"kind": "revisit", "peaks": [{"time": 0, "width": 1e25}]})")),
       "x.json: tasks[0].score.peaks[0].width: expected a width between 0 and 1e9, got 1e25"},
      {doc("", kAgent,
           with(kTask, "\"discount\": 0.01",
                R"("discount": 0.01, "score": {"kind": "revisit", "peaks": [{"time": 0, "width": 1, "weight": 1e25}]})")),
       "x.json: tasks[0].score.peaks[0].weight: expected a weight between 0 and 1e9, got 1e25"},
      {doc("", kAgent,
           with(kTask, "\"discount\": 0.01",
                R"("discount": 0.01, "score": {"kind": "revisit", "peaks": [{"time": 0, "width": 1, "weight": 9e6}, {"time": 0, "width": 1, "weight": 2e6}]})")),
       "x.json: tasks[0].score.peaks[1].weight: expected value * (sum of the weights) <= 1e9, "
       "got 1.1e9"},
      {doc("", kAgent,
           with(kTask, "\"discount\": 0.01", R"("discount": 0.01, "score": {"kind": "piecewise", "points": [[0, 1e25]]})")),
       "x.json: tasks[0].score.points[0][1]: expected a reward between 0 and 1e9, got 1e25"},
      {doc("", kAgent,
           with(kTask, "\"discount\": 0.01", R"("discount": 0.01, "score": {"kind": "piecewise", "points": [[-1e25, 1]]})")),
       "x.json: tasks[0].score.points[0][0]: expected a time between -1e9 and 1e9, got -1e25"},
  };
  for (const Case& c : cases) EXPECT_EQ(problem_error(c.text), c.message);
}

TEST(HostileInput, TheLimitsThemselvesAreAccepted) {
  const std::string agent = R"({"id": 0, "type": "quad", "avail": -1e9, "x": 1e9, "y": -1e9,
      "z": 1e9, "velocity": 1e-6, "fuel": 1000, "return_by": 1e9,
      "return_to": {"x": -1e9, "y": 1e9, "z": -1e9}})";
  const std::string task = R"({"id": 0, "type": "track", "value": 1e9, "start": -1e9, "end": 1e9,
      "duration": 1e9, "x": -1e9, "y": 1e9, "z": -1e9, "discount": 1000,
      "vx": 1e9, "vy": -1e9, "vz": 0})";
  EXPECT_EQ(problem_error(doc("", agent, task)), "(no error)");
  EXPECT_EQ(limits::kCoordinate, 1e9);
}

}  // namespace
}  // namespace teamtask
