#pragma once
// Field-by-field equality of problem data and solution records for the io
// tests (the model types have no operator==). Doubles compare exactly: the
// writer must round-trip them bit for bit.

#include <gtest/gtest.h>

#include "model/problem.hpp"
#include "model/solution.hpp"

namespace teamtask::test {

inline void expect_same_point(const Point& a, const Point& b) {
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.z, b.z);
}

inline void expect_same_data(const Problem::Data& a, const Problem::Data& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.max_bundle, b.max_bundle);
  EXPECT_EQ(a.fuel_model, b.fuel_model);
  ASSERT_EQ(a.agents.size(), b.agents.size());
  for (std::size_t i = 0; i < a.agents.size(); ++i) {
    SCOPED_TRACE("agent " + std::to_string(i));
    const Agent& x = a.agents[i];
    const Agent& y = b.agents[i];
    EXPECT_EQ(x.id, y.id);
    EXPECT_EQ(x.type, y.type);
    EXPECT_EQ(x.avail, y.avail);
    expect_same_point(x.start, y.start);
    EXPECT_EQ(x.velocity, y.velocity);
    EXPECT_EQ(x.fuel, y.fuel);
    EXPECT_EQ(x.return_by, y.return_by);
    EXPECT_EQ(x.return_to, y.return_to);
  }
  ASSERT_EQ(a.tasks.size(), b.tasks.size());
  for (std::size_t j = 0; j < a.tasks.size(); ++j) {
    SCOPED_TRACE("task " + std::to_string(j));
    const Task& x = a.tasks[j];
    const Task& y = b.tasks[j];
    EXPECT_EQ(x.id, y.id);
    EXPECT_EQ(x.type, y.type);
    EXPECT_EQ(x.value, y.value);
    EXPECT_EQ(x.start, y.start);
    EXPECT_EQ(x.end, y.end);
    EXPECT_EQ(x.duration, y.duration);
    expect_same_point(x.pos, y.pos);
    EXPECT_EQ(x.discount, y.discount);
    EXPECT_EQ(x.vel, y.vel);
    EXPECT_TRUE(x.score == y.score) << "score of task " << x.id;
  }
  EXPECT_EQ(a.compatibility, b.compatibility);
  EXPECT_EQ(a.network.kind, b.network.kind);
  EXPECT_EQ(a.network.range, b.network.range);
  EXPECT_EQ(a.network.edges, b.network.edges);
  EXPECT_EQ(a.distance, b.distance);
  EXPECT_EQ(a.extensions, b.extensions);
}

inline void expect_same_record(const SolutionRecord& a, const SolutionRecord& b) {
  EXPECT_EQ(a.instance, b.instance);
  EXPECT_EQ(a.method, b.method);
  EXPECT_EQ(a.objective, b.objective);
  ASSERT_EQ(a.agents.size(), b.agents.size());
  for (std::size_t i = 0; i < a.agents.size(); ++i) {
    EXPECT_EQ(a.agents[i].id, b.agents[i].id);
    EXPECT_EQ(a.agents[i].path, b.agents[i].path);
    EXPECT_EQ(a.agents[i].times, b.agents[i].times);
  }
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.bound, b.bound);
  EXPECT_EQ(a.stats.runtime_s, b.stats.runtime_s);
  EXPECT_EQ(a.stats.rounds, b.stats.rounds);
  EXPECT_EQ(a.stats.messages, b.stats.messages);
  EXPECT_EQ(a.stats.bytes, b.stats.bytes);
  EXPECT_EQ(a.stats.extra, b.stats.extra);
  EXPECT_EQ(a.options, b.options);
  EXPECT_TRUE(a.insertions == b.insertions) << "x-insertions differ";
}

}  // namespace teamtask::test
