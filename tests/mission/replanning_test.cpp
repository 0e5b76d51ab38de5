// The replanning planners (docs/scenario.md "Planners", "Replanning"):
// without events each reproduces its static counterpart exactly; a failed
// UAV's targets are re-allocated; hidden targets are served only after
// they are found; partitioned groups' conflicts are counted; the ground
// station plans only for the UAVs it reaches; runs are deterministic; no
// run beats the clairvoyant bound.

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "instances/generate.hpp"
#include "instances/scenarios.hpp"
#include "mission/bound.hpp"
#include "mission/simulator.hpp"
#include "solvers/registry.hpp"

namespace teamtask::mission {
namespace {

/// `instance` with nothing hidden, no events, unlimited radio and a station
/// that reaches everyone.
Scenario plain(const Problem& instance, std::optional<double> station_range = std::nullopt) {
  Scenario::Data d;
  d.name = "plain";
  d.area = {.min = {-1e6, -1e6, -1e4}, .max = {1e6, 1e6, 1e4}};
  d.horizon = 1e6;
  d.network.latency = "0";
  for (const Agent& a : instance.agents())
    d.ranges.push_back({.id = a.id, .sensing_range = 100.0, .comm_range = std::nullopt});
  d.station = GroundStation{.pos = {0, 0, 0}, .comm_range = station_range, .fails_at = std::nullopt};
  return Scenario(instance, std::move(d));
}

int served_by(const Simulation& sim, AgentIndex i) {
  int n = 0;
  for (const ServiceRecord& r : sim.services) n += r.agent == i && r.outcome == ServiceOutcome::served;
  return n;
}

TEST(Replanning, WithoutEventsEachPlannerReproducesItsStaticCounterpartExactly) {
  using instances::Family;
  const std::map<std::string, std::string> counterpart{
      {"cbba", "cbba"}, {"acbba", "acbba"}, {"cnp", "cnp"}, {"central", "sga"}};
  int runs = 0;
  for (const Family family :
       {Family::uniform, Family::clustered, Family::heterogeneous, Family::return_deadline}) {
    for (const FuelModel fuel : {FuelModel::constant, FuelModel::path}) {
      for (const double moving : {0.0, 0.3}) {
        for (std::uint64_t seed = 1; seed <= 2; ++seed) {
          const Problem p = instances::generate(
              {.family = family, .agents = 4, .tasks = 16, .seed = seed, .fuel_model = fuel, .moving = moving});
          const Scenario s = plain(p);
          for (const auto& [planner, method] : counterpart) {
            const Solution solution = methods::solve(p, method, {});
            const Simulation sim = simulate(s, {.planner = planner});
            EXPECT_EQ(sim.metrics.reward, solution.objective) << p.name() << " " << planner;
            EXPECT_EQ(sim.metrics.replans, 1) << p.name() << " " << planner;
            EXPECT_EQ(sim.metrics.served_twice, 0);
            ++runs;
          }
        }
      }
    }
  }
  EXPECT_EQ(runs, 4 * 2 * 2 * 2 * 4);
}

/// Two UAVs and four targets with long windows; UAV 0 fails at t = 50.
Scenario failing_uav() {
  Problem::Data d;
  d.name = "failing";
  d.max_bundle = 4;
  for (int i = 0; i < 2; ++i)
    d.agents.push_back({.id = i, .avail = 0.0, .start = {0.0, 100.0 * i, 0.0}, .velocity = 10.0});
  const double x[] = {1000, 1200, -1000, -1200};
  for (int j = 0; j < 4; ++j) {
    d.tasks.push_back({.id = j, .value = 100.0, .start = 0.0, .end = 5000.0, .duration = 10.0,
                       .pos = {x[j], 50.0, 0.0}});
  }
  Problem p(std::move(d));
  Scenario::Data sd = plain(p).data();
  sd.events.push_back({.kind = ScenarioEventKind::agent_fails, .time = 50.0, .agent = 0});
  return Scenario(std::move(p), std::move(sd));
}

TEST(Replanning, AFailedUavsTargetsAreServedByTheOthers) {
  const Scenario s = failing_uav();
  const Simulation fixed = simulate(s, {.planner = "static"});
  EXPECT_GT(fixed.metrics.lost, 0);
  EXPECT_LT(fixed.metrics.served, 4);
  for (const std::string planner : {"cbba", "acbba", "cnp", "central"}) {
    const Simulation sim = simulate(s, {.planner = planner});
    EXPECT_EQ(sim.metrics.served, 4) << planner;
    EXPECT_EQ(served_by(sim, 1), 4) << planner;
    EXPECT_GE(sim.metrics.replans, 2) << planner;
    EXPECT_GT(sim.metrics.reward, fixed.metrics.reward) << planner;
  }
}

TEST(Replanning, HiddenTargetsAreServedOnlyAfterTheirDetection) {
  int hidden_served = 0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const Scenario s = instances::generate_scenario(
        {.family = instances::ScenarioFamily::search_rescue, .agents = 6, .tasks = 24, .seed = seed});
    for (const std::string& planner : planner_names()) {
      const Simulation sim = simulate(s, {.planner = planner});
      std::map<TaskIndex, double> found;
      for (const Detection& d : sim.detections) found[d.task] = d.time;
      for (const ServiceRecord& r : sim.services) {
        if (!s.hidden(r.task) || r.outcome != ServiceOutcome::served) continue;
        ASSERT_TRUE(found.contains(r.task)) << planner << ": a hidden target served unfound";
        EXPECT_GE(r.start, found[r.task]) << planner;
        if (planner != "static") ++hidden_served;
      }
      if (planner == "static") {
        for (const ServiceRecord& r : sim.services) EXPECT_FALSE(s.hidden(r.task));
      }
    }
  }
  EXPECT_GT(hidden_served, 0);
}

TEST(Replanning, ConflictsOfSeparatedGroupsAreCountedNeverHidden) {
  int conflicts = 0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const Scenario s = instances::generate_scenario(
        {.family = instances::ScenarioFamily::partitioned, .agents = 8, .tasks = 30, .seed = seed});
    for (const std::string planner : {"cbba", "cnp"}) {
      const Simulation sim = simulate(s, {.planner = planner});
      int twice = 0;
      std::map<TaskIndex, int> credited;
      for (const ServiceRecord& r : sim.services) {
        twice += r.outcome == ServiceOutcome::already_served;
        if (r.outcome == ServiceOutcome::served) ++credited[r.task];
      }
      EXPECT_EQ(twice, sim.metrics.served_twice);
      for (const auto& [task, n] : credited) EXPECT_EQ(n, 1);
      conflicts += twice;
    }
  }
  EXPECT_GT(conflicts, 0) << "separated groups plan over the same targets";
}

