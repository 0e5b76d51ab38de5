// The library API (docs/api.md): the CLI's instances, messages and campaign
// files from plain function calls.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <teamtask/teamtask.hpp>

namespace teamtask {
namespace {

using ::testing::HasSubstr;

std::string error_of(const auto& call) {
  try {
    call();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

std::filesystem::path temp_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   (name + "-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "-" +
                    std::to_string(reinterpret_cast<std::uintptr_t>(&name)));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(Api, GenerateTakesTheCliFlagsAsParameters) {
  const Problem p = api::generate("clustered", 4, 11, 9, {{"network", "ring"}, {"max_bundle", "3"}});
  instances::GeneratorOptions o;
  o.family = instances::Family::clustered;
  o.agents = 4;
  o.tasks = 11;
  o.seed = 9;
  o.max_bundle = 3;
  o.network = instances::NetworkShape::ring;
  EXPECT_EQ(io::problem_to_json(p), io::problem_to_json(instances::generate(o)));
  EXPECT_EQ(p.max_bundle(), 3);
}

TEST(Api, GenerateErrorsNameTheFlag) {
  EXPECT_EQ(error_of([] { api::generate("nope", 2, 3); }), "--family: expected one of the families, got 'nope'");
  EXPECT_THAT(error_of([] { api::generate("uniform", 2, 3, 1, {{"network", "mesh"}}); }),
              HasSubstr("--network: expected full, line, ring, star, tree or range:R, got 'mesh'"));
  EXPECT_THAT(error_of([] { api::generate("uniform", 2, 3, 1, {{"max-bundle", "x"}}); }),
              HasSubstr("--max-bundle: expected an integer"));
  EXPECT_THAT(error_of([] { api::generate("uniform", 2, 3, 1, {{"colour", "red"}}); }),
              HasSubstr("unknown parameter 'colour'"));
}

TEST(Api, SolveWriteReadVerify) {
  const auto dir = temp_dir("teamtask-api-solve");
  const Problem p = api::generate("uniform", 3, 9, 2);
  api::write_problem(p, (dir / "inst.json").string());
  const Problem back = io::read_problem((dir / "inst.json").string());
  for (const char* method : {"sga", "cbba", "exact"}) {
    const Solution s = methods::solve(back, method, {}, {.instance_file = (dir / "inst.json").string()});
    EXPECT_EQ(s.method, method);
    const verify::CheckReport report = api::verify(back, s);
    EXPECT_TRUE(report.ok()) << method << ": " << (report.violation ? report.violation->message : "");
    EXPECT_NEAR(report.objective, s.objective, 1e-6 * std::max(1.0, s.objective)) << method;
    const std::string file = (dir / (std::string(method) + ".json")).string();
    api::write_solution(back, s, file);
    SolutionRecord record = io::read_solution(file);
    EXPECT_TRUE(api::verify(back, record).ok()) << method;
    record.objective += 1.0;
    const verify::CheckReport tampered = api::verify(back, record);
    ASSERT_FALSE(tampered.ok());
    EXPECT_EQ(tampered.violation->kind, verify::ViolationKind::objective_mismatch);
  }
  std::filesystem::remove_all(dir);
}

TEST(Api, UnknownMethodAndOptionAreInputErrors) {
  const Problem p = api::generate("uniform", 2, 3);
  EXPECT_THAT(error_of([&] { methods::solve(p, "nope", {}); }), HasSubstr("'nope'"));
  EXPECT_THAT(error_of([&] { methods::solve(p, "sga", {{"colour", "red"}}); }), HasSubstr("colour"));
  EXPECT_TRUE(methods::has("cbba"));
  EXPECT_FALSE(methods::has("nope"));
  bool listed = false;
  for (const methods::MethodInfo& m : methods::list()) listed = listed || m.name == "sga";
  EXPECT_TRUE(listed);
}

TEST(Api, StopSetBeforeTheSolveInterruptsIt) {
  const Problem p = api::generate("uniform", 2, 3);
  const std::atomic<bool> stop{true};
  EXPECT_THROW(methods::solve(p, "sga", {}, {.instance_file = "", .stop = &stop}), Interrupted);
}

TEST(Api, CampaignWritesTheCliFiles) {
  const auto dir = temp_dir("teamtask-api-campaign");
  const std::string config = R"({"format": "teamtask-campaign/1", "name": "api",
    "instances": [{"family": "uniform", "agents": 3, "tasks": 6, "seeds": [1, 2]}],
    "methods": [{"method": "sga"}, {"method": "exact"}]})";
  const api::CampaignResult r = api::run_campaign_text(config, "api.json", dir.string(), 2);
  EXPECT_TRUE(r.ok()) << r.failed << " failed";
  EXPECT_EQ(r.results_csv, (dir / "results.csv").string());
  std::ifstream in(r.results_csv);
  std::stringstream text;
  text << in.rdbuf();
  std::size_t lines = 0;
  for (const char c : text.str()) lines += c == '\n';
  EXPECT_EQ(lines, 5u);  // header + 2 instances x 2 methods
  EXPECT_TRUE(std::filesystem::exists(dir / "campaign.json"));
  // A bad config: the CLI's message, nothing run.
  EXPECT_THAT(error_of([&] { api::run_campaign_text("{}", "bad.json", (dir / "bad").string()); }),
              HasSubstr("bad.json"));
  EXPECT_THAT(error_of([&] { api::run_campaign("no-such-file.json", (dir / "bad").string()); }),
              HasSubstr("no-such-file.json"));
  std::filesystem::remove_all(dir);
}

TEST(Api, VersionIsTheProjectVersion) {
  EXPECT_STREQ(api::version(), kVersion);
  EXPECT_EQ(std::string(kVersion), std::to_string(kVersionMajor) + "." + std::to_string(kVersionMinor) + "." +
                                       std::to_string(kVersionPatch));
}

}  // namespace
}  // namespace teamtask
