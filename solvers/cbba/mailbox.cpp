#include "solvers/cbba/mailbox.hpp"

#include <algorithm>
#include <cassert>

namespace teamtask::cbba {

void init_message(const Problem& problem, AgentState& sender, Message& msg, Rows rows) {
  assert(sender.events() == 0);
  msg.sender = sender.self();
  msg.round = 0;
  msg.rows = rows;
  if (rows == Rows::copied) {
    const auto nt = static_cast<std::size_t>(problem.num_tasks());
    msg.z_copy.assign(nt, kNone);
    msg.y_copy.assign(nt, 0.0);
    msg.z = msg.z_copy;
    msg.y = msg.y_copy;
  } else {
    sender.track_publication();
    msg.z = sender.z();
    msg.y = sender.y();
  }
  msg.s.assign(static_cast<std::size_t>(problem.num_agents()), 0);
  msg.delta.clear();
  msg.own.clear();
  msg.others_max = 0;
  msg.complete_since = kNever;
  msg.published_events = 0;
}

void publish(AgentState& agent, Stamp round, Message& msg) {
  assert(agent.self() == msg.sender);
  msg.round = round;
  // The rows changed since the previous message, in the order of their
  // first change, unless they are back at the value that message had.
  msg.delta.clear();
  if (msg.rows == Rows::copied) {
    // The logged rows since the previous message that differ from its copy.
    for (long long e = msg.published_events; e < agent.events(); ++e) {
      const TaskIndex j = agent.logged(e);
      const AgentIndex zj = agent.z()[j];
      if (msg.z_copy[j] == zj && msg.y_copy[j] == agent.y()[j]) continue;  // already sent / changed back
      msg.delta.push_back(j);
      msg.z_copy[j] = zj;
      msg.y_copy[j] = agent.y()[j];
    }
    msg.z = msg.z_copy;
    msg.y = msg.y_copy;
  } else {
    for (const AgentState::Row& r : agent.unpublished()) {
      const auto j = static_cast<std::size_t>(r.task);
      if (agent.z()[j] != r.z || agent.y()[j] != r.y) msg.delta.push_back(r.task);
    }
    agent.mark_published();
    msg.z = agent.z();
    msg.y = agent.y();
  }
  // As AgentState::mark_published: the early rounds' long lists are not kept.
  if (msg.delta.capacity() > 4 * msg.delta.size() + 64) msg.delta.shrink_to_fit();
  std::copy(agent.s().begin(), agent.s().end(), msg.s.begin());
  msg.others_max = 0;
  for (AgentIndex a = 0; a < static_cast<AgentIndex>(msg.s.size()); ++a) {
    if (a != msg.sender) msg.others_max = std::max(msg.others_max, msg.s[static_cast<std::size_t>(a)]);
  }
  msg.own.clear();
  for (TaskIndex j = agent.first_won(msg.sender); j != kNone; j = agent.next_won(j)) {
    msg.own.push_back({j, agent.y()[static_cast<std::size_t>(j)]});
  }
  msg.complete_since = agent.complete_since;
  msg.published_events = agent.events();
}

}  // namespace teamtask::cbba
