// Manager role (seed 1.2.2 announcement, 1.2.4 awarding, 1.5): announce a
// task with a bid deadline, compare every proposal including the manager's
// own (the comparison tables of seed 1.6), award by the docs/spec.md §3 tie rule,
// inform the losers, and hold the award open until the winner answers.

#include "solvers/cnp/agent.hpp"

namespace teamtask::cnp {
namespace {

/// docs/spec.md §3: a bid (c, i) beats the current winner (y, z) iff z is none and
/// c > 0, or c > y, or c == y and i < z (exact comparison).
bool beats(double c, AgentIndex i, double y, AgentIndex z) {
  if (z == kNone) return c > 0.0;
  return c > y || (c == y && i < z);
}

}  // namespace

void ProtocolAgent::start_auction(const Queued& q, Env& env) {
  Managed& task = managed_[q.task];
  if (task.state == TaskState::held || task.state == TaskState::unknown ||
      task.state == TaskState::recovering) {
    return;  // someone holds it (or may): announcing again could make two holders
  }
  task.state = TaskState::auctioning;
  const std::vector<AgentIndex> audience = env.bus.reachable_from(self_);
  auction_ = Auction{.id = new_conversation(),
                     .task = q.task,
                     .kind = AuctionKind::allocation,
                     .deadline = env.now + 2LL * env.bus.eccentricity(self_) + 1,
                     .expected = static_cast<int>(audience.size()),
                     .attempt = q.attempt};
  ++env.counters.auctions;
  if (q.attempt > 0) ++env.counters.reannouncements;
  if (!audience.empty()) {
    send(Message{.type = Performative::cfp,
                 .conversation = auction_->id,
                 .receiver = kBroadcast,
                 .task = q.task,
                 .kind = AuctionKind::allocation,
                 .value = 0.0,
                 .deadline = auction_->deadline,
                 .manager = self_},
         env);
  }
}

void ProtocolAgent::close_bidding(Env& env) {
  Auction& a = *auction_;
  Managed& task = managed_[a.task];
  // The manager's own row of the comparison table, from its state now.
  RefuseReason why{};
  const scoring::Insertion own = bid_for(a.task, env, &why);
  if (own.feasible()) a.proposals.push_back({self_, own.marginal});

  AgentIndex winner = kNone;
  double best = 0.0;
  for (const Proposal& p : a.proposals) {
    if (beats(p.bid, p.bidder, best, winner)) {
      winner = p.bidder;
      best = p.bid;
    }
  }
  if (winner == kNone) {
    const bool missing = static_cast<int>(a.answered.size()) < a.expected;
    const int attempt = a.attempt;
    auction_.reset();
    if (missing && task.attempts < env.options.max_reannouncements) {
      ++task.attempts;  // a cfp or a proposal may have been lost: bounded retry
      task.state = TaskState::unannounced;
      queue_.push_front({.task = a.task, .kind = AuctionKind::allocation, .attempt = attempt + 1});
    } else {
      task.state = TaskState::unassigned;
    }
    return;
  }
  if (winner == self_) {
    // Expediting by the manager itself: its state has not changed since `own`.
    path_.insert(a.task, own.position, own.time);
    held_[a.task] = self_;
    task.state = TaskState::held;
    task.holder = self_;
    ++env.counters.pass_changes;
    for (const Proposal& p : a.proposals) {
      if (p.bidder != self_) {
        send(Message{.type = Performative::reject_proposal, .conversation = a.id,
                     .receiver = p.bidder, .task = a.task},
             env);
      }
    }
    auction_.reset();
    return;
  }
  award(winner, best, env);
}

void ProtocolAgent::award(AgentIndex winner, double /*bid*/, Env& env) {
  Auction& a = *auction_;
  for (const Proposal& p : a.proposals) {
    if (p.bidder != winner && p.bidder != self_) {
      send(Message{.type = Performative::reject_proposal, .conversation = a.id,
                   .receiver = p.bidder, .task = a.task, .kind = a.kind},
           env);
    }
  }
  a.awarding = true;
  a.awardee = winner;
  send(Message{.type = Performative::accept_proposal,
               .conversation = a.id,
               .receiver = winner,
               .task = a.task,
               .kind = a.kind,
               .value = a.reserve,
               .manager = a.kind == AuctionKind::allocation ? self_ : held_.at(a.task)},
       env);
  a.retransmit_at = env.now + 2LL * env.bus.hops(self_, winner) + 2;
}

void ProtocolAgent::retransmit_award(Env& env) {
  Auction& a = *auction_;
  if (env.bus.hops(self_, a.awardee) == kNone) {
    // The awardee is alive (crashes are handled in on_crash_known) but no
    // longer reachable: it may or may not hold the task. Never award again.
    ++env.counters.abandoned;
    if (a.kind == AuctionKind::allocation) {
      managed_[a.task].state = TaskState::unknown;
    } else {
      path_.remove(a.task);  // the holder yields, so at most the awardee holds it
      held_.erase(a.task);
      releasing_.reset();
    }
    auction_.reset();
    return;
  }
  ++env.counters.retransmissions;
  send(Message{.type = Performative::accept_proposal,
               .conversation = a.id,
               .receiver = a.awardee,
               .task = a.task,
               .kind = a.kind,
               .value = a.reserve,
               .manager = a.kind == AuctionKind::allocation ? self_ : held_.at(a.task)},
       env);
  a.retransmit_at = env.now + 2LL * env.bus.hops(self_, a.awardee) + 2;
}

void ProtocolAgent::on_award_answer(const Message& m, Env& env) {
  const TaskIndex j = auction_->task;
  auction_.reset();
  if (m.type == Performative::inform_done) {
    Managed& task = managed_[j];
    task.state = TaskState::held;
    task.holder = m.sender;
    ++env.counters.pass_changes;
    return;
  }
  finish_allocation_failure(j);
}

void ProtocolAgent::finish_allocation_failure(TaskIndex j) {
  // Evidence that nobody holds j: the awardee answered failure (it did not
  // insert) or crashed (crashed agents end idle). Re-announce, boundedly.
  Managed& task = managed_[j];
  task.holder = kNone;
  if (task.failures < 4 * problem_->num_agents() + 8) {
    ++task.failures;
    task.state = TaskState::unannounced;
    queue_.push_front({.task = j, .kind = AuctionKind::allocation, .attempt = 1});
  } else {
    task.state = TaskState::unassigned;
  }
}

}  // namespace teamtask::cnp
