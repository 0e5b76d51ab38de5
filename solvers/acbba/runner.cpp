// The event loop of ACBBA on net::Network (docs/acbba.md): deliveries go
// through the decision table, a flush timer at the same instant batches an
// agent's simultaneous deliveries into one rebuild and one broadcast, and
// heartbeat timers re-broadcast the agents' whole views (docs/acbba.md "Heartbeat").

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <map>
#include <stdexcept>
#include <string>

#include "model/error.hpp"
#include "net/graph.hpp"
#include "scoring/path_score.hpp"
#include "solvers/acbba/acbba.hpp"
#include "solvers/acbba/agent.hpp"
#include "solvers/acbba/digest.hpp"
#include "solvers/cbba/plans.hpp"

namespace teamtask::acbba {

std::vector<std::string> Options::validate() const {
  std::vector<std::string> problems = network.validate();
  if (!(heartbeat_s >= 0.0) || !std::isfinite(heartbeat_s)) {
    problems.emplace_back("acbba: the heartbeat period must be finite and >= 0 (0: default)");
  }
  if (!(max_time_s >= 0.0) || !std::isfinite(max_time_s)) {
    problems.emplace_back("acbba: max_time must be finite and >= 0 (0: default)");
  }
  if (max_messages < 0) problems.emplace_back("acbba: max_messages must be >= 0 (0: the default budget)");
  if (quiet_periods < 1) problems.emplace_back("acbba: quiet_periods must be >= 1");
  if (!std::isfinite(batch_s)) problems.emplace_back("acbba: the batching delay must be finite (< 0: default)");
  if (!std::isfinite(digest_settle_s)) problems.emplace_back("acbba: the digest settle time must be finite (< 0: default)");
  return problems;
}

double default_heartbeat(const net::Latency& latency) {
  const double mean = net::mean(latency);
  return mean > 0.0 ? 10.0 * mean : 1.0;
}

namespace {

constexpr int kUpdate = kUpdateKind;
constexpr int kHeartbeat = kHeartbeatKind;
constexpr int kBlock = kBlockKind;
enum Tag : std::uint64_t { kFlush = 0, kBeat = 1, kGap = 2 };  // kGap + sender: a hold expired

/// In-order delivery per sender (docs/acbba.md "Reordering"): every broadcast
/// carries its sender's sequence number; a receiver applies sender k's
/// messages in that order. A message ahead of a gap waits (at most `hold`
/// simulated seconds, then the gap is given up as lost); one behind the
/// next expected number (a duplicate, or a straggler of a gap given up) is
/// discarded. On a network that neither loses nor reorders nothing waits.
struct InOrder {
  long long expected = 0;                              ///< next sequence number of this sender
  std::map<long long, std::size_t> ahead;  ///< arrived early: payload handle by sequence number
  /// When the open gap is given up (net::kForever: no gap open). The hold
  /// timer fires at exactly this time, so `now >= give_up` is exact; a test
  /// of now - opened >= hold is not ((a + h) - a < h for some a).
  double give_up = net::kForever;
};

/// Is agent a passive (Options::passive)?
bool is_passive(const Options& options, std::size_t a) {
  return !options.passive.empty() && options.passive[a] != 0;
}

/// The agents that take part (not passive), in index order.
std::vector<std::size_t> active_agents(const Options& options, std::size_t na) {
  std::vector<std::size_t> out;
  for (std::size_t a = 0; a < na; ++a) {
    if (!is_passive(options, a)) out.push_back(a);
  }
  return out;
}

/// Do all active agents hold the same winner and bid for every task?
bool agree(const std::vector<Agent>& agents, const std::vector<std::size_t>& active, int num_tasks) {
  const cbba::AgentState& first = agents[active.front()].state();
  for (std::size_t n = 1; n < active.size(); ++n) {
    const cbba::AgentState& other = agents[active[n]].state();
    for (TaskIndex j = 0; j < num_tasks; ++j) {
      if (other.z()[j] != first.z()[j] || other.y()[j] != first.y()[j]) return false;
    }
  }
  return true;
}

/// Tasks on whose winner or bid some active agent differs from the first.
int disagreements(const std::vector<Agent>& agents, const std::vector<std::size_t>& active, int num_tasks) {
  int count = 0;
  const cbba::AgentState& first = agents[active.front()].state();
  for (TaskIndex j = 0; j < num_tasks; ++j) {
    for (const std::size_t n : active) {
      const cbba::AgentState& a = agents[n].state();
      if (a.z()[j] != first.z()[j] || a.y()[j] != first.y()[j]) {
        ++count;
        break;
      }
    }
  }
  return count;
}

}  // namespace

double default_batch(const net::Latency& latency) {
  switch (latency.kind) {
    case net::Latency::Kind::fixed:
      return 0.0;
    case net::Latency::Kind::uniform:
      return latency.b - latency.a;
    case net::Latency::Kind::exponential:
      return latency.b;
  }
  return 0.0;
}

double hold_time(const net::Latency& latency, double heartbeat) {
  const double mean = net::mean(latency);
  return mean > 0.0 ? 3.0 * mean : 0.1 * heartbeat;
}

namespace {

/// Are the active agents connected (passive ones have no links)?
bool active_connected(const net::Graph& graph, const std::vector<std::size_t>& active) {
  const std::vector<int> hops = graph.hops_from(static_cast<AgentIndex>(active.front()));
  for (const std::size_t a : active) {
    if (hops[a] < 0) return false;
  }
  return true;
}

}  // namespace

Solution solve(const Problem& problem, const Options& options, std::vector<std::vector<Entry>>* views) {
  if (const auto problems = options.validate(); !problems.empty()) {
    throw std::invalid_argument(problems.front());
  }
  const auto n_agents = static_cast<std::size_t>(problem.num_agents());
  const auto n_tasks = static_cast<std::size_t>(problem.num_tasks());
  if (!options.passive.empty() && options.passive.size() != n_agents)
    throw std::invalid_argument("acbba: passive has " + std::to_string(options.passive.size()) +
                                " entries, expected one per agent (" + std::to_string(n_agents) + ")");
  if (!options.initial.empty() && options.initial.size() != n_agents)
    throw std::invalid_argument("acbba: initial has " + std::to_string(options.initial.size()) +
                                " views, expected one per agent (" + std::to_string(n_agents) + ")");
  for (const std::vector<Entry>& view : options.initial) {
    if (!view.empty() && view.size() != n_tasks)
      throw std::invalid_argument("acbba: an initial view has " + std::to_string(view.size()) +
                                  " entries, expected one per task (" + std::to_string(n_tasks) + ")");
  }
  const std::vector<std::size_t> active = active_agents(options, n_agents);
  if (active.empty()) throw std::invalid_argument("acbba: every agent is passive");
  net::Graph graph = net::Graph::of(problem);
  for (std::size_t a = 0; a < n_agents; ++a) {
    if (is_passive(options, a) && !graph.neighbours(static_cast<AgentIndex>(a)).empty())
      throw std::invalid_argument("acbba: passive agent " + std::to_string(problem.agent(static_cast<AgentIndex>(a)).id) +
                                  " has links; passive agents take no part in the network");
  }
  if (!active_connected(graph, active)) {
    throw UnsupportedError("network", "acbba: the communication network of instance '" + problem.name() +
                           "' is disconnected; ACBBA needs a connected network (docs/acbba.md)");
  }
  const auto started = std::chrono::steady_clock::now();
  const int na = problem.num_agents();
  const double period = options.heartbeat_s > 0.0 ? options.heartbeat_s : default_heartbeat(options.network.latency);
  const double max_time = options.max_time_s > 0.0 ? options.max_time_s : 1000.0 * period;

  net::Network network(std::move(graph), options.network, {"update", "heartbeat", "block"});
  const bool digest_mode = options.heartbeat_mode == HeartbeatMode::digest;
  if (options.drop) network.set_drop(options.drop);
  ValueIds value_ids(!options.compare_by_value);  // before the agents, which keep a pointer to it
  std::vector<Agent> agents;
  agents.reserve(static_cast<std::size_t>(na));
  for (AgentIndex i = 0; i < na; ++i) agents.emplace_back(problem, i, options.release_stale, value_ids);
  if (options.relay == Relay::pruned && topology_is_static(options.network)) {
    for (const std::size_t a : active) agents[a].prune_relays(covering_senders(network.graph(), static_cast<AgentIndex>(a)));
  }
  const double clock = options.clock_start;  // stamps: clock + network time (exact when clock = 0)
  for (std::size_t a = 0; a < options.initial.size(); ++a) {
    if (!options.initial[a].empty()) agents[a].seed(options.initial[a], clock);
  }

  // Message bodies by payload handle (every copy of a broadcast reads the same body).
  // Freed once every copy has ended (HopRecord::arrived), after the event
  // that delivered the last one has been processed.
  std::vector<std::vector<WireEntry>> bodies;
  std::vector<int> copies;
  std::vector<std::uint64_t> finished;
  network.observe([&](const net::HopRecord& r) {
    const auto b = static_cast<std::size_t>(r.envelope.payload);
    if (r.kind == net::HopRecord::Kind::sent || r.kind == net::HopRecord::Kind::duplicated) ++copies[b];
    if (r.arrived && --copies[b] == 0) finished.push_back(r.envelope.payload);
  });
  std::vector<char> flush_pending(static_cast<std::size_t>(na), 0);
  int pending = 0;
  for (const std::size_t a : active) {
    flush_pending[a] = 1;
    ++pending;
    network.set_timer(static_cast<AgentIndex>(a), 0.0, kFlush);
  }
  for (const std::size_t a : active) network.set_timer(static_cast<AgentIndex>(a), period, kBeat);

  long long heartbeats = 0;
  double last_change = 0.0;
  double last_topology_change = 0.0;
  bool checked = false;  // agreement checked since the last change
  bool converged = false;
  bool quiet = false;
  // By payload, digest mode: a heartbeat's digests (empty: entries).
  std::vector<std::vector<std::uint64_t>> digests;
  // Digest mode, per (agent, block): when the agent last broadcast the block as an answer.
  const std::size_t n_blocks = digest_blocks(problem.num_tasks());
  std::vector<double> answered_at(digest_mode ? static_cast<std::size_t>(na) * n_blocks : 0, -net::kForever);
  // Freed bodies keep their storage for later broadcasts (no allocation and
  // no fresh pages per message; the run is the same).
  std::vector<std::vector<WireEntry>> spare;
  auto free_body = [&](std::size_t b) {
    if (!digests[b].empty()) digests[b] = {};
    bodies[b].clear();
    if (bodies[b].capacity() > 0) spare.push_back(std::move(bodies[b]));  // a digest has no entries
    bodies[b] = {};
  };
  auto spare_body = [&]() {
    if (spare.empty()) return std::vector<WireEntry>();
    std::vector<WireEntry> body = std::move(spare.back());
    spare.pop_back();
    return body;
  };
  std::vector<WireEntry> out;
  std::vector<long long> sent_by(static_cast<std::size_t>(na), 0);  // broadcasts per sender
  std::vector<long long> sequence;                                   // by payload: the sender's number
  // The in-order state of every (receiver, sender) link that has carried a
  // message: a dense slot index (4 bytes per pair) into a deque, whose
  // references stay valid while links are added.
  std::vector<int> link_slot(static_cast<std::size_t>(na) * static_cast<std::size_t>(na), -1);
  std::deque<InOrder> links;
  auto link_of = [&](AgentIndex receiver, AgentIndex sender) -> InOrder& {
    int& slot = link_slot[static_cast<std::size_t>(receiver) * static_cast<std::size_t>(na) +
                          static_cast<std::size_t>(sender)];
    if (slot < 0) {
      slot = static_cast<int>(links.size());
      links.emplace_back();
    }
    return links[static_cast<std::size_t>(slot)];
  };
  const double hold = hold_time(options.network.latency, period);
  const double settle = options.digest_settle_s >= 0.0 ? options.digest_settle_s : hold;
  long long digest_unsettled = 0;   // received block digests not compared: the receiver's block changed within `settle`
  long long digest_mismatches = 0;  // compared blocks found different
  long long answers_skipped = 0;    // of those, not answered: answered within the last half period
  const double batch = options.batch_s >= 0.0 ? options.batch_s : default_batch(options.network.latency);
  const long long max_messages = options.max_messages > 0 ? options.max_messages : kDefaultMaxMessages;
  long long reordered = 0;
  long long discarded = 0;
  // Per agent: when it last broadcast an update (Options::idle_heartbeat).
  std::vector<double> last_update(static_cast<std::size_t>(na), -net::kForever);
  // Per agent: it has given up a gap (a message it never received), the
  // in-order layer's evidence of loss (Options::idle_heartbeat).
  std::vector<char> saw_loss(static_cast<std::size_t>(na), 0);
  auto broadcast = [&](AgentIndex from, int kind) {
    if (out.empty()) return;
    if (kind == kUpdate) last_update[static_cast<std::size_t>(from)] = network.now();
    sequence.push_back(sent_by[static_cast<std::size_t>(from)]++);
    digests.emplace_back();
    net::Envelope e{.kind = kind,
                    .origin = from,
                    .bytes = message_bytes(out.size()),
                    .payload = static_cast<std::uint64_t>(bodies.size())};
    bodies.push_back(std::move(out));
    out = spare_body();
    copies.push_back(0);
    network.send(e, net::Routing::neighbours);
    if (copies.back() == 0) free_body(bodies.size() - 1);  // no neighbour up
  };
  // Digest mode: the heartbeat is the view's block digests (docs/acbba.md "Digest heartbeats").
  std::vector<std::uint64_t> digest_out;
  auto broadcast_digest = [&](AgentIndex from) {
    sequence.push_back(sent_by[static_cast<std::size_t>(from)]++);
    net::Envelope e{.kind = kHeartbeat,
                    .origin = from,
                    .bytes = digest_bytes(digest_out.size()),
                    .payload = static_cast<std::uint64_t>(bodies.size())};
    digests.push_back(digest_out);
    bodies.emplace_back();
    copies.push_back(0);
    network.send(e, net::Routing::neighbours);
    if (copies.back() == 0) free_body(bodies.size() - 1);  // no neighbour up
  };
  // Digest mode: agent `at` compares the digests of `from` with its own view
  // and broadcasts the entries of every block that differs, unless its own
  // block changed within `settle` (its change is on its way as an update)
  // or it broadcast that block within the last half period (the answer
  // went to every neighbour; docs/acbba.md "Digest heartbeats"). An answer
  // is a broadcast in the sender's sequence, so the in-order layer orders it
  // with the sender's updates and heartbeats.
  auto answer_digest = [&](Agent& agent, AgentIndex at, const std::vector<std::uint64_t>& theirs, double now) {
    out.clear();
    for (std::size_t b = 0; b < theirs.size(); ++b) {
      // Unsettled: not answered whatever the digests, so not even compared
      // (the block's digest is recomputed only when it is compared).
      if (clock + now - agent.block_changed_at(b) < settle) {
        ++digest_unsettled;
        continue;
      }
      if (theirs[b] == agent.block_digest(b)) continue;
      ++digest_mismatches;
      double& answered = answered_at[static_cast<std::size_t>(at) * n_blocks + b];
      if (now - answered < 0.5 * period) {
        ++answers_skipped;
        continue;
      }
      answered = now;
      agent.block_entries(b, out);
    }
    broadcast(at, kBlock);
  };
  // Applies a broadcast of `from` that the in-order layer lets through: a
  // digest is answered, entries go through the table; true when the agent changed.
  auto apply = [&](Agent& agent, AgentIndex at, AgentIndex from, std::size_t b, double now) {
    if (!digests[b].empty()) {
      answer_digest(agent, at, digests[b], now);
      return false;
    }
    return agent.receive(from, bodies[b], clock + now);
  };
  // After a delivery that left work: rebuild and broadcast `batch` later (docs/acbba.md "Batching").
  auto schedule_flush = [&](const Agent& agent, AgentIndex at, double now) {
    if (!agent.has_work() || flush_pending[static_cast<std::size_t>(at)] != 0) return;
    flush_pending[static_cast<std::size_t>(at)] = 1;
    ++pending;
    network.set_timer(at, now + batch, kFlush);
  };
  // Applies the consecutive messages waiting at the front of `link`; true when one changed the agent.
  auto drain = [&](Agent& agent, AgentIndex from, InOrder& link, double now) {
    bool changed = false;
    while (!link.ahead.empty() && link.ahead.begin()->first == link.expected) {
      const std::size_t b = link.ahead.begin()->second;
      changed = apply(agent, agent.self(), from, b, now) || changed;
      if (--copies[b] == 0) finished.push_back(b);
      link.ahead.erase(link.ahead.begin());
      ++link.expected;
    }
    return changed;
  };
  // A message from `from` waits ahead of a gap: give the gap up `hold` later.
  auto open_gap = [&](InOrder& link, AgentIndex at, AgentIndex from, double now) {
    link.give_up = now + hold;
    network.set_timer(at, link.give_up, kGap + static_cast<std::uint64_t>(from));
  };
  auto changed_at = [&](double t) {
    last_change = t;
    checked = false;
  };
  long long steps = 0;
  while (true) {
    if (options.stop != nullptr && (++steps & 1023) == 0 && options.stop->load(std::memory_order_relaxed)) {
      throw Interrupted("acbba: stopped by the caller at simulated time " + std::to_string(network.now()));
    }
    for (const std::uint64_t b : finished) {
      // A held copy keeps its body (counted in copies until it is applied).
      if (copies[static_cast<std::size_t>(b)] == 0) free_body(static_cast<std::size_t>(b));
    }
    finished.clear();
    const std::optional<net::Event> event = network.next(max_time);
    if (!event) break;  // the time budget
    const AgentIndex at = event->at;
    Agent& agent = agents[static_cast<std::size_t>(at)];
    const double now = event->time;
    if (event->kind == net::Event::Kind::delivery) {
      const auto payload = static_cast<std::size_t>(event->envelope.payload);
      const AgentIndex from = event->envelope.origin;
      InOrder& link = link_of(at, from);
      const long long seq = sequence[payload];
      if (seq < link.expected) {
        ++discarded;  // a duplicate, or a straggler of a gap given up as lost
      } else if (seq > link.expected) {
        ++reordered;
        link.ahead.emplace(seq, payload);
        ++copies[payload];  // held: the body stays until drain() applies it
        if (link.give_up == net::kForever) open_gap(link, at, from, now);
      } else {
        if (apply(agent, at, from, payload, now)) changed_at(now);
        ++link.expected;
        if (drain(agent, from, link, now)) changed_at(now);
        link.give_up = net::kForever;
        if (!link.ahead.empty()) open_gap(link, at, from, now);  // another gap behind the one just filled
      }
      schedule_flush(agent, at, now);
    } else if (event->kind == net::Event::Kind::timer && event->tag == kFlush) {
      flush_pending[static_cast<std::size_t>(at)] = 0;
      --pending;
      out.clear();
      if (agent.flush(clock + now, out)) changed_at(now);
      broadcast(at, kUpdate);
    } else if (event->kind == net::Event::Kind::timer && event->tag >= kGap) {
      // A hold expired: if its gap is still open, give it up and apply what waits behind it.
      const auto from = static_cast<AgentIndex>(event->tag - kGap);
      InOrder& link = link_of(at, from);
      if (now >= link.give_up && !link.ahead.empty()) {
        saw_loss[static_cast<std::size_t>(at)] = 1;
        link.expected = link.ahead.begin()->first;
        if (drain(agent, from, link, now)) changed_at(now);
        link.give_up = net::kForever;
        if (!link.ahead.empty()) open_gap(link, at, from, now);
        schedule_flush(agent, at, now);
      }
    } else if (event->kind == net::Event::Kind::link_change) {
      last_topology_change = now;
    } else if (event->kind == net::Event::Kind::timer && event->tag == kBeat) {
      out.clear();
      // Idle heartbeats: an agent that broadcast an update within the last
      // period and has seen no loss skips this one (docs/acbba.md "Idle heartbeats").
      const bool busy = options.idle_heartbeat && now - last_update[static_cast<std::size_t>(at)] < period &&
                        saw_loss[static_cast<std::size_t>(at)] == 0;
      if (digest_mode) {
        if (!busy) {
          agent.digest(digest_out);
          ++heartbeats;
          broadcast_digest(at);
        }
      } else {
        if (!busy) agent.heartbeat(out);
        if (!out.empty()) ++heartbeats;
        broadcast(at, kHeartbeat);
      }
      network.set_timer(at, now + period, kBeat);
    }
    if (network.transmissions() >= max_messages) break;
    if (pending == 0 && network.idle()) {
      if (!checked) {
        checked = true;
        if (agree(agents, active, problem.num_tasks())) {
          converged = true;
          break;
        }
      }
      // Quiet only on a connected topology that has not changed for the
      // whole quiet time (docs/acbba.md "Quiescence").
      if (now - std::max(last_change, last_topology_change) >= options.quiet_periods * period &&
          active_connected(network.graph(), active)) {
        quiet = true;
        break;
      }
    }
  }
  const double stopped_at = network.now();

  Solution solution{.instance = problem.name(),
                    .method = "acbba",
                    .status = converged ? Status::converged : Status::not_converged};
  long long rebuilds = 0;
  long long decisions = 0;
  long long stale = 0;
  long long pruned = 0;
  std::vector<const cbba::AgentState*> states;
  for (AgentIndex i = 0; i < na; ++i) {
    const Agent& a = agents[static_cast<std::size_t>(i)];
    states.push_back(&a.state());
    rebuilds += a.rebuilds();
    decisions += a.decisions();
    stale += a.stale_releases();
    pruned += a.pruned_relays();
  }
  // Converged: every agent holds the same winners, so no task is in two
  // bundles; not converged: as CBBA, contested tasks stay with the highest
  // own bid and every plan is made feasible (docs/acbba.md "Quiescence").
  cbba::ExtractedPlans extracted = cbba::extract_plans(problem, states, /*resolve=*/true);
  if (converged && extracted.conflicts != 0) {
    throw std::logic_error("acbba: the agents agree on every winner, yet " + std::to_string(extracted.conflicts) +
                           " task(s) are in two bundles (expected 0)");
  }
  solution.plans = std::move(extracted.plans);
  const int conflicts = extracted.conflicts;
  const int repairs = extracted.repairs;
  solution.objective = scoring::objective(problem, solution.plans);
  const net::KindCounters totals = network.totals();
  solution.stats.messages = totals.transmissions;
  solution.stats.bytes = totals.bytes;
  auto& extra = solution.stats.extra;
  extra["simulated_time_s"] = last_change;
  extra["quiescent_at_s"] = stopped_at;
  extra["quiet_disagreeing"] = quiet ? 1.0 : 0.0;
  extra["disagreements"] = converged ? 0.0 : static_cast<double>(disagreements(agents, active, problem.num_tasks()));
  extra["rebuilds"] = static_cast<double>(rebuilds);
  extra["heartbeats"] = static_cast<double>(heartbeats);
  extra["decisions"] = static_cast<double>(decisions);
  extra["reordered"] = static_cast<double>(reordered);
  extra["discarded"] = static_cast<double>(discarded);
  extra["stale_releases"] = static_cast<double>(stale);
  extra["pruned_relays"] = static_cast<double>(pruned);
  extra["digest_mismatches"] = static_cast<double>(digest_mismatches);
  extra["digest_unsettled"] = static_cast<double>(digest_unsettled);
  extra["digest_answers_skipped"] = static_cast<double>(answers_skipped);
  extra["conflicts_dropped"] = static_cast<double>(conflicts);
  extra["repairs"] = static_cast<double>(repairs);
  extra["broadcasts"] = static_cast<double>(totals.sent);
  extra["delivered"] = static_cast<double>(totals.delivered);
  extra["lost"] = static_cast<double>(totals.lost);
  extra["dropped"] = static_cast<double>(totals.dropped);
  for (std::size_t k = 0; k < network.kinds().size(); ++k) {
    const net::KindCounters& c = network.counters()[k];
    extra[network.kinds()[k] + "_messages"] = static_cast<double>(c.transmissions);
    extra[network.kinds()[k] + "_bytes"] = static_cast<double>(c.bytes);
  }
  solution.options["heartbeat"] = std::to_string(period);
  solution.options["max_time"] = std::to_string(max_time);
  solution.options["latency"] = net::to_string(options.network.latency);
  solution.options["relay"] = options.relay == Relay::pruned ? "pruned" : "flood";
  solution.options["idle_heartbeat"] = options.idle_heartbeat ? "true" : "false";
  solution.options["heartbeat_mode"] = digest_mode ? "digest" : "full";
  solution.options["release_stale"] = options.release_stale ? "true" : "false";
  if (views != nullptr) {
    views->assign(n_agents, std::vector<Entry>(n_tasks));
    for (std::size_t a = 0; a < n_agents; ++a) {
      for (TaskIndex j = 0; j < problem.num_tasks(); ++j) (*views)[a][static_cast<std::size_t>(j)] = agents[a].entry(j);
    }
  }
  solution.stats.runtime_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return solution;
}

}  // namespace teamtask::acbba
