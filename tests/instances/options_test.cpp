// GeneratorOptions::validate: one test per rule, and all problems at once.
#include <gtest/gtest.h>

#include <stdexcept>

#include "instances/generate.hpp"

namespace teamtask::instances {
namespace {

bool mentions(const std::vector<std::string>& problems, const std::string& word) {
  for (const auto& p : problems) {
    if (p.find(word) != std::string::npos) return true;
  }
  return false;
}

TEST(GeneratorOptions, DefaultsAreValid) { EXPECT_TRUE(GeneratorOptions{}.validate().empty()); }

TEST(GeneratorOptions, NeedsAtLeastOneAgent) {
  const auto problems = GeneratorOptions{.agents = 0}.validate();
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_TRUE(mentions(problems, "agents"));
}

TEST(GeneratorOptions, NeedsNonNegativeTasks) {
  EXPECT_TRUE(mentions(GeneratorOptions{.tasks = -1}.validate(), "tasks"));
  EXPECT_TRUE(GeneratorOptions{.tasks = 0}.validate().empty());
}

TEST(GeneratorOptions, NeedsMaxBundleAtLeastOne) {
  EXPECT_TRUE(mentions(GeneratorOptions{.max_bundle = 0}.validate(), "max_bundle"));
}

TEST(GeneratorOptions, RangeNetworkNeedsPositiveRange) {
  const GeneratorOptions zero{.network = NetworkShape::range, .range = 0.0};
  EXPECT_TRUE(mentions(zero.validate(), "range"));
  const GeneratorOptions ok{.network = NetworkShape::range, .range = 500.0};
  EXPECT_TRUE(ok.validate().empty());
}

TEST(GeneratorOptions, TetheredNeedsAsManyTasksAsAgents) {
  const GeneratorOptions o{.family = Family::tethered, .agents = 7, .tasks = 6};
  EXPECT_TRUE(mentions(o.validate(), "must equal agents"));
  const GeneratorOptions same{.family = Family::tethered, .agents = 7, .tasks = 7};
  EXPECT_TRUE(same.validate().empty());
}

TEST(GeneratorOptions, TetheredNeedsBundleOfOne) {
  const GeneratorOptions o{.family = Family::tethered, .agents = 3, .tasks = 3, .max_bundle = 2};
  EXPECT_TRUE(mentions(o.validate(), "L_t = 1"));
  const GeneratorOptions one{.family = Family::tethered, .agents = 3, .tasks = 3, .max_bundle = 1};
  EXPECT_TRUE(one.validate().empty());
}

TEST(GeneratorOptions, ReportsEveryProblemAtOnce) {
  const GeneratorOptions o{.agents = 0, .tasks = -1, .max_bundle = 0,
                           .network = NetworkShape::range, .range = -1.0};
  EXPECT_EQ(o.validate().size(), 4u);
}

TEST(GeneratorOptions, GenerateThrowsOnInvalidOptions) {
  EXPECT_THROW(generate(GeneratorOptions{.agents = 0}), std::invalid_argument);
}

TEST(Names, FamiliesAndShapesRoundTrip) {
  for (const std::string& name : family_names()) {
    const auto f = parse_family(name);
    ASSERT_TRUE(f.has_value()) << name;
    EXPECT_EQ(to_string(*f), name);
  }
  EXPECT_EQ(family_names().size(), 6u);
  EXPECT_EQ(parse_family("return"), Family::return_deadline);
  EXPECT_EQ(parse_family("tight-windows"), Family::tight_windows);
  EXPECT_FALSE(parse_family("Uniform").has_value());
  for (const char* s : {"full", "range", "line", "ring", "star", "tree"}) {
    const auto shape = parse_network_shape(s);
    ASSERT_TRUE(shape.has_value()) << s;
    EXPECT_STREQ(to_string(*shape), s);
  }
  EXPECT_FALSE(parse_network_shape("mesh").has_value());
}

}  // namespace
}  // namespace teamtask::instances
