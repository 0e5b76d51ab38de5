// generate with moving targets (docs/instances.md, "Moving targets"): the
// static part is the instance without them, field for field in the written
// JSON; the moving part is reproducible, of the asked size and speed range.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <tuple>

#include "instances/generate.hpp"
#include "io/json_io.hpp"

namespace teamtask::instances {
namespace {

using nlohmann::json;

/// Velocity components lie on the 10^-3 m/s grid, so a speed is the drawn
/// one up to sqrt(2) * 0.0005 m/s.
constexpr double kSpeedGrid = 1e-3;

double speed(const Point& v) { return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z); }

int moving_count(const Problem& p) {
  int count = 0;
  for (int j = 0; j < p.num_tasks(); ++j) count += p.task(j).vel ? 1 : 0;
  return count;
}

/// The written instance without what moving targets may change: the name, the
/// generator's record of its options, and the tasks' vx, vy, vz.
json static_part(const Problem& p) {
  json doc = json::parse(io::problem_to_json(p));
  doc.erase("name");
  doc.erase("x-generator");
  for (json& t : doc.at("tasks")) {
    t.erase("vx");
    t.erase("vy");
    t.erase("vz");
  }
  return doc;
}

std::string family_profile_name(const ::testing::TestParamInfo<std::tuple<Family, Profile>>& param) {
  std::string name = std::string(to_string(std::get<0>(param.param))) +
                     (std::get<1>(param.param) == Profile::mit ? "_mit" : "_teamtask");
  for (char& c : name) c = c == '-' ? '_' : c;
  return name;
}

class EveryFamilyMoving : public ::testing::TestWithParam<std::tuple<Family, Profile>> {
 protected:
  GeneratorOptions options(double moving) const {
    const auto [family, profile] = GetParam();
    const int agents = 4;
    const int tasks = family == Family::tethered ? agents : 13;
    return {.family = family, .agents = agents, .tasks = tasks, .seed = 7, .profile = profile,
            .moving = moving};
  }
};

TEST_P(EveryFamilyMoving, StaticPartIsTheInstanceWithoutMovingTargets) {
  const Problem still = generate(options(0.0));
  for (const double fraction : {0.3, 0.5, 1.0}) {
    const Problem moving = generate(options(fraction));
    ASSERT_GT(moving_count(moving), 0);
    EXPECT_EQ(static_part(moving).dump(), static_part(still).dump()) << fraction;
  }
}

TEST_P(EveryFamilyMoving, FractionZeroIsTodaysInstance) {
  GeneratorOptions plain = options(0.0);
  EXPECT_EQ(io::problem_to_json(generate(plain)), io::problem_to_json(generate(options(0.0))));
  EXPECT_EQ(moving_count(generate(plain)), 0);
  EXPECT_EQ(json::parse(io::problem_to_json(generate(plain))).at("x-generator").count("moving"), 0u);
}

TEST_P(EveryFamilyMoving, IsByteReproducible) {
  EXPECT_EQ(io::problem_to_json(generate(options(0.5))), io::problem_to_json(generate(options(0.5))));
  GeneratorOptions other = options(0.5);
  other.seed = 8;
  EXPECT_NE(io::problem_to_json(generate(other)), io::problem_to_json(generate(options(0.5))));
}

TEST_P(EveryFamilyMoving, FractionOneMovesEveryTaskHorizontallyWithinTheDefaultRange) {
  const Problem p = generate(options(1.0));
  const SpeedRange range = default_target_speed(std::get<0>(GetParam()), std::get<1>(GetParam()));
  ASSERT_LT(range.hi, std::numeric_limits<double>::infinity());
  EXPECT_EQ(moving_count(p), p.num_tasks());
  for (int j = 0; j < p.num_tasks(); ++j) {
    const Point& v = *p.task(j).vel;
    EXPECT_EQ(v.z, 0.0);
    EXPECT_GE(speed(v), range.lo - kSpeedGrid) << j;
    EXPECT_LE(speed(v), range.hi + kSpeedGrid) << j;
    // The default range lies below every agent's speed: every pair keeps
    // its type compatibility (docs/spec.md §4 speed rule).
    for (int i = 0; i < p.num_agents(); ++i) EXPECT_GT(p.agent(i).velocity, range.hi) << i;
  }
  EXPECT_TRUE(p.has_moving_tasks());
}

INSTANTIATE_TEST_SUITE_P(
    Families, EveryFamilyMoving,
    ::testing::Combine(::testing::Values(Family::uniform, Family::clustered, Family::tight_windows,
                                         Family::heterogeneous, Family::return_deadline,
                                         Family::tethered),
                       ::testing::Values(Profile::teamtask, Profile::mit)),
    family_profile_name);

TEST(Moving, CountIsTheRoundedFraction) {
  GeneratorOptions o{.agents = 3, .tasks = 5, .moving = 0.5};
  EXPECT_EQ(moving_count(generate(o)), 3);  // round(2.5) = 3
  o.moving = 0.1;
  EXPECT_EQ(moving_count(generate(o)), 1);  // round(0.5) = 1
  o.moving = 0.09;
  EXPECT_EQ(moving_count(generate(o)), 0);  // round(0.45) = 0
  o.tasks = 12;
  o.moving = 0.5;
  EXPECT_EQ(moving_count(generate(o)), 6);
}

TEST(Moving, SpeedsLieInTheGivenRange) {
  const GeneratorOptions o{.agents = 3, .tasks = 200, .moving = 1.0,
                           .target_speed = SpeedRange{.lo = 30.0, .hi = 40.0}};
  const Problem p = generate(o);
  double slowest = 1e9;
  double fastest = 0.0;
  for (int j = 0; j < p.num_tasks(); ++j) {
    const double s = speed(*p.task(j).vel);
    slowest = std::min(slowest, s);
    fastest = std::max(fastest, s);
    EXPECT_GE(s, 30.0 - kSpeedGrid);
    EXPECT_LE(s, 40.0 + kSpeedGrid);
  }
  EXPECT_LT(slowest, 31.0);  // the range is used, not one value
  EXPECT_GT(fastest, 39.0);
  // Faster than some agents (20-50 m/s): those pairs become incompatible.
  bool some_incompatible = false;
  for (int i = 0; i < p.num_agents(); ++i) {
    for (int j = 0; j < p.num_tasks(); ++j) some_incompatible |= !p.compatible(i, j);
  }
  EXPECT_TRUE(some_incompatible);
}

TEST(Moving, DirectionsCoverTheCircle) {
  const Problem p = generate({.agents = 2, .tasks = 400, .moving = 1.0});
  int quadrant[4] = {0, 0, 0, 0};
  for (int j = 0; j < p.num_tasks(); ++j) {
    const Point& v = *p.task(j).vel;
    ++quadrant[(v.x >= 0.0 ? 0 : 1) + (v.y >= 0.0 ? 0 : 2)];
  }
  for (const int n : quadrant) EXPECT_GT(n, 60);  // 100 expected per quadrant
}

TEST(Moving, ZeroSpeedGivesZeroVelocities) {
  const Problem p = generate({.agents = 2, .tasks = 6, .moving = 1.0,
                              .target_speed = SpeedRange{.lo = 0.0, .hi = 0.0}});
  EXPECT_EQ(moving_count(p), 6);
  for (int j = 0; j < p.num_tasks(); ++j) {
    const Point& v = *p.task(j).vel;
    EXPECT_EQ(v.x, 0.0);
    EXPECT_FALSE(std::signbit(v.x));
    EXPECT_EQ(v.y, 0.0);
    EXPECT_FALSE(std::signbit(v.y));
  }
  EXPECT_FALSE(p.has_moving_tasks());  // (0, 0, 0) is static (docs/spec.md §4)
}

TEST(Moving, NameShowsTheFractionAndANonDefaultRange) {
  EXPECT_EQ(generate({.agents = 2, .tasks = 4, .seed = 3, .moving = 0.5}).name(),
            "uniform-a2-t4-s3-mv0.5");
  EXPECT_EQ(generate({.agents = 2, .tasks = 4, .seed = 3, .moving = 1.0,
                      .target_speed = SpeedRange{.lo = 1.5, .hi = 4.0}})
                .name(),
            "uniform-a2-t4-s3-mv1-ts1.5-4");
  const SpeedRange standard = default_target_speed(Family::uniform, Profile::teamtask);
  EXPECT_EQ(generate({.agents = 2, .tasks = 4, .seed = 3, .moving = 1.0, .target_speed = standard})
                .name(),
            "uniform-a2-t4-s3-mv1");
  const json record = json::parse(io::problem_to_json(
      generate({.agents = 2, .tasks = 4, .seed = 3, .moving = 0.5})))["x-generator"];
  EXPECT_EQ(record.at("moving"), 0.5);
  EXPECT_EQ(record.at("target_speed"), json::array({standard.lo, standard.hi}));
}

bool mentions(const std::vector<std::string>& problems, const std::string& word) {
  for (const auto& p : problems) {
    if (p.find(word) != std::string::npos) return true;
  }
  return false;
}

TEST(Moving, ValidateRejectsBadValues) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const double bad : {-0.1, 1.5, nan, inf}) {
    const auto problems = GeneratorOptions{.moving = bad}.validate();
    ASSERT_EQ(problems.size(), 1u) << bad;
    EXPECT_TRUE(mentions(problems, "moving: expected a fraction")) << bad;
  }
  for (const SpeedRange bad : {SpeedRange{-1.0, 2.0}, SpeedRange{3.0, 2.0}, SpeedRange{nan, 2.0},
                               SpeedRange{1.0, inf}, SpeedRange{1.0, 2e9}}) {
    const auto problems = GeneratorOptions{.moving = 0.5, .target_speed = bad}.validate();
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_TRUE(mentions(problems, "target_speed: expected"));
  }
  EXPECT_TRUE(mentions(GeneratorOptions{.target_speed = SpeedRange{1.0, 2.0}}.validate(),
                       "only meaningful"));
  GeneratorOptions rounded{.moving = 0.5};
  rounded.distance.round = Rounding::floor;
  EXPECT_TRUE(mentions(rounded.validate(), "moving: distance rounding"));
  EXPECT_THROW(generate(rounded), std::invalid_argument);
  const GeneratorOptions zero_speed{.moving = 1.0, .target_speed = SpeedRange{0.0, 0.0}};
  EXPECT_TRUE(zero_speed.validate().empty());
}

}  // namespace
}  // namespace teamtask::instances
