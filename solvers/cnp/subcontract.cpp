// Sub-contracting (seed 1.2.5, `--subcontract`): a holder offers a task it
// holds at a reserve equal to what removing it costs its own path; a bid
// above reserve + epsilon wins, so every committed re-award raises the
// objective by more than epsilon (termination: docs/cnp.md).

#include <vector>

#include "model/motion.hpp"
#include "scoring/path_score.hpp"
#include "solvers/cnp/agent.hpp"

namespace teamtask::cnp {
namespace {

/// Do the fixed times of `path` respect docs/spec.md §2 for agent i (tolerance kTimeTolerance)?
bool times_feasible(const Problem& problem, AgentIndex i, const std::vector<TaskIndex>& path,
                    const std::vector<double>& times) {
  const teamtask::Agent& a = problem.agent(i);
  double ready = a.avail;
  Point at = a.start;
  for (std::size_t k = 0; k < path.size(); ++k) {
    const Task& t = problem.task(path[k]);
    const double arrive = arrival_time(problem, i, at, ready, path[k]);  // docs/spec.md §4
    if (times[k] + kTimeTolerance < arrive) return false;
    if (times[k] + kTimeTolerance < t.start || times[k] > t.end + kTimeTolerance) return false;
    ready = times[k] + t.duration;
    at = departure_point(problem, path[k], times[k]);
  }
  if (a.return_by && !path.empty()) {
    if (ready + scoring::travel_time(problem, i, at, a.home()) > *a.return_by + kTimeTolerance) {
      return false;
    }
  }
  return true;
}

}  // namespace

std::optional<double> ProtocolAgent::removal_loss(TaskIndex j, const Env& /*env*/) const {
  std::vector<TaskIndex> tasks(path_.tasks().begin(), path_.tasks().end());
  std::vector<double> times(path_.times().begin(), path_.times().end());
  const double before = scoring::evaluate_path(*problem_, self_, tasks, times).score();
  for (std::size_t k = 0; k < tasks.size(); ++k) {
    if (tasks[k] != j) continue;
    tasks.erase(tasks.begin() + static_cast<std::ptrdiff_t>(k));
    times.erase(times.begin() + static_cast<std::ptrdiff_t>(k));
    if (!times_feasible(*problem_, self_, tasks, times)) return std::nullopt;
    return before - scoring::evaluate_path(*problem_, self_, tasks, times).score();
  }
  return std::nullopt;
}

void ProtocolAgent::start_offer(TaskIndex j, Env& env) {
  if (!held_.contains(j) || releasing_) return;
  const std::optional<double> loss = removal_loss(j, env);
  const std::vector<AgentIndex> audience = env.bus.reachable_from(self_);
  if (!loss || audience.empty()) return;
  auction_ = Auction{.id = new_conversation(),
                     .task = j,
                     .kind = AuctionKind::subcontract,
                     .deadline = env.now + 2LL * env.bus.eccentricity(self_) + 1,
                     .expected = static_cast<int>(audience.size()),
                     .reserve = *loss};
  ++env.counters.auctions;
  send(Message{.type = Performative::cfp,
               .conversation = auction_->id,
               .receiver = kBroadcast,
               .task = j,
               .kind = AuctionKind::subcontract,
               .value = *loss,
               .deadline = auction_->deadline,
               .manager = held_.at(j)},
       env);
}

void ProtocolAgent::close_offer(Env& env) {
  Auction& a = *auction_;
  // The holder's path may have grown while the bids came in: price again.
  const std::optional<double> loss =
      held_.contains(a.task) ? removal_loss(a.task, env) : std::nullopt;
  AgentIndex winner = kNone;
  double best = 0.0;
  if (loss) {
    for (const Proposal& p : a.proposals) {
      if (!(p.bid > *loss + env.options.improvement_epsilon)) continue;
      if (winner == kNone || p.bid > best || (p.bid == best && p.bidder < winner)) {
        winner = p.bidder;
        best = p.bid;
      }
    }
  }
  if (winner == kNone) {
    for (const Proposal& p : a.proposals) {
      send(Message{.type = Performative::reject_proposal, .conversation = a.id,
                   .receiver = p.bidder, .task = a.task, .kind = a.kind},
           env);
    }
    auction_.reset();
    return;
  }
  a.reserve = *loss;
  releasing_ = a.task;  // busy until the awardee answers: the path stays as priced
  award(winner, best, env);
}

void ProtocolAgent::on_offer_answer(const Message& m, Env& env) {
  const TaskIndex j = auction_->task;
  const AgentIndex awardee = auction_->awardee;
  auction_.reset();
  releasing_.reset();
  if (m.type != Performative::inform_done) return;  // failure: keep the task
  const AgentIndex manager = held_.at(j);
  path_.remove(j);
  held_.erase(j);
  ++env.counters.transfers;
  ++env.counters.pass_changes;
  if (manager == self_) {
    managed_[j].state = TaskState::held;
    managed_[j].holder = awardee;
  } else {
    send(Message{.type = Performative::inform_transfer, .receiver = manager, .task = j,
                 .manager = manager, .holder = awardee},
         env);
  }
}

}  // namespace teamtask::cnp
