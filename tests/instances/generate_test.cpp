// Properties of every generated family: valid, deterministic, seed-sensitive,
// and "interesting" (most tasks reachable, the binding constraints bind).
#include "instances/generate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <tuple>

namespace teamtask::instances {
namespace {

// Earliest start of task j by agent i going there directly; nullopt if the
// window (or, with `with_return`, the return deadline) rules it out.
std::optional<double> direct_start(const Problem& p, int i, int j, bool with_return) {
  const Agent& a = p.agent(i);
  const Task& t = p.task(j);
  const double arrive = a.avail + p.distance(a.start, t.pos) / a.velocity;
  const double s = std::max(t.start, arrive);
  if (s > t.end + kTimeTolerance) return std::nullopt;
  if (with_return && a.return_by &&
      s + t.duration + p.distance(t.pos, a.home()) / a.velocity > *a.return_by + kTimeTolerance) {
    return std::nullopt;
  }
  return s;
}

// Score of the one-task path (i: j), or nullopt when infeasible (docs/spec.md §2).
std::optional<double> direct_score(const Problem& p, int i, int j) {
  if (!p.compatible(i, j)) return std::nullopt;
  const auto s = direct_start(p, i, j, true);
  if (!s) return std::nullopt;
  const Task& t = p.task(j);
  return t.value * std::exp(-t.discount * (*s - t.start)) -
         p.agent(i).fuel * p.distance(p.agent(i).start, t.pos);
}

// Fraction of tasks some agent can do alone at a profit.
double profitable_fraction(const Problem& p) {
  if (p.num_tasks() == 0) return 1.0;
  int count = 0;
  for (int j = 0; j < p.num_tasks(); ++j) {
    for (int i = 0; i < p.num_agents(); ++i) {
      const auto score = direct_score(p, i, j);
      if (score && *score > 0.0) {
        ++count;
        break;
      }
    }
  }
  return static_cast<double>(count) / p.num_tasks();
}

void expect_same(const Problem& a, const Problem& b) {
  ASSERT_EQ(a.name(), b.name());
  ASSERT_EQ(a.max_bundle(), b.max_bundle());
  ASSERT_EQ(a.fuel_model(), b.fuel_model());
  ASSERT_EQ(a.num_agents(), b.num_agents());
  ASSERT_EQ(a.num_tasks(), b.num_tasks());
  for (int i = 0; i < a.num_agents(); ++i) {
    const Agent& x = a.agent(i);
    const Agent& y = b.agent(i);
    EXPECT_EQ(x.id, y.id);
    EXPECT_EQ(x.type, y.type);
    EXPECT_EQ(x.avail, y.avail);
    EXPECT_EQ(x.start, y.start);
    EXPECT_EQ(x.velocity, y.velocity);
    EXPECT_EQ(x.fuel, y.fuel);
    EXPECT_EQ(x.return_by, y.return_by);
    EXPECT_EQ(x.return_to, y.return_to);
  }
  for (int j = 0; j < a.num_tasks(); ++j) {
    const Task& x = a.task(j);
    const Task& y = b.task(j);
    EXPECT_EQ(x.id, y.id);
    EXPECT_EQ(x.type, y.type);
    EXPECT_EQ(x.value, y.value);
    EXPECT_EQ(x.start, y.start);
    EXPECT_EQ(x.end, y.end);
    EXPECT_EQ(x.duration, y.duration);
    EXPECT_EQ(x.pos, y.pos);
    EXPECT_EQ(x.discount, y.discount);
  }
  EXPECT_EQ(a.data().compatibility, b.data().compatibility);
  EXPECT_EQ(a.data().network.kind, b.data().network.kind);
  EXPECT_EQ(a.data().network.edges, b.data().network.edges);
  EXPECT_EQ(a.data().extensions, b.data().extensions);
}

// ------------------------------------------------ every family, several sizes

using Case = std::tuple<Family, Profile, int, std::uint64_t>;  // family, profile, agents, seed

class EveryFamily : public ::testing::TestWithParam<Case> {
 protected:
  GeneratorOptions options() const {
    const auto [family, profile, agents, seed] = GetParam();
    const int tasks = family == Family::tethered ? agents : 4 * agents + 3;
    return {.family = family, .agents = agents, .tasks = tasks, .seed = seed,
            .profile = profile};
  }
};

TEST_P(EveryFamily, GeneratesAValidProblemWithDenseIds) {
  const GeneratorOptions o = options();
  const Problem p = generate(o);  // the constructor validates (docs/spec.md §1)
  EXPECT_EQ(p.num_agents(), o.agents);
  EXPECT_EQ(p.num_tasks(), o.tasks);
  for (int i = 0; i < p.num_agents(); ++i) EXPECT_EQ(p.agent(i).id, i);
  for (int j = 0; j < p.num_tasks(); ++j) {
    const Task& t = p.task(j);
    EXPECT_EQ(t.id, j);
    EXPECT_LE(t.start, t.end);
    EXPECT_GE(t.start, 0.0);
    EXPECT_GE(t.value, 0.0);
    EXPECT_GE(t.duration, 0.0);
  }
  std::string name = std::string(to_string(o.family)) + "-a" + std::to_string(o.agents) + "-t" +
                     std::to_string(o.tasks) + "-s" + std::to_string(o.seed);
  if (o.profile == Profile::mit) name += "-mit";
  EXPECT_EQ(p.name(), name);
  EXPECT_EQ(p.data().network.kind, Network::Kind::full);
  EXPECT_TRUE(p.data().extensions.contains("x-generator"));
}

TEST_P(EveryFamily, IsDeterministic) { expect_same(generate(options()), generate(options())); }

TEST_P(EveryFamily, DifferentSeedsGiveDifferentInstances) {
  GeneratorOptions other = options();
  other.seed += 1000;
  const Problem a = generate(options());
  const Problem b = generate(other);
  bool differ = false;
  for (int i = 0; i < a.num_agents(); ++i) differ = differ || a.agent(i).start != b.agent(i).start;
  for (int j = 0; j < a.num_tasks(); ++j) differ = differ || a.task(j).pos != b.task(j).pos;
  EXPECT_TRUE(differ);
}

TEST_P(EveryFamily, MostTasksAreProfitableForSomeAgent) {
  const GeneratorOptions o = options();
  if (o.agents < 3) return;  // a floor on a fraction needs more than a handful of tasks
  // MIT's compatibility halves the capable agents (one agent: one task type)
  // and the return family cuts reach by design (its own test below).
  double least = 0.6;
  if (o.profile == Profile::mit) least *= 0.5;
  if (o.family == Family::return_deadline) least *= 0.5;
  EXPECT_GE(profitable_fraction(generate(o)), least);
}

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
  const auto [family, profile, agents, seed] = info.param;
  std::string name = to_string(family);
  for (char& c : name) {
    if (c == '-') c = '_';
  }
  return name + (profile == Profile::mit ? "_mit" : "") + "_a" + std::to_string(agents) + "_s" +
         std::to_string(seed);
}

INSTANTIATE_TEST_SUITE_P(
    Families, EveryFamily,
    ::testing::Combine(::testing::Values(Family::uniform, Family::clustered, Family::tight_windows,
                                         Family::heterogeneous, Family::return_deadline,
                                         Family::tethered),
                       ::testing::Values(Profile::teamtask, Profile::mit),
                       ::testing::Values(1, 3, 8), ::testing::Values(1u, 42u)),
    case_name);

// ---------------------------------------------------------- family specifics

TEST(Generate, DefaultMaxBundlePerFamilyAndOverride) {
  EXPECT_EQ(generate({.family = Family::uniform}).max_bundle(), 4);
  EXPECT_EQ(generate({.family = Family::uniform, .max_bundle = 7}).max_bundle(), 7);
  EXPECT_EQ(generate({.family = Family::tethered, .agents = 4, .tasks = 4}).max_bundle(), 1);
  EXPECT_EQ(generate({.family = Family::uniform, .profile = Profile::mit}).max_bundle(), 10);
}

TEST(Generate, FuelModelOption) {
  EXPECT_EQ(generate({}).fuel_model(), FuelModel::constant);
  EXPECT_EQ(generate({.fuel_model = FuelModel::path}).fuel_model(), FuelModel::path);
}

TEST(Generate, ZeroTasksIsAValidInstance) {
  for (const Family f : {Family::uniform, Family::clustered, Family::heterogeneous}) {
    EXPECT_EQ(generate({.family = f, .agents = 3, .tasks = 0}).num_tasks(), 0);
  }
}

TEST(Generate, StreamsAreIndependent) {
  // Changing the number of tasks leaves the agents as they were.
  const Problem a = generate({.agents = 5, .tasks = 10, .seed = 9});
  const Problem b = generate({.agents = 5, .tasks = 30, .seed = 9});
  for (int i = 0; i < 5; ++i) EXPECT_EQ(a.agent(i).start, b.agent(i).start);
}

TEST(Generate, ValuesLieOnTheDocumentedGrid) {
  const Problem p = generate({.agents = 6, .tasks = 40, .seed = 5});
  for (const Task& t : p.tasks()) {
    for (const double v : {t.pos.x, t.pos.y, t.pos.z, t.start, t.end, t.duration, t.value}) {
      EXPECT_EQ(std::round(v * 10.0) / 10.0, v);
    }
    EXPECT_GE(t.pos.x, 0.0);
    EXPECT_LE(t.pos.x, 10000.0);
    EXPECT_LE(t.end, 3600.0);
  }
}

TEST(Generate, GoldenValuesPinTheDrawOrder) {
  // Also reproduced by an independent Python model of rng.hpp and the draw
  // order of sampling.cpp. A change here changes every published instance.
  const Problem p = generate({.agents = 2, .tasks = 2, .seed = 1});
  EXPECT_EQ(p.agent(0).start.x, 4687.8);
  EXPECT_EQ(p.task(1).start, 1229.1);
}

TEST(Clustered, TasksGatherAroundFewCentres) {
  const Problem p = generate({.family = Family::clustered, .agents = 4, .tasks = 40, .seed = 2});
  // With at most 6 clusters of radius 800 m, most pairs of tasks are either
  // within 1.6 km of each other or far apart; in a uniform instance of the
  // same size the typical nearest neighbour is much farther than in clusters.
  const Problem u = generate({.family = Family::uniform, .agents = 4, .tasks = 40, .seed = 2});
  auto mean_nearest = [](const Problem& q) {
    double sum = 0.0;
    for (const Task& a : q.tasks()) {
      double best = 1e300;
      for (const Task& b : q.tasks()) {
        if (a.id != b.id) best = std::min(best, std::hypot(a.pos.x - b.pos.x, a.pos.y - b.pos.y));
      }
      sum += best;
    }
    return sum / q.num_tasks();
  };
  EXPECT_LT(mean_nearest(p), 0.5 * mean_nearest(u));
}

TEST(TightWindows, WindowsAreNarrowButMostTasksReachable) {
  const Problem p = generate({.family = Family::tight_windows, .agents = 5, .tasks = 40});
  const Problem u = generate({.family = Family::uniform, .agents = 5, .tasks = 40});
  double tight = 0.0;
  double wide = 0.0;
  for (int j = 0; j < 40; ++j) {
    tight += p.task(j).end - p.task(j).start;
    wide += u.task(j).end - u.task(j).start;
  }
  EXPECT_LE(tight / 40, 120.0);
  EXPECT_LT(tight, 0.2 * wide);
  EXPECT_GE(profitable_fraction(p), 0.7);
}

TEST(Heterogeneous, SeveralTypesAndSomeIncompatiblePair) {
  const Problem p = generate({.family = Family::heterogeneous, .agents = 6, .tasks = 30});
  std::set<std::string> agent_types;
  std::set<std::string> task_types;
  std::set<double> speeds;
  for (const Agent& a : p.agents()) {
    agent_types.insert(a.type);
    speeds.insert(a.velocity);
  }
  for (const Task& t : p.tasks()) task_types.insert(t.type);
  EXPECT_GT(agent_types.size(), 1u);
  EXPECT_GT(task_types.size(), 1u);
  EXPECT_GT(speeds.size(), 1u);
  ASSERT_TRUE(p.data().compatibility.has_value());
  bool some_incompatible = false;
  for (int i = 0; i < p.num_agents(); ++i) {
    bool does_all = true;
    for (int j = 0; j < p.num_tasks(); ++j) does_all = does_all && p.compatible(i, j);
    EXPECT_FALSE(does_all) << "agent " << i << " can do every task type";
    some_incompatible = some_incompatible || !does_all;
  }
  EXPECT_TRUE(some_incompatible);
  for (int j = 0; j < p.num_tasks(); ++j) {
    bool someone = false;
    for (int i = 0; i < p.num_agents(); ++i) someone = someone || p.compatible(i, j);
    EXPECT_TRUE(someone) << "task " << j << " has no capable agent";
  }
}

TEST(Return, EveryAgentHasABindingReturnDeadline) {
  const Problem p = generate({.family = Family::return_deadline, .agents = 6, .tasks = 40});
  int cut = 0;
  int reachable = 0;
  for (int i = 0; i < p.num_agents(); ++i) {
    ASSERT_TRUE(p.agent(i).return_by.has_value());
    EXPECT_GT(*p.agent(i).return_by, p.agent(i).avail);
    for (int j = 0; j < p.num_tasks(); ++j) {
      const bool without = direct_start(p, i, j, false).has_value();
      const bool with = direct_start(p, i, j, true).has_value();
      if (without && !with) ++cut;
      if (with) ++reachable;
    }
  }
  EXPECT_GT(cut, 0) << "return_by never binds";
  EXPECT_GE(profitable_fraction(p), 0.6);
  EXPECT_GT(reachable, 0);
}

TEST(Tethered, NUavsNLocationsBundleOneEveryPairProfitable) {
  for (const int n : {1, 4, 7}) {
    const Problem p = generate({.family = Family::tethered, .agents = n, .tasks = n, .seed = 3});
    EXPECT_EQ(p.num_tasks(), n);
    EXPECT_EQ(p.max_bundle(), 1);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        const auto score = direct_score(p, i, j);
        ASSERT_TRUE(score.has_value());
        EXPECT_GT(*score, 0.0);
      }
    }
  }
}

