// The campaign config's `moving` block (docs/campaign.md): parsed into the
// instance block, expanded into instances with the asked moving fractions,
// bad values refused naming the file and the JSON path; the default preset
// has moving instances.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "cli/campaign/config.hpp"
#include "cli/campaign/jobs.hpp"
#include "io/json_io.hpp"
#include "model/error.hpp"

namespace teamtask::cli::campaign {
namespace {

using ::testing::HasSubstr;

std::string campaign(const std::string& block_extra) {
  return R"({"format": "teamtask-campaign/1", "name": "m",
             "instances": [{"family": ["uniform", "clustered"], "agents": 2, "tasks": 6,
                            "max_bundle": 2, "seeds": [1, 2])" +
         block_extra + R"(}],
             "methods": [{"method": "sga"}]})";
}

int moving_tasks(const Problem& p) {
  int n = 0;
  for (int j = 0; j < p.num_tasks(); ++j) n += p.moves(j) ? 1 : 0;
  return n;
}

TEST(CampaignMoving, BlockGivesOneInstancePerFraction) {
  const Config config =
      parse_config(campaign(R"(, "moving": {"fraction": [0, 0.5], "target_speed": [1, 3]})"), "c.json");
  ASSERT_EQ(config.blocks.size(), 2u);
  EXPECT_EQ(config.blocks[0].moving, (std::vector<double>{0.0, 0.5}));
  ASSERT_TRUE(config.blocks[0].target_speed.has_value());
  EXPECT_EQ(*config.blocks[0].target_speed, (instances::SpeedRange{.lo = 1.0, .hi = 3.0}));
  const std::vector<InstanceEntry> entries = expand_instances(config, "out");
  ASSERT_EQ(entries.size(), 8u);  // 2 families x 2 fractions x 2 seeds
  const std::vector<InstanceEntry> still = expand_instances(parse_config(campaign(""), "c.json"), "out");
  ASSERT_EQ(still.size(), 4u);
  int moving = 0;
  for (const InstanceEntry& e : entries) {
    EXPECT_EQ(e.moving_tasks, moving_tasks(e.problem)) << e.name;
    if (e.moving_tasks == 0) {
      // The static instances are those of the block without `moving`.
      const bool found = std::any_of(still.begin(), still.end(), [&](const InstanceEntry& s) {
        return s.name == e.name && io::problem_to_json(s.problem) == io::problem_to_json(e.problem);
      });
      EXPECT_TRUE(found) << e.name;
      continue;
    }
    ++moving;
    EXPECT_EQ(e.moving_tasks, 3) << e.name;
    EXPECT_THAT(e.name, HasSubstr("-mv0.5-ts1-3-L2-constant-full"));
    for (int j = 0; j < e.problem.num_tasks(); ++j) {
      if (!e.problem.moves(j)) continue;
      const double s = e.problem.task_speed(j);
      EXPECT_GE(s, 1.0 - 1e-3);
      EXPECT_LE(s, 3.0 + 1e-3);
    }
  }
  EXPECT_EQ(moving, 4);
}

TEST(CampaignMoving, SingleFractionAndDefaultSpeed) {
  const Config config = parse_config(campaign(R"(, "moving": {"fraction": 1})"), "c.json");
  EXPECT_EQ(config.blocks[0].moving, (std::vector<double>{1.0}));
  EXPECT_FALSE(config.blocks[0].target_speed.has_value());
  for (const InstanceEntry& e : expand_instances(config, "out")) {
    EXPECT_EQ(e.moving_tasks, 6) << e.name;
    EXPECT_THAT(e.name, HasSubstr("-mv1-L2"));
  }
}

TEST(CampaignMoving, BadBlocksNameTheFileAndThePath) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"(, "moving": 0.5)", "c.json: instances[0].moving: expected an object"},
      {R"(, "moving": {"target_speed": [1, 2]})", "c.json: instances[0].moving.fraction: expected a value"},
      {R"(, "moving": {"fraction": [0, 1.5]})",
       "c.json: instances[0].moving.fraction[1]: expected a fraction of moving tasks in [0, 1], got 1.5"},
      {R"(, "moving": {"fraction": "half"})", "c.json: instances[0].moving.fraction: expected a fraction"},
      {R"(, "moving": {"fraction": []})", "c.json: instances[0].moving.fraction: expected a fraction or a non-empty list"},
      {R"(, "moving": {"fraction": 0.5, "speed": [1, 2]})",
       "c.json: instances[0].moving.speed: expected fraction or target_speed (unknown key)"},
      {R"(, "moving": {"fraction": 0.5, "target_speed": [3, 1]})",
       "c.json: instances[0].moving.target_speed: expected [LO, HI]"},
      {R"(, "moving": {"fraction": 0.5, "target_speed": [-1, 1]})",
       "c.json: instances[0].moving.target_speed: expected [LO, HI]"},
      {R"(, "moving": {"fraction": 0.5, "target_speed": 2})",
       "c.json: instances[0].moving.target_speed: expected [LO, HI]"},
      {R"(, "moving": {"fraction": 0, "target_speed": [1, 2]})",
       "c.json: instances[0].moving.target_speed: expected no target_speed"},
  };
  for (const auto& [extra, message] : cases) {
    try {
      parse_config(campaign(extra), "c.json");
      ADD_FAILURE() << "accepted " << extra;
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr(message)) << extra;
    }
  }
}

