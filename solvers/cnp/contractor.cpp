// Contractor role (seed 1.2.3 bidding, 1.2.5 expediting, 1.6): decide
// whether it is capable (type, capacity L_t, a feasible insertion), propose
// the marginal insertion score or refuse; on an award, insert the task at its
// best position *now* (re-computed) or answer failure.

#include "solvers/cnp/agent.hpp"

namespace teamtask::cnp {

scoring::Insertion ProtocolAgent::bid_for(TaskIndex j, const Env& /*env*/, RefuseReason* why) const {
  if (releasing_) {
    *why = RefuseReason::busy;
  } else if (held_.contains(j)) {
    *why = RefuseReason::held;
  } else if (!problem_->compatible(self_, j)) {
    *why = RefuseReason::incapable;
  } else if (path_.size() >= problem_->max_bundle()) {
    *why = RefuseReason::full;
  } else {
    const scoring::Insertion ins = path_.best_insertion(j);
    if (!ins.feasible()) *why = RefuseReason::infeasible;
    return ins;
  }
  return {};
}

void ProtocolAgent::on_cfp(const Message& m, Env& env) {
  if (m.sender == self_) return;
  RefuseReason why{};
  const scoring::Insertion ins = bid_for(m.task, env, &why);
  // Allocation: a task is taken only for a positive marginal (docs/spec.md §3).
  // Sub-contract: only a bid that beats the holder's removal loss improves.
  const double threshold = m.kind == AuctionKind::allocation
                               ? 0.0
                               : m.value + env.options.improvement_epsilon;
  Message reply{.conversation = m.conversation, .receiver = m.sender, .task = m.task,
                .kind = m.kind};
  if (ins.feasible() && ins.marginal > threshold) {
    reply.type = Performative::propose;
    reply.value = ins.marginal;
  } else {
    reply.type = Performative::refuse;
    reply.reason = ins.feasible() ? RefuseReason::unprofitable : why;
  }
  send(reply, env);
}

void ProtocolAgent::on_accept(const Message& m, Env& env) {
  if (const auto it = replies_.find(m.conversation); it != replies_.end()) {
    send(it->second, env);  // a retransmitted award: answer as before, never insert twice
    return;
  }
  RefuseReason why{};
  const scoring::Insertion ins = bid_for(m.task, env, &why);
  const double threshold = m.kind == AuctionKind::allocation
                               ? 0.0
                               : m.value + env.options.improvement_epsilon;
  Message reply{.conversation = m.conversation, .receiver = m.sender, .task = m.task,
                .kind = m.kind};
  if (ins.feasible() && ins.marginal > threshold) {
    path_.insert(m.task, ins.position, ins.time);
    held_[m.task] = m.manager;
    reply.type = Performative::inform_done;
    reply.value = ins.time;
  } else {
    reply.type = Performative::failure;  // the bid no longer holds (seed 1.2.5)
  }
  reply.sender = self_;
  replies_[m.conversation] = reply;
  send(reply, env);
}

void ProtocolAgent::on_query(const Message& m, Env& env) {
  Message reply{.type = Performative::inform_ref, .conversation = m.conversation,
                .receiver = m.sender};
  for (const TaskIndex j : m.tasks) {
    if (const auto it = held_.find(j); it != held_.end()) {
      it->second = m.sender;  // the querier manages j from now on
      reply.tasks.push_back(j);
    }
  }
  send(reply, env);
}

}  // namespace teamtask::cnp