TEST(MitProfile, ReproducesTheReferenceScenario) {
  const Problem p = generate({.agents = 5, .tasks = 10, .profile = Profile::mit});
  for (int i = 0; i < 5; ++i) {
    const Agent& a = p.agent(i);
    EXPECT_EQ(a.type, 2 * (i + 1) <= 5 ? "quad" : "car");
    EXPECT_EQ(a.velocity, 2.0);
    EXPECT_EQ(a.fuel, 1.0);
    EXPECT_EQ(a.avail, 0.0);
    EXPECT_EQ(a.start.z, 0.0);
    EXPECT_GE(a.start.x, -2.0);
    EXPECT_LE(a.start.x, 2.5);
    EXPECT_GE(a.start.y, -1.5);
    EXPECT_LE(a.start.y, 5.5);
  }
  for (int j = 0; j < 10; ++j) {
    const Task& t = p.task(j);
    const bool track = 2 * (j + 1) <= 10;
    EXPECT_EQ(t.type, track ? "track" : "rescue");
    EXPECT_EQ(t.duration, track ? 5.0 : 15.0);
    EXPECT_EQ(t.value, 100.0);
    EXPECT_EQ(t.discount, 0.1);
    EXPECT_NEAR(t.end - t.start, t.duration, 1e-9);
    EXPECT_LE(t.start, 100.0);
    EXPECT_GE(t.pos.z, 0.0);
    EXPECT_LE(t.pos.z, 2.0);
  }
  ASSERT_TRUE(p.data().compatibility.has_value());
  EXPECT_EQ(p.data().compatibility->at("quad"), std::vector<std::string>{"track"});
  EXPECT_EQ(p.data().compatibility->at("car"), std::vector<std::string>{"rescue"});
}

TEST(MitProfile, CompatibilityOnlyNamesTaskTypesInUse) {
  // One task: only "rescue" exists (MIT's half rule), so quad's list is empty.
  const Problem p = generate({.agents = 2, .tasks = 1, .profile = Profile::mit});
  EXPECT_TRUE(p.data().compatibility->at("quad").empty());
}

}  // namespace
}  // namespace teamtask::instances
