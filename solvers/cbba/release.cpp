#include "solvers/cbba/release.hpp"

namespace teamtask::cbba {

int release_outbid(AgentState& agent) {
  const AgentIndex i = agent.self();
  const std::vector<TaskIndex>& bundle = agent.bundle();
  const int size = static_cast<int>(bundle.size());
  int first_lost = size;
  for (int n = 0; n < size; ++n) {
    if (agent.z()[bundle[n]] != i) {
      first_lost = n;
      break;
    }
  }
  if (first_lost == size) return 0;
  for (int n = first_lost + 1; n < size; ++n) {
    const TaskIndex j = bundle[n];
    if (agent.z()[j] == i) agent.set_belief(j, kNone, 0.0);  // eq. 2.7
  }
  agent.truncate_bundle(first_lost);  // eq. 2.8
  return size - first_lost;
}

}  // namespace teamtask::cbba