/// Four UAVs start together (linked) with 16 targets on a circle of 2 km
/// around them and a 50 m radio; they agree at t = 0, fly apart, and a
/// 17th target announced at t = 300 makes each replan alone
/// (docs/scenario.md "Continuous ACBBA").
Scenario flying_apart(std::uint64_t seed) {
  Problem::Data d;
  d.name = "apart";
  d.max_bundle = 4;
  for (int i = 0; i < 4; ++i)
    d.agents.push_back({.id = i, .avail = 0.0, .start = {5.0 * i, 0.0, 0.0}, .velocity = 10.0});
  for (int j = 0; j < 17; ++j) {
    const double angle = 0.37 * static_cast<double>(static_cast<std::uint64_t>(j) * 7 + seed * 3);
    d.tasks.push_back({.id = j, .value = 100.0 + 10.0 * static_cast<double>((static_cast<std::uint64_t>(j) + seed) % 5), .start = 0.0, .end = 1e5,
                       .duration = 10.0, .pos = {2000.0 * std::cos(angle), 2000.0 * std::sin(angle), 0.0},
                       .discount = 1e-3});
  }
  Problem p(std::move(d));
  Scenario::Data sd = plain(p).data();
  for (AgentRanges& r : sd.ranges) r.comm_range = 50.0;
  sd.events.push_back({.kind = ScenarioEventKind::task_appears, .time = 300.0, .task = 16});
  return Scenario(std::move(p), std::move(sd));
}

TEST(Replanning, ContinuousAcbbaRemembersTheClaimsOfUavsOutOfReach) {
  // Restarted from empty tables, a UAV alone plans over every target it
  // knows, its teammates' too; the continuous acbba planner keeps the claims
  // agreed while they were linked and bids against them.
  int restarted = 0;
  int continued = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const Scenario s = flying_apart(seed);
    const Simulation cbba = simulate(s, {.planner = "cbba"});
    const Simulation acbba = simulate(s, {.planner = "acbba"});
    for (const Simulation* sim : {&cbba, &acbba}) {
      int alone = 0;
      for (const ReplanRecord& r : sim->replans) alone += r.time == 300.0 && r.agents.size() == 1;
      EXPECT_EQ(alone, 4) << seed << ": each UAV replans alone at the announcement";
    }
    restarted += cbba.metrics.served_twice;
    continued += acbba.metrics.served_twice;
    EXPECT_LT(acbba.metrics.served_twice, cbba.metrics.served_twice) << seed;
    EXPECT_GT(acbba.metrics.reward, cbba.metrics.reward) << seed;
  }
  // Measured: 45 conflicts restarted, 12 continued. A lone UAV may still
  // outbid a claim it remembers (a later bundle item's marginal bid is
  // small), and the claimant, out of reach, does not hear it.
  EXPECT_LT(2 * continued, restarted);
}

