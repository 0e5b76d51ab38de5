#pragma once
// The result of a method (docs/spec.md §5): one path with execution times per agent,
// the model objective, a status, an optional proved bound and statistics.
// A small comparable value; solver-internal state lives in the solvers.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "model/problem.hpp"

namespace teamtask {

/// What the solve found (docs/spec.md §5 `status`).
enum class Status { converged, not_converged, optimal, feasible, infeasible, bound_only };

const char* to_string(Status s);
/// Parses a status name; nullopt when unknown.
std::optional<Status> parse_status(const std::string& name);

/// The plan of one agent, by task *index* (see Problem's index convention).
struct AgentPlan {
  std::vector<TaskIndex> path;  ///< tasks in execution order
  std::vector<double> times;    ///< execution start time of each task in `path`
  friend bool operator==(const AgentPlan&, const AgentPlan&) = default;
};

/// Run statistics. Counters a method does not have stay nullopt.
struct Stats {
  double runtime_s = 0.0;              ///< wall time of the solve, excluding I/O
  std::optional<long long> rounds;     ///< communication rounds (decentralized methods)
  std::optional<long long> messages;   ///< messages sent
  std::optional<long long> bytes;      ///< bytes sent (see the method's message size model)
  std::map<std::string, double> extra;  ///< further method-specific figures
};

/// One insertion a method made (eq. 2.2): the feasible window it saw and the
/// start time it chose, kept when a solve runs with `--record-insertions` so
/// that `teamtask verify --timing` can re-solve eq. 2.2 independently.
struct InsertionRecord {
  AgentIndex agent = kNone;  ///< (the record form holds ids)
  TaskIndex task = kNone;
  double lo = 0.0;      ///< window start
  double hi = 0.0;      ///< window end (may be below lo by the time tolerance)
  double time = 0.0;    ///< chosen start time
  double reward = 0.0;  ///< c_j(time) as the method computed it
  friend bool operator==(const InsertionRecord&, const InsertionRecord&) = default;
};

struct Solution {
  std::string instance;            ///< Problem::name()
  std::string method;              ///< e.g. "sga", "cbba"
  double objective = 0.0;          ///< model objective of `plans` (docs/spec.md §2)
  std::vector<AgentPlan> plans;    ///< one per agent, by agent index
  Status status = Status::converged;
  std::optional<double> bound;     ///< proved upper bound on the optimum, if any
  Stats stats;
  std::map<std::string, std::string> options;  ///< the options the method ran with
  std::vector<InsertionRecord> insertions;     ///< empty unless recorded
};

}  // namespace teamtask

namespace teamtask {

/// A solution as a file states it: agents and tasks by *id*, in file order,
/// unchecked. This is what `teamtask verify` reads and checks, so a solution
/// naming an unknown task is a verification failure, not a parse error.
struct AgentRecord {
  int id = 0;
  std::vector<int> path;       ///< task ids in execution order
  std::vector<double> times;   ///< execution start times
};

struct SolutionRecord {
  std::string instance;
  std::string method;
  double objective = 0.0;
  std::vector<AgentRecord> agents;
  Status status = Status::converged;
  std::optional<double> bound;
  Stats stats;
  std::map<std::string, std::string> options;
  std::vector<InsertionRecord> insertions;  ///< agent and task as ids
};

/// The record of `solution` for `problem` (indices mapped to ids, agents in id order).
SolutionRecord to_record(const Problem& problem, const Solution& solution);

}  // namespace teamtask
