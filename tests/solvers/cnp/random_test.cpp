// Properties on generated instances of every family, both fuel models and
// several networks: conflict-free, accepted by the checker, converged, never
// above the optimum (exhaustive search on tiny instances); sub-contracting
// never lowers the objective; likewise with loss and crash failures.

#include <gtest/gtest.h>

#include <cstdlib>
#include <optional>
#include <string>

#include "instances/generate.hpp"
#include "solvers/cnp/cnp.hpp"
#include "solvers/sga/sga.hpp"
#include "tests/solvers/cnp/fixtures.hpp"

namespace teamtask::cnp {
namespace {

using instances::Family;
using instances::NetworkShape;

struct Case {
  Family family;
  FuelModel fuel;
  NetworkShape network;
};

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
  std::string name = std::string(instances::to_string(info.param.family)) + "_" +
                     (info.param.fuel == FuelModel::constant ? "constant" : "path") + "_" +
                     instances::to_string(info.param.network);
  for (char& c : name) {
    if (c == '-') c = '_';
  }
  return name;
}

std::vector<Case> all_cases() {
  std::vector<Case> cases;
  for (const Family f : {Family::uniform, Family::clustered, Family::tight_windows,
                         Family::heterogeneous, Family::return_deadline, Family::tethered}) {
    for (const FuelModel fuel : {FuelModel::constant, FuelModel::path}) {
      for (const NetworkShape n : {NetworkShape::full, NetworkShape::line, NetworkShape::star}) {
        cases.push_back({f, fuel, n});
      }
    }
  }
  return cases;
}

class CnpRandom : public ::testing::TestWithParam<Case> {
 protected:
  Problem make(int agents, int tasks, std::uint64_t seed, int max_bundle) const {
    const Case& c = GetParam();
    return instances::generate({.family = c.family,
                                .agents = agents,
                                .tasks = c.family == Family::tethered ? agents : tasks,
                                .seed = seed,
                                .max_bundle = c.family == Family::tethered
                                                  ? std::optional<int>()
                                                  : std::optional<int>(max_bundle),
                                .network = c.network,
                                .fuel_model = c.fuel});
  }
};

void expect_sound(const Problem& p, const Solution& s, const std::string& what) {
  for (TaskIndex j = 0; j < p.num_tasks(); ++j) (void)testing::holder(s, j);
  EXPECT_EQ(testing::check(p, s), "") << what;
}

TEST_P(CnpRandom, ConflictFreeCheckedAndConverged) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const Problem p = make(6, 18, seed, 4);
    const std::string tag = p.name();
    const Solution plain = solve(p);
    expect_sound(p, plain, tag);
    EXPECT_EQ(plain.status, Status::converged) << tag;
    const Solution sub = solve(p, {.subcontract = true});
    expect_sound(p, sub, tag + " subcontract");
    EXPECT_EQ(sub.status, Status::converged) << tag;
    EXPECT_GE(sub.objective, plain.objective - 1e-9) << tag;  // passes only improve
    for (const AnnounceOrder order : {AnnounceOrder::round_robin, AnnounceOrder::lowest_id}) {
      expect_sound(p, solve(p, {.announce_order = order}), tag + " " + to_string(order));
    }
  }
}

TEST_P(CnpRandom, WithLossAndFailures) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const Problem p = make(6, 18, seed, 4);
    const std::string tag = p.name();
    const Solution lossy = solve(p, {.subcontract = true, .message_loss = 0.2, .seed = seed});
    expect_sound(p, lossy, tag + " loss");
    const Solution crashed =
        solve(p, {.subcontract = seed % 2 == 0,
                  .message_loss = 0.1,
                  .seed = seed,
                  .failures = {{.agent_id = p.agent(1).id, .time = 7},
                               {.agent_id = p.agent(3).id}}});
    expect_sound(p, crashed, tag + " crash");
    EXPECT_TRUE(crashed.plans[1].path.empty()) << tag;
    EXPECT_TRUE(crashed.plans[3].path.empty()) << tag;
  }
}

TEST_P(CnpRandom, NeverAboveTheOptimumOnTinyInstances) {
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const Problem p = make(3, 5, seed, 3);
    const double optimum = testing::brute_force_optimum(p);
    const std::string tag = p.name();
    for (const bool sub : {false, true}) {
      const Solution s = solve(p, {.subcontract = sub});
      EXPECT_LE(s.objective, optimum + 1e-6) << tag;
      const Solution lossy = solve(p, {.subcontract = sub, .message_loss = 0.3, .seed = seed,
                                       .failures = {{.agent_id = p.agent(0).id, .time = 4}}});
      EXPECT_LE(lossy.objective, optimum + 1e-6) << tag;
      expect_sound(p, lossy, tag + " lossy");
    }
    EXPECT_LE(sga::solve(p).objective, optimum + 1e-6) << tag;
  }
}

INSTANTIATE_TEST_SUITE_P(Families, CnpRandom, ::testing::ValuesIn(all_cases()), case_name);

}  // namespace
}  // namespace teamtask::cnp

namespace teamtask::cnp {
namespace {

// A wider sweep: multi-hop networks, heavy loss, several crashes, step-limit
// cutoffs. TEAMTASK_CNP_STRESS=N runs N seeds per configuration (default 4).
TEST(CnpStress, ConflictFreeUnderHeavyLossCrashesAndCutoffs) {
  const char* env = std::getenv("TEAMTASK_CNP_STRESS");
  const int seeds = env != nullptr ? std::atoi(env) : 4;
  for (int seed = 1; seed <= seeds; ++seed) {
    for (const NetworkShape shape : {NetworkShape::line, NetworkShape::ring, NetworkShape::tree}) {
      const Problem p = instances::generate({.family = Family::uniform,
                                             .agents = 7,
                                             .tasks = 20,
                                             .seed = static_cast<std::uint64_t>(seed),
                                             .max_bundle = 4,
                                             .network = shape,
                                             .fuel_model = seed % 2 ? FuelModel::path
                                                                    : FuelModel::constant});
      for (const double loss : {0.0, 0.3, 0.6}) {
        const Options o{.subcontract = true,
                        .message_loss = loss,
                        .seed = static_cast<std::uint64_t>(seed),
                        .failures = {{.agent_id = p.agent(seed % 7).id, .time = 3 * seed},
                                     {.agent_id = p.agent((seed + 3) % 7).id}}};
        const Solution s = solve(p, o);
        expect_sound(p, s, p.name() + " loss " + std::to_string(loss));
        // At 60% loss a 6-hop round trip succeeds with probability 2e-5: an
        // award may stay in doubt until the step limit (safe, not live).
        if (loss <= 0.3) {
          EXPECT_EQ(s.status, Status::converged) << p.name() << " loss " << loss;
        }
        for (const long long cut : {5LL, 17LL, 40LL}) {
          Options c = o;
          c.max_rounds = cut;
          expect_sound(p, solve(p, c), p.name() + " cut " + std::to_string(cut));
        }
      }
    }
  }
}

}  // namespace
}  // namespace teamtask::cnp