TEST(CampaignMoving, WhenMovingSelectsStaticOrMovingInstances) {
  const std::string text = R"({"format": "teamtask-campaign/1",
      "instances": [{"family": "uniform", "agents": 2, "tasks": 4, "seeds": 1,
                     "moving": {"fraction": [0, 0.5]}}],
      "methods": [{"method": "sga"}, {"method": "cbba", "when": {"moving": false}},
                  {"method": "cnp", "when": {"moving": true}}]})";
  const Config config = parse_config(text, "c.json");
  const std::vector<InstanceEntry> instances = expand_instances(config, "out");
  std::vector<std::string> skipped;
  const std::vector<MethodEntry> methods = resolve_methods(config, false, skipped);
  std::multiset<std::string> pairs;
  for (const Job& job : expand_jobs(instances, methods, "out")) {
    pairs.insert(methods[job.method].spec.method + (instances[job.instance].moving_tasks > 0 ? "/moving" : "/static"));
  }
  EXPECT_EQ(pairs, (std::multiset<std::string>{"sga/static", "sga/moving", "cbba/static", "cnp/moving"}));
  try {
    parse_config(R"({"format": "teamtask-campaign/1", "instances": [{"family": "uniform", "agents": 2,
        "tasks": 4, "seeds": 1}], "methods": [{"method": "sga", "when": {"moving": "yes"}}]})", "c.json");
    ADD_FAILURE() << "accepted when.moving \"yes\"";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("c.json: methods[0].when.moving: expected true"));
  }
}

TEST(CampaignMoving, DefaultPresetHasAFewMovingInstances) {
  const Config config = preset("default");
  const std::vector<InstanceEntry> instances = expand_instances(config, "unused");
  std::vector<std::string> skipped;
  const std::vector<MethodEntry> methods = resolve_methods(config, true, skipped);
  const std::vector<Job> jobs = expand_jobs(instances, methods, "unused");
  std::size_t moving_jobs = 0;
  std::set<std::string> families;
  for (const Job& job : jobs) {
    const InstanceEntry& e = instances[job.instance];
    if (e.moving_tasks == 0) continue;
    ++moving_jobs;
    families.insert(e.family);
    EXPECT_EQ(2 * e.moving_tasks, e.problem.num_tasks()) << e.name;  // 50 % moving
    EXPECT_EQ(e.problem.fuel_model(), FuelModel::constant) << e.name;
  }
  EXPECT_EQ(families, (std::set<std::string>{"uniform", "clustered"}));
  std::set<std::string> methods_on_moving;
  for (const Job& job : jobs) {
    if (instances[job.instance].moving_tasks > 0) methods_on_moving.insert(methods[job.method].spec.method);
  }
  for (const char* m : {"sga", "cbba", "cnp", "exact"}) EXPECT_EQ(methods_on_moving.count(m), 1u) << m;
  // A small addition: at most a tenth of the campaign's jobs.
  EXPECT_GT(moving_jobs, 0u);
  EXPECT_LE(10 * moving_jobs, jobs.size());
}

}  // namespace
}  // namespace teamtask::cli::campaign
