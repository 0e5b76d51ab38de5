#include "mission/simulator.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <stdexcept>

#include "mission/knowledge.hpp"
#include "mission/radio.hpp"
#include "mission/timeline.hpp"
#include "model/motion.hpp"

namespace teamtask::mission {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double length(const Motion& m) { return std::hypot(m.v.x, m.v.y, m.v.z) * (m.t1 - m.t0); }

struct Uav {
  enum class State { absent, active, failed };
  State state = State::absent;
  Timeline line;
  std::size_t next = 0;       ///< services of the plan already started
  double busy_until = -kInf;  ///< end of the service it started last
  Point at;                   ///< where the fuel accounting's current leg starts
  double ready = 0.0;         ///< and when
  double fuel = 0.0;
  double reward = 0.0;
  bool moved = false;         ///< has it left its start (for the flight home)
  bool dirty = false;         ///< must replan at this epoch
  bool station_saw_failure = false;  ///< linked to the station when it failed
  Knowledge know;
};

/// The pair caches key on the timelines' versions (a contact stays valid
/// while neither track changes after "now").
struct Contact {
  int version_a = -1;
  int version_b = -1;
  double time = kInf;
};

/// Does `all` tell u something its plan must react to: an open target it
/// does not know, or that a target left in its plan is finished?
bool news(const Uav& u, const Knowledge& all) {
  for (std::size_t j = 0; j < all.known.size(); ++j) {
    if (all.known[j] != 0 && all.done[j] == 0 && u.know.known[j] == 0) return true;
  }
  const std::vector<Service>& plan = u.line.plan();
  for (std::size_t k = u.next; k < plan.size(); ++k) {
    const auto j = static_cast<std::size_t>(plan[k].task);
    if (all.done[j] != 0 && u.know.done[j] == 0) return true;
  }
  return false;
}

/// Is target j in the part of u's plan not started yet?
bool plans(const Uav& u, TaskIndex j) {
  const std::vector<Service>& plan = u.line.plan();
  for (std::size_t k = u.next; k < plan.size(); ++k) {
    if (plan[k].task == j) return true;
  }
  return false;
}

class Mission {
 public:
  Mission(const Scenario& s, const SimulationOptions& o)
      : s_(s), p_(s.instance()), options_(o), planner_(make_planner(o.planner)) {}

  Simulation run();

 private:
  std::size_t na() const { return static_cast<std::size_t>(p_.num_agents()); }
  std::size_t nt() const { return static_cast<std::size_t>(p_.num_tasks()); }
  Uav& uav(AgentIndex i) { return uavs_[static_cast<std::size_t>(i)]; }
  bool silenced(AgentIndex i, double t) const;
  /// What UAV i knows and what its planner holds for it (Planner::view_hash).
  std::uint64_t node_hash(AgentIndex i) const {
    return uavs_[static_cast<std::size_t>(i)].know.hash ^ planner_->view_hash(i);
  }
  bool station_on(double t) const {
    return s_.data().station && !(s_.data().station->fails_at && t >= *s_.data().station->fails_at);
  }

  void activate(AgentIndex i, double t);
  void fail(AgentIndex i, double t);
  void announce_to_all(TaskIndex j, bool cancelled);
  std::vector<Radio> radios(double t) const;
  double next_detection(double t, std::vector<std::pair<TaskIndex, AgentIndex>>& found);
  double next_link_up(double t);
  void execute_services(double until, bool inclusive);
  void merge_and_replan(double t, const std::string& cause);
  void replan(double t, const std::vector<AgentIndex>& group, const Knowledge& know,
              const std::vector<std::pair<AgentIndex, AgentIndex>>& links, const std::string& cause,
              const std::vector<char>& committed = {});
  void finish(AgentIndex i, double t);
  void report(double t, bool force);
  // The steps of run().
  void start();
  void notice_failure(AgentIndex i, double t);
  void happen(double t, std::size_t& e, const std::vector<std::pair<TaskIndex, AgentIndex>>& found,
              std::string& cause);
  double next_epoch(double t, std::size_t e, std::vector<std::pair<TaskIndex, AgentIndex>>& found,
                    std::string& cause);
  void plan_at(double t, const std::string& cause);
  void close();