TEST(Replanning, TheStationPlansOnlyForTheUavsItReaches) {
  const Problem p = instances::generate({.family = instances::Family::uniform, .agents = 4, .tasks = 12, .seed = 1});
  const Simulation deaf = simulate(plain(p, 0.0), {.planner = "central"});
  EXPECT_EQ(deaf.metrics.replans, 0);
  EXPECT_EQ(deaf.metrics.served, 0);
  Scenario::Data d = plain(p).data();
  d.station->fails_at = 0.0;
  const Simulation lost = simulate(Scenario(p, d), {.planner = "central"});
  EXPECT_EQ(lost.metrics.replans, 0);
  const Simulation heard = simulate(plain(p), {.planner = "central"});
  EXPECT_GT(heard.metrics.served, 0);
}

TEST(Replanning, TheSameScenarioGivesTheSameRun) {
  const Scenario s = instances::generate_scenario(
      {.family = instances::ScenarioFamily::attrition, .agents = 6, .tasks = 20, .seed = 4});
  for (const std::string& planner : planner_names()) {
    const Simulation a = simulate(s, {.planner = planner});
    const Simulation b = simulate(s, {.planner = planner});
    EXPECT_EQ(a.metrics.reward, b.metrics.reward) << planner;
    ASSERT_EQ(a.services.size(), b.services.size()) << planner;
    for (std::size_t k = 0; k < a.services.size(); ++k) {
      EXPECT_EQ(a.services[k].start, b.services[k].start);
      EXPECT_EQ(a.services[k].agent, b.services[k].agent);
    }
    for (std::size_t i = 0; i < a.flights.size(); ++i)
      EXPECT_EQ(a.flights[i].segments.size(), b.flights[i].segments.size());
  }
}

TEST(Replanning, AgreementTimeIsReportedWhenTheRadioTakesTime) {
  const Scenario s = instances::generate_scenario(
      {.family = instances::ScenarioFamily::pop_up, .agents = 6, .tasks = 20, .seed = 2, .latency = "0.05"});
  for (const std::string planner : {"cbba", "acbba", "cnp"}) {
    const Simulation sim = simulate(s, {.planner = planner});
    ASSERT_GT(sim.metrics.replans, 1) << planner;
    ASSERT_TRUE(sim.metrics.agreement_mean_s) << planner;
    EXPECT_GT(*sim.metrics.agreement_mean_s, 0.0) << planner;
    EXPECT_GE(*sim.metrics.agreement_max_s, *sim.metrics.agreement_mean_s);
    for (const ReplanRecord& r : sim.replans) EXPECT_TRUE(r.agreement_s) << planner;
  }
  EXPECT_FALSE(simulate(s, {.planner = "central"}).metrics.agreement_mean_s);
}

TEST(Replanning, NoPlannerBeatsTheClairvoyantBound) {
  int bounded = 0;
  for (const std::string& family : instances::scenario_family_names()) {
    const auto f = *instances::parse_scenario_family(family);
    const bool tethered = f == instances::ScenarioFamily::tethered;
    const Scenario s = instances::generate_scenario(
        {.family = f, .agents = tethered ? 7 : 5, .tasks = tethered ? 7 : 14, .seed = 3});
    const ClairvoyantBound bound = clairvoyant_bound(s, 5.0);
    if (!bound.value) continue;
    ++bounded;
    for (const std::string& planner : planner_names()) {
      const Simulation sim = simulate(s, {.planner = planner});
      EXPECT_LE(sim.metrics.reward, *bound.value + 1e-9 * std::abs(*bound.value))
          << s.name() << " " << planner;
    }
  }
  EXPECT_GE(bounded, 5);
}

TEST(Replanning, FailuresTightenTheClairvoyantBound) {
  int tighter = 0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const Scenario s = instances::generate_scenario(
        {.family = instances::ScenarioFamily::attrition, .agents = 5, .tasks = 14, .seed = seed, .failures = 3});
    Scenario::Data d = s.data();
    std::erase_if(d.events, [](const ScenarioEvent& e) { return e.kind == ScenarioEventKind::agent_fails; });
    const Scenario immortal(s.instance(), d);
    const ClairvoyantBound with = clairvoyant_bound(s, 5.0);
    const ClairvoyantBound without = clairvoyant_bound(immortal, 5.0);
    ASSERT_TRUE(with.value && without.value);
    ASSERT_EQ(with.status, "optimal");
    EXPECT_LE(*with.value, *without.value + 1e-9 * std::abs(*without.value)) << s.name();
    tighter += *with.value < *without.value - 1e-6;
    const Problem c = clairvoyant_instance(s);
    EXPECT_LE(*taskwise_bound(c, failure_deadlines(s)), *taskwise_bound(c) + 1e-9);
    for (const std::string& planner : planner_names())
      EXPECT_LE(simulate(s, {.planner = planner}).metrics.reward, *with.value + 1e-9 * std::abs(*with.value));
  }
  EXPECT_GE(tighter, 1);
}

}  // namespace
}  // namespace teamtask::mission
