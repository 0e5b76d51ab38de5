// A compatibility table may list task types no task has (docs/spec.md §1):
// such an instance is accepted, the unused type enables nothing, and only a
// type that looks like a misspelling of a used one draws a warning.

#include "model/compatibility_check.hpp"

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

namespace teamtask {
namespace {

Problem fleet_problem(const std::map<std::string, std::vector<std::string>>& table) {
  Problem::Data d;
  d.name = "fleet";
  d.max_bundle = 2;
  d.agents.push_back({.id = 0, .type = "quad", .velocity = 10.0});
  d.agents.push_back({.id = 1, .type = "car", .velocity = 5.0});
  d.tasks.push_back({.id = 0, .type = "track", .value = 10.0, .end = 100.0});
  d.tasks.push_back({.id = 1, .type = "rescue", .value = 10.0, .end = 100.0});
  d.compatibility = table;
  return Problem(std::move(d));
}

TEST(EditDistance, CountsInsertionsDeletionsSubstitutionsAndTranspositions) {
  EXPECT_EQ(edit_distance("rescue", "rescue"), 0);
  EXPECT_EQ(edit_distance("rescue", "Rescue"), 0);  // case-insensitive
  EXPECT_EQ(edit_distance("rescu", "rescue"), 1);
  EXPECT_EQ(edit_distance("rescuee", "rescue"), 1);
  EXPECT_EQ(edit_distance("rescie", "rescue"), 1);
  EXPECT_EQ(edit_distance("rescue", "resuce"), 1);  // adjacent transposition
  EXPECT_EQ(edit_distance("", "abc"), 3);
  EXPECT_EQ(edit_distance("deliver", "rescue"), 5);  // d>r, l>s, i>c, v>u, -r
}

TEST(EditDistance, MisspellingNeedsACloseNameAndMostCharactersShared) {
  EXPECT_TRUE(looks_like_misspelling("rescu", "rescue"));
  EXPECT_TRUE(looks_like_misspelling("TRACK", "track"));
  EXPECT_TRUE(looks_like_misspelling("trakc", "track"));
  EXPECT_FALSE(looks_like_misspelling("deliver", "rescue"));
  EXPECT_FALSE(looks_like_misspelling("ab", "cd"));      // 2 edits of 2 characters
  EXPECT_FALSE(looks_like_misspelling("tow", "track"));  // 3 edits
  EXPECT_FALSE(looks_like_misspelling("a", "b"));        // one edit, but the whole name
}

TEST(CompatibilityTable, UnusedTaskTypeIsAcceptedAndEnablesNothing) {
  const Problem p = fleet_problem({{"quad", {"track", "rescue"}}, {"car", {"rescue", "deliver"}}});
  EXPECT_TRUE(p.compatible(0, 0));
  EXPECT_TRUE(p.compatible(0, 1));
  EXPECT_FALSE(p.compatible(1, 0));
  EXPECT_TRUE(p.compatible(1, 1));
  EXPECT_TRUE(compatibility_warnings(p).empty());
}

TEST(CompatibilityTable, TableWithOnlyUnusedTypesDisablesTheAgent) {
  const Problem p = fleet_problem({{"quad", {"track"}}, {"car", {"deliver", "survey"}}});
  EXPECT_FALSE(p.compatible(1, 0));
  EXPECT_FALSE(p.compatible(1, 1));
  EXPECT_TRUE(compatibility_warnings(p).empty());
}

TEST(CompatibilityTable, LikelyMisspellingIsWarnedWithItsPathAndTheCloseName) {
  const Problem p = fleet_problem({{"quad", {"track", "Rescue"}}, {"car", {"deliver", "rescu"}}});
  const std::vector<std::string> w = compatibility_warnings(p);
  ASSERT_EQ(w.size(), 2u);
  // std::map order: "car" before "quad".
  EXPECT_EQ(w[0], "compatibility.car[1]: task type \"rescu\" is used by no task; did you mean \"rescue\"?");
  EXPECT_EQ(w[1], "compatibility.quad[1]: task type \"Rescue\" is used by no task; did you mean \"rescue\"?");
  EXPECT_FALSE(p.compatible(1, 1));  // a warning, not a repair: "rescu" enables nothing
}

}  // namespace
}  // namespace teamtask
