#pragma once
// The mission's planners (docs/scenario.md "Planners"): what the simulator
// asks when a group of UAVs replans, and the five answers — `static` (SGA
// once at time 0, never again), `cbba`, `acbba` and `cnp` (the registered
// methods restarted over the group's radio links from the UAVs' current
// positions and times), and `central` (SGA at the ground station for the
// UAVs within its range).

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "mission/flight.hpp"
#include "model/scenario.hpp"

namespace teamtask::mission {

/// One replanning of a group, in the scenario's indices.
struct PlanRequest {
  double now = 0.0;
  std::vector<AgentIndex> agents;  ///< the group's UAVs
  std::vector<Point> from;         ///< per member: where its new plan starts
  std::vector<double> ready;       ///< per member: when (>= now; later while it serves a target)
  std::vector<TaskIndex> tasks;    ///< the open targets the group knows
  std::vector<AgentIndex> finder;  ///< per task: the member that found it, or kNone
  std::vector<std::pair<AgentIndex, AgentIndex>> links;  ///< radio links inside the group
};

struct PlanDecision {
  std::vector<std::vector<Service>> plans;  ///< per member: services in order, absolute starts
  long long messages = 0;
  long long bytes = 0;
  std::optional<double> agreement_s;  ///< simulated time the group took to agree, if modelled
};

/// Who replans together (docs/scenario.md "Planners").
enum class Grouping {
  once,     ///< static: every UAV present at time 0, once
  radio,    ///< each radio group on its own
  station,  ///< the UAVs within the ground station's range
};

class Planner {
 public:
  virtual ~Planner() = default;
  virtual std::string name() const = 0;
  virtual Grouping grouping() const = 0;
  /// A planner may keep state from one replan to the next (`acbba` keeps
  /// every UAV's consensus view, docs/scenario.md "Continuous ACBBA").
  virtual PlanDecision plan(const Scenario& scenario, const PlanRequest& request) = 0;
  /// The UAVs `noticed_by`, linked to UAV `failed` when it failed at `time`,
  /// noticed the failure (docs/scenario.md "Replanning").
  virtual void failure_noticed(AgentIndex /*failed*/, const std::vector<AgentIndex>& /*noticed_by*/,
                               double /*time*/) {}
  /// A hash of what the planner holds for UAV i beyond its Knowledge
  /// (0: nothing). Two UAVs whose hashes differ have something to agree on:
  /// a link-up between them is an epoch, and a group whose members differ
  /// replans.
  virtual std::uint64_t view_hash(AgentIndex /*i*/) const { return 0; }
};

/// Planner names make_planner accepts, in the docs' order.
std::vector<std::string> planner_names();

/// The planner called `name`; throws std::invalid_argument naming the
/// accepted ones otherwise.
std::unique_ptr<Planner> make_planner(const std::string& name);

/// The static instance of a request: the members with their new start and
/// ready time (home kept), the open targets, the group's radio links as the
/// network (`edges`, or `full` when `full_network`). Exposed for tests.
Problem request_problem(const Scenario& scenario, const PlanRequest& request, bool full_network);

/// Does the scenario's radio take time (a latency that is not exactly 0)?
/// Otherwise the decentralised planners run on their methods' default
/// latency and report an agreement time of 0 (docs/scenario.md "Radio").
bool timed_radio(const Scenario& scenario);

/// The `acbba` planner (planner_acbba.cpp): one consensus carried through the
/// mission (docs/scenario.md "Continuous ACBBA").
std::unique_ptr<Planner> make_continuous_acbba();

}  // namespace teamtask::mission
