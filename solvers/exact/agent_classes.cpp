#include "solvers/exact/agent_classes.hpp"

namespace teamtask::exact {
namespace {

bool same_envelopes(const std::vector<RewardEnvelope>& a, const std::vector<RewardEnvelope>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (a[k].t != b[k].t || a[k].suffix != b[k].suffix || a[k].hi != b[k].hi) return false;
  }
  return true;
}

/// The attributes of the agent that the re-timing (timing::retime_path),
/// the path scoring and the moving-target intercepts read from the problem.
bool same_agent(const Agent& a, const Agent& b) {
  return a.avail == b.avail && a.start == b.start && a.velocity == b.velocity && a.fuel == b.fuel &&
         a.return_by == b.return_by && a.home() == b.home();
}

}  // namespace

// same_pricing compares every member of AgentGraph: a member added there
// must be compared here too, or agents that differ in it would share
// columns. The size check stops the build until this function is revisited
// (the x86-64 layout of libstdc++ in release mode; other layouts skip it).
#if defined(__x86_64__) && defined(__linux__) && !defined(_GLIBCXX_DEBUG)
static_assert(sizeof(AgentGraph) == 576, "AgentGraph changed: compare its new members in same_pricing, then update the size");
#endif

bool same_pricing(const AgentGraph& a, const AgentGraph& b) {
  if (a.problem != b.problem || a.problem == nullptr) return false;
  if (!same_agent(a.problem->agent(a.agent), a.problem->agent(b.agent))) return false;
  return a.max_bundle == b.max_bundle && a.num_tasks == b.num_tasks && a.tasks == b.tasks &&
         a.usable == b.usable && a.avail == b.avail && a.has_return == b.has_return &&
         a.return_by == b.return_by && a.path_fuel == b.path_fuel && a.start_time == b.start_time &&
         a.end_time == b.end_time && a.duration == b.duration && a.value == b.value &&
         a.discount == b.discount && a.travel_from_start == b.travel_from_start &&
         a.travel_home == b.travel_home && a.task_fuel == b.task_fuel && a.leg_fuel == b.leg_fuel &&
         a.home_fuel == b.home_fuel && a.min_in_travel == b.min_in_travel &&
         a.min_in_fuel == b.min_in_fuel && a.triangle == b.triangle && a.slack == b.slack &&
         a.earliest == b.earliest && a.moving == b.moving && a.margin == b.margin &&
         a.start_point == b.start_point && a.home_point == b.home_point && a.retime == b.retime &&
         a.plain == b.plain && same_envelopes(a.envelope, b.envelope) && a.travel == b.travel;
}

std::vector<std::vector<AgentIndex>> agent_classes(const std::vector<AgentGraph>& graphs, bool share) {
  std::vector<std::vector<AgentIndex>> classes;
  for (std::size_t i = 0; i < graphs.size(); ++i) {
    const auto agent = static_cast<AgentIndex>(i);
    bool placed = false;
    for (std::vector<AgentIndex>& c : classes) {
      if (share && same_pricing(graphs[static_cast<std::size_t>(c.front())], graphs[i])) {
        c.push_back(agent);
        placed = true;
        break;
      }
    }
    if (!placed) classes.push_back({agent});
  }
  return classes;
}

}  // namespace teamtask::exact
