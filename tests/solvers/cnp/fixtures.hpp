#pragma once
// Hand-made instances and helpers for the CNP message-trace tests.

#include <vector>

#include "model/problem.hpp"
#include "model/solution.hpp"
#include "solvers/cnp/cnp.hpp"

namespace teamtask::cnp::testing {

Agent agent_at(int id, double x, double y, const char* type = "quad", double fuel = 0.1);
Task task_at(int id, double x, double y, double value = 100.0, double start = 0.0,
             double end = 1000.0);

/// Three agents on a line (x = 0, 100, 200), full network; agent 1 is a
/// "relay" that performs nothing; one task at x = 90, so agent 1 manages it
/// (nearest) and must contract it out. Bids: agent 0 91, agent 2 89.
Problem stage_problem();

/// The `send` / `lost` events of a trace as (performative, hop_from, hop_to).
struct Hop {
  Performative type;
  AgentIndex from;
  AgentIndex to;
  long long time;
  friend bool operator==(const Hop&, const Hop&) = default;
};
std::vector<Hop> sends(const std::vector<TraceEvent>& trace, TraceEvent::Kind kind = TraceEvent::Kind::send);
/// Number of events of `type` of `kind`.
int count(const std::vector<TraceEvent>& trace, Performative type,
          TraceEvent::Kind kind = TraceEvent::Kind::send);

/// Holder of task j in the solution, kNone when unassigned; fails the test on two holders.
AgentIndex holder(const Solution& s, TaskIndex j);
/// Checker verdict (empty string when accepted).
std::string check(const Problem& p, const Solution& s);

/// Best objective over every conflict-free assignment (exhaustive; tiny instances).
double brute_force_optimum(const Problem& p);

}  // namespace teamtask::cnp::testing
