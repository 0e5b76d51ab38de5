#include "solvers/cbba/mailbox.hpp"

#include <algorithm>

namespace teamtask::cbba {

void init_message(const Problem& problem, AgentIndex sender, Message& msg) {
  const auto nt = static_cast<std::size_t>(problem.num_tasks());
  msg.sender = sender;
  msg.round = 0;
  msg.z.assign(nt, kNone);
  msg.y.assign(nt, 0.0);
  msg.s.assign(static_cast<std::size_t>(problem.num_agents()), 0);
  msg.delta.clear();
  msg.known.clear();
  msg.known_pos.assign(nt, -1);
  msg.complete_since = kNever;
  msg.published_events = 0;
}

void publish(const AgentState& agent, Stamp round, Message& msg) {
  msg.round = round;
  msg.delta.clear();
  const long long now = agent.events();
  for (long long e = msg.published_events; e < now; ++e) {
    const TaskIndex j = agent.logged(e);
    const AgentIndex zj = agent.z()[j];
    if (msg.z[j] == zj && msg.y[j] == agent.y()[j]) continue;  // already sent / changed back
    msg.delta.push_back(j);
    if (zj != kNone && msg.known_pos[j] < 0) {
      msg.known_pos[j] = static_cast<int>(msg.known.size());
      msg.known.push_back(j);
    } else if (zj == kNone && msg.known_pos[j] >= 0) {
      const int p = msg.known_pos[j];
      const TaskIndex last = msg.known.back();
      msg.known[static_cast<std::size_t>(p)] = last;
      msg.known_pos[last] = p;
      msg.known.pop_back();
      msg.known_pos[j] = -1;
    }
    msg.z[j] = zj;
    msg.y[j] = agent.y()[j];
  }
  std::copy(agent.s().begin(), agent.s().end(), msg.s.begin());
  msg.complete_since = agent.complete_since;
  msg.published_events = now;
}

}  // namespace teamtask::cbba
