// Messages without a copy of the rows (docs/cbba.md, "Agents and their
// state"): the delta of a message lists exactly the rows that differ from
// the previous message, in the order of their first change, and staged
// writes leave the published rows unchanged until they are applied.

#include <algorithm>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "solvers/cbba/mailbox.hpp"
#include "tests/solvers/cbba/fixtures.hpp"

namespace teamtask::cbba {
namespace {

TEST(Mailbox, DeltaIsExactlyTheRowsThatDifferFromThePreviousMessage) {
  const Problem problem = testing::line_problem(3, 4);
  AgentState agent(problem, 0);
  Message msg;
  init_message(problem, agent, msg);
  AgentState::StagedRows staged;
  std::mt19937 rng(7);
  // The oracle: a copy of the rows at the previous publication and the
  // order in which rows first changed since.
  std::vector<AgentIndex> sent_z(4, kNone);
  std::vector<double> sent_y(4, 0.0);
  auto random_write = [&] {
    const auto j = static_cast<TaskIndex>(rng() % 4);
    const auto w = static_cast<AgentIndex>(rng() % 4) - 1;  // kNone, 0, 1, 2
    const double bid = w == kNone ? 0.0 : static_cast<double>(1 + rng() % 3);
    // Small ranges: many writes change a row back.
    if (agent.staging()) {
      agent.stage_belief(j, w, bid);
    } else {
      agent.set_belief(j, w, bid);
    }
  };
  for (Stamp round = 1; round <= 200; ++round) {
    for (int n = static_cast<int>(rng() % 4); n > 0; --n) random_write();  // building, releases
    std::vector<TaskIndex> first_changes;
    for (long long e = msg.published_events; e < agent.events(); ++e) {
      const TaskIndex j = agent.logged(e);
      if (std::find(first_changes.begin(), first_changes.end(), j) == first_changes.end()) {
        first_changes.push_back(j);
      }
    }
    publish(agent, round, msg);
    std::vector<TaskIndex> expected;
    for (const TaskIndex j : first_changes) {
      if (agent.z()[j] != sent_z[j] || agent.y()[j] != sent_y[j]) expected.push_back(j);
    }
    EXPECT_EQ(msg.delta, expected) << "round " << round;
    for (TaskIndex j = 0; j < 4; ++j) {
      sent_z[j] = agent.z()[j];
      sent_y[j] = agent.y()[j];
      EXPECT_EQ(msg.z[j], sent_z[j]);
      EXPECT_EQ(msg.y[j], sent_y[j]);
    }
    // The delivery phase: staged writes, invisible in the message's rows.
    agent.begin_staging(staged);
    for (int n = static_cast<int>(rng() % 4); n > 0; --n) random_write();
    for (TaskIndex j = 0; j < 4; ++j) {
      EXPECT_EQ(msg.z[j], sent_z[j]) << "round " << round;
      EXPECT_EQ(msg.y[j], sent_y[j]) << "round " << round;
    }
    std::vector<AgentState::Belief> current;
    for (TaskIndex j = 0; j < 4; ++j) current.push_back(agent.belief(j));
    agent.end_staging();
    agent.apply_staged();
    for (TaskIndex j = 0; j < 4; ++j) {
      EXPECT_EQ(agent.z()[j], current[static_cast<std::size_t>(j)].z);
      EXPECT_EQ(agent.y()[j], current[static_cast<std::size_t>(j)].y);
    }
  }
}

}  // namespace
}  // namespace teamtask::cbba