  const Scenario& s_;
  const Problem& p_;
  SimulationOptions options_;
  std::unique_ptr<Planner> planner_;
  Simulation sim_;
  std::vector<Uav> uavs_;
  std::vector<char> served_;
  std::vector<char> detected_;
  std::vector<AgentIndex> finder_;
  std::vector<Contact> sensing_;  ///< per (task, agent)
  std::vector<Contact> links_;    ///< per (agent, agent) and (agent, station)
  Knowledge station_;
  bool station_dirty_ = false;  ///< a UAV it reached failed with services left
  std::vector<double> announced_;  ///< per task: announced_at or +inf (hidden)
  std::chrono::steady_clock::time_point last_report_ = std::chrono::steady_clock::now();
};

bool Mission::silenced(AgentIndex i, double t) const {
  const int id = p_.agent(i).id;
  for (const ScenarioEvent& e : s_.events()) {
    if (e.kind != ScenarioEventKind::comm_blackout || t < e.time || t >= e.until) continue;
    if (e.agents.empty() || std::find(e.agents.begin(), e.agents.end(), id) != e.agents.end())
      return true;
  }
  return false;
}

void Mission::activate(AgentIndex i, double t) {
  Uav& u = uav(i);
  const Agent& a = p_.agent(i);
  u.state = Uav::State::active;
  u.line = Timeline(s_, i, t);
  u.at = a.start;
  u.ready = std::max(a.avail, t);
  u.know = Knowledge(nt());
  // The command channel's news so far (docs/scenario.md "Knowledge").
  for (TaskIndex j = 0; j < p_.num_tasks(); ++j) {
    if (announced_[static_cast<std::size_t>(j)] <= t) u.know.learn(j);
    if (const std::optional<double> c = s_.cancelled_at(j); c && *c <= t) u.know.finish(j);
  }
  u.line.replace({}, a.start, u.ready, s_.horizon(), false);
  u.dirty = true;
}

void Mission::announce_to_all(TaskIndex j, bool cancelled) {
  for (Uav& u : uavs_) {
    if (u.state != Uav::State::active) continue;
    if (cancelled) {
      if (plans(u, j)) u.dirty = true;
      u.know.finish(j);
    } else if (u.know.learn(j) && u.know.done[static_cast<std::size_t>(j)] == 0) {
      u.dirty = true;
    }
  }
  if (cancelled) {
    station_.finish(j);
  } else {
    station_.learn(j);
  }
}

std::vector<Radio> Mission::radios(double t) const {
  std::vector<Radio> out;
  for (AgentIndex i = 0; i < p_.num_agents(); ++i) {
    const Uav& u = uavs_[static_cast<std::size_t>(i)];
    out.push_back({.pos = u.state == Uav::State::active ? u.line.position(t) : Point{},
                   .range = s_.comm_range(i),
                   .on = u.state == Uav::State::active && !silenced(i, t)});
  }
  if (s_.data().station) {
    out.push_back({.pos = s_.data().station->pos, .range = s_.data().station->comm_range, .on = station_on(t)});
  }
  return out;
}

double Mission::next_detection(double t, std::vector<std::pair<TaskIndex, AgentIndex>>& found) {
  double best = kInf;
  found.clear();
  for (TaskIndex j = 0; j < p_.num_tasks(); ++j) {
    if (!s_.hidden(j) || detected_[static_cast<std::size_t>(j)] != 0) continue;
    const double gone = std::min(s_.horizon(), s_.cancelled_at(j).value_or(kInf));
    if (gone < t) continue;
    const std::vector<Motion> target{
        {.p0 = p_.task(j).pos, .v = p_.task(j).vel.value_or(Point{}), .t0 = 0.0, .t1 = gone}};
    for (AgentIndex i = 0; i < p_.num_agents(); ++i) {
      const Uav& u = uavs_[static_cast<std::size_t>(i)];
      if (u.state != Uav::State::active) continue;
      Contact& c = sensing_[static_cast<std::size_t>(j) * na() + static_cast<std::size_t>(i)];
      if (c.version_a != u.line.version()) {
        c.version_a = u.line.version();
        c.time = first_contact(u.line.flight().segments, target, s_.sensing_range(i), t, gone)
                     .value_or(kInf);
      }
      if (c.time < best) {
        best = c.time;
        found.assign(1, {j, i});
      } else if (c.time == best && best < kInf && found.back().first != j) {
        found.emplace_back(j, i);
      }
    }
  }
  return best;
}

double Mission::next_link_up(double t) {
  // Link-ups only matter between nodes that know different things; the
  // station is node na() (docs/scenario.md "Knowledge").
  const Grouping g = planner_->grouping();
  if (g == Grouping::once) return kInf;
  const std::size_t nodes = na() + 1;
  double best = kInf;
  const auto consider = [&](std::size_t a, std::size_t b, const std::vector<Motion>& ta,
                            const std::vector<Motion>& tb, int va, int vb,
                            const std::optional<double>& range) {
    if (!range) return;  // unlimited radios are linked whenever both are on
    Contact& c = links_[a * nodes + b];
    if (c.version_a != va || c.version_b != vb || c.time <= t) {
      c.version_a = va;
      c.version_b = vb;
      c.time = first_contact(ta, tb, *range, t, s_.horizon()).value_or(kInf);
      if (c.time <= t) c.time = kInf;  // linked now (a rounding tie): nothing to wait for
    }
    // A contact inside a blackout waits for the blackout's end, itself an epoch.
    if (c.time < best && !silenced(static_cast<AgentIndex>(a), c.time) &&
        (b == na() || !silenced(static_cast<AgentIndex>(b), c.time))) {
      best = c.time;
    }
  };
  for (std::size_t a = 0; a < na(); ++a) {
    const Uav& ua = uavs_[a];
    if (ua.state != Uav::State::active) continue;
    if (g == Grouping::station) {
      if (!station_on(t) || ua.know.hash == station_.hash) continue;
      const GroundStation& st = *s_.data().station;
      const std::vector<Motion> at{
          {.p0 = st.pos, .v = {}, .t0 = 0.0, .t1 = st.fails_at.value_or(s_.horizon())}};
      consider(a, na(), ua.line.flight().segments, at, ua.line.version(), 0,
               link_range(s_.comm_range(static_cast<AgentIndex>(a)), st.comm_range));
      continue;
    }
    for (std::size_t b = a + 1; b < na(); ++b) {
      const Uav& ub = uavs_[b];
      if (ub.state != Uav::State::active || node_hash(static_cast<AgentIndex>(a)) == node_hash(static_cast<AgentIndex>(b)))
        continue;
      consider(a, b, ua.line.flight().segments, ub.line.flight().segments, ua.line.version(),
               ub.line.version(),
               link_range(s_.comm_range(static_cast<AgentIndex>(a)),
                          s_.comm_range(static_cast<AgentIndex>(b))));
    }
  }
  return best;
}

void Mission::execute_services(double until, bool inclusive) {
  struct Due {
    double time;
    AgentIndex agent;
  };
  std::vector<Due> due;
  for (AgentIndex i = 0; i < p_.num_agents(); ++i) {
    const Uav& u = uav(i);
    if (u.state != Uav::State::active) continue;
    for (std::size_t k = u.next; k < u.line.service_at().size(); ++k) {
      const double at = u.line.service_at()[k];
      if (at > until || (!inclusive && at == until)) break;
      due.push_back({at, i});
    }
  }
  // In time order across UAVs (ties: agent index), so the first to start a
  // target serves it and any later one is an execution conflict.
  std::stable_sort(due.begin(), due.end(), [](const Due& a, const Due& b) {
    return a.time < b.time || (a.time == b.time && a.agent < b.agent);
  });
  for (const Due& d : due) {
    Uav& u = uav(d.agent);
    const Agent& agent = p_.agent(d.agent);
    const TaskIndex j = u.line.plan()[u.next].task;
    const Task& task = p_.task(j);
    const double start = d.time;
    ++u.next;
    ServiceRecord r{.agent = d.agent, .task = j, .start = start, .reward = 0.0,
                    .outcome = ServiceOutcome::served};
    if (p_.fuel_model() == FuelModel::path) {
      // As scoring accumulates a path's fuel (docs/spec.md §2), so that an
      // unchanged plan reproduces its objective exactly.
      u.fuel += agent.fuel * (p_.moves(j) ? flown_to(p_, d.agent, u.at, u.ready, j, start) +
                                                follow_distance(p_, j)
                                          : p_.distance(u.at, task.pos));
    }
    u.at = departure_point(p_, j, start);
    u.ready = start + task.duration;
    u.busy_until = u.ready;
    u.moved = true;
    u.know.finish(j);
    const std::optional<double> cancelled = s_.cancelled_at(j);
    Metrics& m = sim_.metrics;
    if (cancelled && start >= *cancelled) {
      r.outcome = ServiceOutcome::cancelled;
      ++m.cancelled_visits;
    } else if (served_[static_cast<std::size_t>(j)] != 0) {
      r.outcome = ServiceOutcome::already_served;
      ++m.served_twice;
    } else {
      served_[static_cast<std::size_t>(j)] = 1;
      r.reward = reward_at(task, start);
      u.reward += r.reward;
      if (p_.fuel_model() == FuelModel::constant)
        u.fuel += agent.fuel * p_.distance(agent.start, task.pos);
      ++m.served;
    }
    sim_.services.push_back(r);
  }
}

void Mission::replan(double t, const std::vector<AgentIndex>& group, const Knowledge& know,
                     const std::vector<std::pair<AgentIndex, AgentIndex>>& links,
                     const std::string& cause, const std::vector<char>& committed) {
  PlanRequest request{.now = t};
  for (const AgentIndex i : group) {
    Uav& u = uav(i);
    u.dirty = false;
    const bool serving = u.busy_until > t;
    const double cut = serving ? u.busy_until : t;
    if (!serving && p_.fuel_model() == FuelModel::path) {
      // The leg flown toward a service the new plan may drop.
      const Flight& f = u.line.flight();
      for (std::size_t g = 0; g < f.segments.size(); ++g) {
        const Motion& seg = f.segments[g];
        if (seg.t1 <= u.ready || seg.t0 >= t) continue;
        const Purpose what = f.purposes[g];
        if (what != Purpose::leg && what != Purpose::wait && what != Purpose::home) continue;
        Motion flown = seg;
        flown.t0 = std::max(seg.t0, u.ready);
        flown.t1 = std::min(seg.t1, t);
        u.fuel += p_.agent(i).fuel * length(flown);
      }
    }
    u.line.truncate(cut, u.next);
    if (!serving) {
      u.at = u.line.position(t);
      u.ready = std::max(t, p_.agent(i).avail);
    }
    request.agents.push_back(i);
    request.from.push_back(u.at);
    request.ready.push_back(u.ready);
  }
  for (TaskIndex j = 0; j < p_.num_tasks(); ++j) {
    const auto k = static_cast<std::size_t>(j);
    if (know.known[k] == 0 || know.done[k] != 0 || p_.task(j).end < t) continue;
    if (!committed.empty() && committed[k] != 0) continue;
    request.tasks.push_back(j);
    const AgentIndex f = finder_[k];
    request.finder.push_back(std::find(group.begin(), group.end(), f) != group.end() ? f : kNone);
  }
  request.links = links;
  PlanDecision decision;
  decision.plans.resize(group.size());
  if (!request.tasks.empty()) {
    decision = planner_->plan(s_, request);
    Metrics& m = sim_.metrics;
    ++m.replans;
    m.messages += decision.messages;
    m.bytes += decision.bytes;
    sim_.replans.push_back({.time = t,
                            .trigger = cause,
                            .agents = group,
                            .tasks = static_cast<int>(request.tasks.size()),
                            .messages = decision.messages,
                            .bytes = decision.bytes,
                            .agreement_s = decision.agreement_s});
  }
  for (std::size_t k = 0; k < group.size(); ++k) {
    Uav& u = uav(group[k]);
    u.line.replace(decision.plans[k], u.at, u.ready, s_.horizon(), u.moved);
  }
}

void Mission::merge_and_replan(double t, const std::string& cause) {
  const Grouping g = planner_->grouping();
  if (g == Grouping::once) return;
  const std::vector<Radio> radio = radios(t);
  if (g == Grouping::station) {
    if (!station_on(t)) return;
    std::vector<AgentIndex> members;
    bool dirty = station_dirty_;
    station_dirty_ = false;
    for (AgentIndex i = 0; i < p_.num_agents(); ++i) {
      if (!linked(radio[static_cast<std::size_t>(i)], radio.back())) continue;
      members.push_back(i);
      dirty |= uav(i).dirty;
      station_.merge(uav(i).know);
    }
    for (const AgentIndex i : members) {
      dirty |= news(uav(i), station_);
      uav(i).know.merge(station_);
    }
    // The targets the station gave UAVs it no longer reaches: they cannot
    // hear a new plan, so it keeps their commitments — also those of a UAV
    // that failed out of its range, which it cannot know (docs/scenario.md).
    std::vector<char> committed(nt(), 0);
    for (AgentIndex i = 0; i < p_.num_agents(); ++i) {
      const Uav& u = uav(i);
      const bool holds_plan = u.state == Uav::State::active || (u.state == Uav::State::failed && !u.station_saw_failure);
      if (!holds_plan || std::find(members.begin(), members.end(), i) != members.end()) continue;
      // Its whole plan: what it started since the station last heard from
      // it is unknown to the station too.
      for (const Service& service : u.line.plan()) committed[static_cast<std::size_t>(service.task)] = 1;
    }
    if (dirty && !members.empty()) replan(t, members, station_, {}, cause, committed);
    return;
  }
  const std::vector<int> group = groups(std::vector<Radio>(radio.begin(), radio.begin() + static_cast<long>(na())));
  std::map<int, std::vector<AgentIndex>> members;
  for (AgentIndex i = 0; i < p_.num_agents(); ++i) {
    if (group[static_cast<std::size_t>(i)] >= 0) members[group[static_cast<std::size_t>(i)]].push_back(i);
  }
  for (const auto& [root, team] : members) {
    Knowledge all(nt());
    bool dirty = false;
    for (const AgentIndex i : team) {
      all.merge(uav(i).know);
      dirty |= uav(i).dirty;
    }
    for (const AgentIndex i : team) {
      dirty |= news(uav(i), all);
      uav(i).know.merge(all);
    }
    // Members whose planner views differ have something to agree on.
    for (const AgentIndex i : team) dirty |= planner_->view_hash(i) != planner_->view_hash(team.front());
    if (!dirty) continue;
    std::vector<std::pair<AgentIndex, AgentIndex>> inside;
    for (const auto& [a, b] : links(radio, team)) inside.emplace_back(a, b);
    replan(t, team, all, inside, cause);
  }
}

void Mission::fail(AgentIndex i, double t) {
  Uav& u = uav(i);
  if (u.state != Uav::State::active) return;
  finish(i, t);
  for (std::size_t k = u.next; k < u.line.plan().size(); ++k) {
    sim_.services.push_back({.agent = i, .task = u.line.plan()[k].task, .start = u.line.service_at()[k],
                             .reward = 0.0, .outcome = ServiceOutcome::lost});
    ++sim_.metrics.lost;
  }
  u.state = Uav::State::failed;
}

void Mission::finish(AgentIndex i, double t) {
  Uav& u = uav(i);
  const Agent& agent = p_.agent(i);
  if (u.busy_until > t && p_.fuel_model() == FuelModel::path) {
    // A failure during a service: the following it did not fly is not charged.
    const TaskIndex j = u.line.plan()[u.next - 1].task;
    const Point v = p_.task(j).vel.value_or(Point{});
    u.fuel -= agent.fuel * std::hypot(v.x, v.y, v.z) * (u.busy_until - t);
  }
  u.line.end_at(t);
  if (p_.fuel_model() != FuelModel::path) return;
  // The legs flown after the last started service: home, or toward a
  // service cut short by the failure or the horizon.
  const Flight& f = u.line.flight();
  for (std::size_t g = 0; g < f.segments.size(); ++g) {
    const Motion& seg = f.segments[g];
    const Purpose what = f.purposes[g];
    if (seg.t0 < u.ready) continue;
    if (what == Purpose::home) {
      // The whole leg home is charged as scoring charges it (docs/spec.md §2);
      // a leg cut short, as flown.
      const double home = p_.distance(u.at, agent.home());
      if (std::abs(length(seg) - home) <= 1e-9 * std::max(1.0, home)) {
        u.fuel += agent.fuel * home;
        break;
      }
    }
    if (what == Purpose::leg || what == Purpose::wait || what == Purpose::home)
      u.fuel += agent.fuel * length(seg);
  }
}

void Mission::report(double t, bool force) {
  if (!options_.progress) return;
  const auto now = std::chrono::steady_clock::now();
  if (!force && now - last_report_ < std::chrono::seconds(1)) return;
  last_report_ = now;
  double reward = 0.0;
  for (const ServiceRecord& r : sim_.services) reward += r.reward;
  options_.progress({.time = t, .epochs = sim_.metrics.epochs, .replans = sim_.metrics.replans, .reward = reward});
}

void Mission::start() {
  sim_.planner = planner_->name();
  uavs_.resize(na());
  served_.assign(nt(), 0);
  detected_.assign(nt(), 0);
  finder_.assign(nt(), kNone);
  sensing_.assign(nt() * na(), {});
  links_.assign((na() + 1) * (na() + 1), {});
  station_ = Knowledge(nt());
  announced_.assign(nt(), kInf);
  for (TaskIndex j = 0; j < p_.num_tasks(); ++j) {
    announced_[static_cast<std::size_t>(j)] = s_.announced_at(j).value_or(kInf);
    if (announced_[static_cast<std::size_t>(j)] == 0.0) station_.learn(j);
  }
  for (AgentIndex i = 0; i < p_.num_agents(); ++i) {
    sim_.joins_at.push_back(s_.joins_at(i));
    sim_.fails_at.push_back(s_.fails_at(i).value_or(kInf));
  }
}

void Mission::notice_failure(AgentIndex i, double t) {
  // Those linked to it notice at once (docs/scenario.md "Replanning"), and
  // care only when it had services left.
  // What it knew up to its failure (its services, say) reached them.
  const std::vector<Radio> radio = radios(t);
  const bool plans_left = uav(i).next < uav(i).line.plan().size();
  if (planner_->grouping() == Grouping::station) {
    if (!linked(radio[static_cast<std::size_t>(i)], radio.back())) return;
    uav(i).station_saw_failure = true;
    station_.merge(uav(i).know);
    station_dirty_ = station_dirty_ || plans_left;
    return;
  }
  const std::vector<int> group = groups(std::vector<Radio>(radio.begin(), radio.begin() + static_cast<long>(na())));
  std::vector<AgentIndex> noticed;
  for (AgentIndex k = 0; k < p_.num_agents(); ++k) {
    if (k == i || group[static_cast<std::size_t>(k)] < 0 ||
        group[static_cast<std::size_t>(k)] != group[static_cast<std::size_t>(i)])
      continue;
    noticed.push_back(k);
    if (news(uav(k), uav(i).know)) uav(k).dirty = true;
    uav(k).know.merge(uav(i).know);
    if (plans_left) uav(k).dirty = true;
  }
  if (!noticed.empty()) planner_->failure_noticed(i, noticed, t);
}

void Mission::happen(double t, std::size_t& e, const std::vector<std::pair<TaskIndex, AgentIndex>>& found,
                     std::string& cause) {
  for (AgentIndex i = 0; i < p_.num_agents(); ++i) {
    if (uav(i).state == Uav::State::absent && s_.joins_at(i) <= t && s_.joins_at(i) < s_.horizon() &&
        !(s_.fails_at(i) && *s_.fails_at(i) <= t))
      activate(i, t);
  }
  const std::vector<ScenarioEvent>& events = s_.events();
  for (; e < events.size() && events[e].time <= t; ++e) {
    const ScenarioEvent& ev = events[e];
    if (t > 0.0) cause += (cause.empty() ? "" : "+") + std::string(to_string(ev.kind));
    switch (ev.kind) {
      case ScenarioEventKind::task_appears:
        announce_to_all(p_.task_index(ev.task), false);
        break;
      case ScenarioEventKind::task_cancelled:
        announce_to_all(p_.task_index(ev.task), true);
        break;
      case ScenarioEventKind::agent_fails:
        notice_failure(p_.agent_index(ev.agent), t);
        fail(p_.agent_index(ev.agent), t);
        break;
      case ScenarioEventKind::agent_joins:
      case ScenarioEventKind::comm_blackout:
        break;  // joins: activated above; blackouts: the radio graph reads them
    }
  }
  for (const auto& [j, i] : found) {
    if (detected_[static_cast<std::size_t>(j)] != 0) continue;
    detected_[static_cast<std::size_t>(j)] = 1;
    finder_[static_cast<std::size_t>(j)] = i;
    sim_.detections.push_back({.agent = i, .task = j, .time = t});
    if (uav(i).know.learn(j)) uav(i).dirty = true;
  }
}

double Mission::next_epoch(double t, std::size_t e, std::vector<std::pair<TaskIndex, AgentIndex>>& found,
                           std::string& cause) {
  // An event (joins included), the end of a blackout, a detection, or a
  // link-up between UAVs that know different things (docs/scenario.md
  // "Replanning"); the horizon at the latest.
  const std::vector<ScenarioEvent>& events = s_.events();
  double next = s_.horizon();
  if (e < events.size()) next = std::min(next, events[e].time);
  double blackout_end = kInf;
  for (const ScenarioEvent& ev : events) {
    if (ev.kind == ScenarioEventKind::comm_blackout && ev.until > t) blackout_end = std::min(blackout_end, ev.until);
  }
  next = std::min(next, blackout_end);
  const double detection = next_detection(t, found);
  const double link = next_link_up(t);
  next = std::min({next, detection, link});
  if (detection != next) found.clear();
  cause.clear();
  const auto add_cause = [&](const char* what) { cause += (cause.empty() ? "" : "+") + std::string(what); };
  if (!found.empty()) add_cause("detection");
  if (link == next) add_cause("link_up");
  if (blackout_end == next) add_cause("blackout_end");
  return next;
}

void Mission::plan_at(double t, const std::string& cause) {
  if (planner_->grouping() != Grouping::once) {
    merge_and_replan(t, cause);
    return;
  }
  if (sim_.metrics.epochs > 1) return;  // static: once, at the start
  std::vector<AgentIndex> everyone;
  for (AgentIndex i = 0; i < p_.num_agents(); ++i) {
    if (uav(i).state == Uav::State::active) everyone.push_back(i);
  }
  if (!everyone.empty()) replan(0.0, everyone, uav(everyone.front()).know, {}, cause);
}

void Mission::close() {
  const double horizon = s_.horizon();
  for (AgentIndex i = 0; i < p_.num_agents(); ++i) {
    Uav& u = uav(i);
    if (u.state != Uav::State::active) continue;
    for (std::size_t k = u.next; k < u.line.plan().size(); ++k) {
      sim_.services.push_back({.agent = i, .task = u.line.plan()[k].task, .start = u.line.service_at()[k],
                               .reward = 0.0, .outcome = ServiceOutcome::after_horizon});
    }
    finish(i, horizon);
  }
  Metrics& m = sim_.metrics;
  for (AgentIndex i = 0; i < p_.num_agents(); ++i) {
    Uav& u = uav(i);
    const Agent& agent = p_.agent(i);
    // Per UAV, in service order: a path's objective (docs/spec.md §2).
    m.service_reward += u.reward;
    m.fuel += u.fuel;
    m.reward += u.reward - u.fuel;
    Flight f = u.state == Uav::State::absent ? Flight{.from = agent.start, .t0 = s_.joins_at(i)} : u.line.flight();
    for (std::size_t g = 0; g < f.segments.size(); ++g) {
      const double flown = length(f.segments[g]);
      m.distance += flown;
      if (f.purposes[g] == Purpose::search) {
        m.search_distance += flown;
        m.search_fuel += agent.fuel * flown;
      }
    }
    f.service_at.clear();
    sim_.flights.push_back(std::move(f));
  }
  for (const ServiceRecord& r : sim_.services) {
    if (r.outcome == ServiceOutcome::served)
      sim_.flights[static_cast<std::size_t>(r.agent)].service_at.push_back(r.start);
  }
  m.unserved = p_.num_tasks() - m.served;
  for (TaskIndex j = 0; j < p_.num_tasks(); ++j) m.hidden += s_.hidden(j) ? 1 : 0;
  m.detected = static_cast<int>(sim_.detections.size());
  double total = 0.0;
  int timed = 0;
  for (const ReplanRecord& r : sim_.replans) {
    if (r.time <= 0.0 || !r.agreement_s) continue;
    total += *r.agreement_s;
    ++timed;
    m.agreement_max_s = std::max(m.agreement_max_s.value_or(0.0), *r.agreement_s);
  }
  if (timed > 0) m.agreement_mean_s = total / timed;
  std::stable_sort(sim_.services.begin(), sim_.services.end(),
                   [](const ServiceRecord& a, const ServiceRecord& b) { return a.start < b.start; });
}

Simulation Mission::run() {
  start();
  std::size_t e = 0;  // the next scenario event
  double t = 0.0;
  std::string cause = "start";
  std::vector<std::pair<TaskIndex, AgentIndex>> found;  // detections at t
  while (true) {
    happen(t, e, found, cause);
    ++sim_.metrics.epochs;
    plan_at(t, cause);
    report(t, false);
    const double next = next_epoch(t, e, found, cause);
    execute_services(next, next >= s_.horizon());
    t = next;
    if (t >= s_.horizon()) break;
  }
  close();
  report(s_.horizon(), true);
  return sim_;
}

}  // namespace

const char* to_string(ServiceOutcome outcome) {
  switch (outcome) {
    case ServiceOutcome::served:
      return "served";
    case ServiceOutcome::cancelled:
      return "cancelled";
    case ServiceOutcome::lost:
      return "lost";
    case ServiceOutcome::after_horizon:
      return "after_horizon";
    case ServiceOutcome::already_served:
      return "already_served";
  }
  return "?";
}

Simulation simulate(const Scenario& s, const SimulationOptions& options) {
  return Mission(s, options).run();
}

}  // namespace teamtask::mission
