// The mission's `acbba` planner (docs/scenario.md "Continuous ACBBA"): one
// asynchronous consensus carried through the whole mission. Every UAV keeps
// its ACBBA view — per target the believed winner, the winning bid and the
// bid's time stamp — from one replan to the next; a replanning group runs
// ACBBA (solvers/acbba) from its members' views instead of from empty
// tables. Claims of UAVs outside the group stay in the views and are bid
// against by the decision table like any other (Johnson, Ponda, Choi & How
// 2011); they leave only when a newer entry or a noticed failure replaces
// them. Stamps live on one consensus clock that never runs backwards.

#include <algorithm>
#include <cstring>

#include "mission/knowledge.hpp"
#include "mission/planner.hpp"
#include "net/network.hpp"
#include "solvers/acbba/acbba.hpp"

namespace teamtask::mission {
namespace {

using acbba::Entry;

/// A key of one held claim (task, winner, bid): equal views hash equal.
std::uint64_t claim_key(TaskIndex j, const Entry& e) {
  std::uint64_t bits = 0;
  static_assert(sizeof(bits) == sizeof(e.bid));
  std::memcpy(&bits, &e.bid, sizeof(bits));
  return fact_key(fact_key(static_cast<std::uint64_t>(j)) ^ fact_key(static_cast<std::uint64_t>(e.winner) + 1) ^ bits);
}

class ContinuousAcbba : public Planner {
 public:
  std::string name() const override { return "acbba"; }
  Grouping grouping() const override { return Grouping::radio; }

  PlanDecision plan(const Scenario& s, const PlanRequest& r) override {
    const auto na = static_cast<std::size_t>(s.instance().num_agents());
    const auto nt = static_cast<std::size_t>(s.instance().num_tasks());
    if (views_.empty()) {
      views_.assign(na, std::vector<Entry>(nt));
      hashes_.assign(na, 0);
    }
    const double clock = std::max(r.now, clock_);
    // The run's agents: the group, and as passive agents the UAVs outside
    // it that hold a claim in a member's view on a target of the request.
    std::vector<char> in_group(na, 0);
    std::vector<char> taking(na, 0);
    for (const AgentIndex i : r.agents) in_group[static_cast<std::size_t>(i)] = taking[static_cast<std::size_t>(i)] = 1;
    for (const AgentIndex i : r.agents) {
      for (const TaskIndex j : r.tasks) {
        const AgentIndex w = view(i, j).winner;
        if (w != kNone) taking[static_cast<std::size_t>(w)] = 1;
      }
    }
    PlanRequest run{.now = r.now};
    std::vector<int> local(na, -1);
    std::vector<std::size_t> member_of(na, 0);
    for (std::size_t k = 0; k < r.agents.size(); ++k) member_of[static_cast<std::size_t>(r.agents[k])] = k;
    const Problem& p = s.instance();
    for (AgentIndex i = 0; i < p.num_agents(); ++i) {
      const auto u = static_cast<std::size_t>(i);
      if (taking[u] == 0) continue;
      local[u] = static_cast<int>(run.agents.size());
      run.agents.push_back(i);
      run.from.push_back(in_group[u] != 0 ? r.from[member_of[u]] : p.agent(i).start);
      run.ready.push_back(in_group[u] != 0 ? r.ready[member_of[u]] : p.agent(i).avail);
    }
    run.tasks = r.tasks;
    run.finder.assign(r.tasks.size(), kNone);
    run.links = r.links;
    const Problem problem = request_problem(s, run, /*full_network=*/false);

    acbba::Options options = network_options(s);
    options.clock_start = clock;
    options.passive.assign(run.agents.size(), 0);
    options.initial.assign(run.agents.size(), {});
    for (std::size_t k = 0; k < run.agents.size(); ++k) {
      const AgentIndex i = run.agents[k];
      if (in_group[static_cast<std::size_t>(i)] == 0) {
        options.passive[k] = 1;
        continue;
      }
      std::vector<Entry>& seed = options.initial[k];
      seed.resize(r.tasks.size());
      for (std::size_t m = 0; m < r.tasks.size(); ++m) {
        Entry e = view(i, r.tasks[m]);
        if (e.winner != kNone) e.winner = local[static_cast<std::size_t>(e.winner)];
        seed[m] = e;
      }
    }
    std::vector<std::vector<Entry>> after;
    const Solution solution = acbba::solve(problem, options, &after);

    // The members' views: the run's entries on the request's targets; the
    // rest (finished or expired targets) are dropped.
    for (std::size_t k = 0; k < run.agents.size(); ++k) {
      const auto i = static_cast<std::size_t>(run.agents[k]);
      if (in_group[i] == 0) continue;
      std::fill(views_[i].begin(), views_[i].end(), Entry{});
      for (std::size_t m = 0; m < r.tasks.size(); ++m) {
        Entry e = after[k][m];
        if (e.winner != kNone) e.winner = run.agents[static_cast<std::size_t>(e.winner)];
        views_[i][static_cast<std::size_t>(r.tasks[m])] = e;
      }
      rehash(i);
    }
    const auto& extra = solution.stats.extra;
    clock_ = clock + extra.at("quiescent_at_s");

    PlanDecision d;
    d.plans.resize(r.agents.size());
    for (std::size_t k = 0; k < run.agents.size(); ++k) {
      const auto i = static_cast<std::size_t>(run.agents[k]);
      if (in_group[i] == 0) continue;
      const AgentPlan& plan = solution.plans[k];
      for (std::size_t m = 0; m < plan.path.size(); ++m) {
        d.plans[member_of[i]].push_back(
            {.task = p.task_index(problem.task(plan.path[m]).id), .start = plan.times[m]});
      }
    }
    d.messages = solution.stats.messages.value_or(0);
    d.bytes = solution.stats.bytes.value_or(0);
    d.agreement_s = timed_radio(s) ? extra.at("simulated_time_s") : 0.0;
    return d;
  }

  void failure_noticed(AgentIndex failed, const std::vector<AgentIndex>& noticed_by, double time) override {
    if (views_.empty()) return;
    clock_ = std::max(clock_, time);
    for (const AgentIndex i : noticed_by) {
      bool changed = false;
      for (Entry& e : views_[static_cast<std::size_t>(i)]) {
        if (e.winner != failed) continue;
        e = {kNone, 0.0, clock_};  // a reset, stamped now (decision table rows 30-33 carry it on)
        changed = true;
      }
      if (changed) rehash(static_cast<std::size_t>(i));
    }
  }

  std::uint64_t view_hash(AgentIndex i) const override {
    return hashes_.empty() ? 0 : hashes_[static_cast<std::size_t>(i)];
  }

 private:
  Entry view(AgentIndex i, TaskIndex j) const {
    return views_[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
  }
  void rehash(std::size_t i) {
    std::uint64_t h = 0;
    for (std::size_t j = 0; j < views_[i].size(); ++j) {
      if (views_[i][j].winner != kNone) h ^= claim_key(static_cast<TaskIndex>(j), views_[i][j]);
    }
    hashes_[i] = h;
  }
  /// The scenario's radio as the registered `acbba` method reads it from
  /// the same options the other planners pass (planner.cpp): its latency
  /// when it takes time (else the method's default, 1 s, whose agreement
  /// time is not reported), bandwidth, loss, seed 1.
  static acbba::Options network_options(const Scenario& s) {
    const ScenarioNetwork& radio = s.data().network;
    acbba::Options o;
    o.network.latency = net::parse_latency(timed_radio(s) ? radio.latency : "1");
    if (timed_radio(s)) o.network.bandwidth = radio.bandwidth;
    o.network.loss = radio.loss;
    o.network.seed = 1;
    return o;
  }

  std::vector<std::vector<Entry>> views_;  ///< [UAV][target]
  std::vector<std::uint64_t> hashes_;      ///< [UAV] of its claims (task, winner, bid)
  double clock_ = 0.0;                     ///< the consensus clock: end of the last run
};

}  // namespace

std::unique_ptr<Planner> make_continuous_acbba() { return std::make_unique<ContinuousAcbba>(); }

}  // namespace teamtask::mission
