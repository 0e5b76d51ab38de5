// The discrete-event engine of the network model (docs/network.md): a heap
// of pending items in (time, sequence) order; hop arrivals relay, drop or
// suppress themselves inside next(), deliveries, timers and effective
// topology changes come out as events.

#include "net/network.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>

#include "net/rng.hpp"
#include "net/routing.hpp"

namespace teamtask::net {
namespace {

/// Key of the undirected link a-b, or of the directed link a -> b.
std::uint64_t link_key(AgentIndex a, AgentIndex b) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(std::min(a, b))) << 32) |
         static_cast<std::uint32_t>(std::max(a, b));
}
std::uint64_t directed_key(AgentIndex from, AgentIndex to) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(from)) << 32) |
         static_cast<std::uint32_t>(to);
}

/// What a flood shares between its copies.
struct Broadcast {
  std::vector<char> seen;  ///< nodes that had the envelope
};

struct Item {
  enum class Type { hop, timer, scripted, flap };
  Time time = 0.0;
  std::uint64_t seq = 0;
  Type type = Type::hop;
  AgentIndex from = kNone;  ///< hop: sender of the hop; link: a
  AgentIndex to = kNone;    ///< hop: receiver; timer: the agent; link: b
  int hops = 0;             ///< hop: hops of this copy at `to`
  Routing routing = Routing::neighbours;
  std::uint32_t epoch = 0;  ///< hop: the link's down count when it left
  bool up = false;          ///< link: the new state
  std::uint64_t tag = 0;    ///< timer
  Envelope envelope;
  std::shared_ptr<Broadcast> broadcast;
};

/// What the heap orders: an item's (time, sequence) and its slot. The items
/// themselves (about 120 bytes) stay in their slots, so a heap step moves 24 bytes.
struct Key {
  Time time = 0.0;
  std::uint64_t seq = 0;
  std::uint32_t slot = 0;
};

/// The heap's order (a function object, so that the heap steps inline it).
struct Later {
  bool operator()(const Key& x, const Key& y) const { return x.time > y.time || (x.time == y.time && x.seq > y.seq); }
};

}  // namespace

struct Network::Impl {
  Config config;
  std::vector<std::string> kinds;
  std::vector<KindCounters> counters;
  int n = 0;
  Graph base;     ///< topology set by the caller and the script
  Graph current;  ///< base minus the links flapped down: the graph of the moment
  std::unordered_set<std::uint64_t> flapped_down;
  std::unordered_map<std::uint64_t, std::uint32_t> downs;  ///< effective down transitions by link
  std::unordered_map<std::uint64_t, Time> last_arrival;    ///< fifo_links: by directed link
  std::vector<char> node_up;
  Stream latency_rng, loss_rng, duplication_rng, flap_rng;
  std::vector<Key> heap;                ///< pending items in (time, sequence) order
  std::vector<Item> slots;              ///< the pending items, by Key::slot
  std::vector<std::uint32_t> free_slots;
  std::uint64_t next_seq = 0;
  std::uint64_t next_id = 0;
  long long hops_in_flight = 0;
  long long transmissions = 0;  ///< summed over kinds
  Time now = 0.0;
  std::uint64_t version = 0;  ///< bumped on every change of `current`
  std::vector<std::pair<std::uint64_t, std::shared_ptr<const Tree>>> trees;  ///< by root
  std::function<void(const HopRecord&)> observer;
  std::function<bool(const Envelope&, AgentIndex, AgentIndex)> drop;

  Impl(Graph initial, Config c, std::vector<std::string> k)
      : config(std::move(c)),
        kinds(std::move(k)),
        counters(kinds.size()),
        n(initial.size()),
        base(initial),
        current(std::move(initial)),
        node_up(static_cast<std::size_t>(n), 1),
        latency_rng(config.seed, Purpose::latency),
        loss_rng(config.seed, Purpose::loss),
        duplication_rng(config.seed, Purpose::duplication),
        flap_rng(config.seed, Purpose::flaps),
        trees(static_cast<std::size_t>(n)) {}

  void push(Item item) {
    item.seq = next_seq++;
    std::uint32_t slot = 0;
    if (free_slots.empty()) {
      slot = static_cast<std::uint32_t>(slots.size());
      slots.push_back(std::move(item));
    } else {
      slot = free_slots.back();
      free_slots.pop_back();
      slots[slot] = std::move(item);
    }
    const Item& stored = slots[slot];
    heap.push_back({stored.time, stored.seq, slot});
    std::push_heap(heap.begin(), heap.end(), Later{});
  }
  Item pop() {
    std::pop_heap(heap.begin(), heap.end(), Later{});
    const std::uint32_t slot = heap.back().slot;
    heap.pop_back();
    Item item = std::move(slots[slot]);
    free_slots.push_back(slot);
    return item;
  }
  void record(HopRecord::Kind kind, AgentIndex from, AgentIndex to, int hops, const Envelope& e,
              bool arrived = false) {
    if (observer) {
      observer({.kind = kind, .time = now, .from = from, .to = to, .hops = hops, .arrived = arrived, .envelope = e});
    }
  }
  KindCounters& of(const Envelope& e) { return counters[static_cast<std::size_t>(e.kind)]; }

  double exponential(Stream& rng, double mean_value) { return -mean_value * std::log1p(-rng.uniform01()); }
  Time delay(long long bytes) {
    const Latency& l = config.latency;
    Time d = l.a;
    if (l.kind == Latency::Kind::uniform) d = l.a + (l.b - l.a) * latency_rng.uniform01();
    if (l.kind == Latency::Kind::exponential) d = l.a + exponential(latency_rng, l.b);
    if (config.bandwidth > 0.0) d += static_cast<double>(bytes) / config.bandwidth;
    return d;
  }
  Time arrival(AgentIndex from, AgentIndex to, long long bytes) {
    Time at = now + delay(bytes);
    if (config.fifo_links) {
      Time& last = last_arrival[directed_key(from, to)];
      at = std::max(at, last);
      last = at;
    }
    return at;
  }

  const Tree& tree(AgentIndex root) {
    auto& [stamp, cached] = trees[static_cast<std::size_t>(root)];
    if (!cached || stamp != version) {
      cached = std::make_shared<const Tree>(bfs_tree(current, root));
      stamp = version;
    }
    return *cached;
  }

  /// One hop transmission from -> to at now(): counted, maybe lost, maybe duplicated.
  void transmit(const Envelope& e, AgentIndex from, AgentIndex to, int hops, Routing routing,
                const std::shared_ptr<Broadcast>& broadcast) {
    KindCounters& c = of(e);
    ++c.transmissions;
    ++transmissions;
    c.bytes += e.bytes;
    const bool forced = drop && drop(e, from, to);
    const bool lost = config.loss > 0.0 && loss_rng.uniform01() < config.loss;
    if (lost || forced) {
      ++c.lost;
      record(HopRecord::Kind::lost, from, to, hops, e);
      return;
    }
    record(HopRecord::Kind::sent, from, to, hops, e);
    const auto downs_it = downs.find(link_key(from, to));
    Item item{.time = arrival(from, to, e.bytes),
              .type = Item::Type::hop,
              .from = from,
              .to = to,
              .hops = hops,
              .routing = routing,
              .epoch = downs_it == downs.end() ? 0U : downs_it->second,
              .envelope = e,
              .broadcast = broadcast};
    const bool twice = config.duplication > 0.0 && duplication_rng.uniform01() < config.duplication;
    if (twice) {
      ++c.duplicated;
      record(HopRecord::Kind::duplicated, from, to, hops, e);
      Item copy = item;
      copy.time = arrival(from, to, e.bytes);
      push(std::move(item));
      push(std::move(copy));
      hops_in_flight += 2;
    } else {
      push(std::move(item));
      ++hops_in_flight;
    }
  }

  /// A unicast sitting at node `at` after `hops` hops: its next hop, or dropped with no route.
  void forward(const Envelope& e, AgentIndex at, int hops) {
    const Tree& route = tree(e.destination);
    if (route.dist[static_cast<std::size_t>(at)] == kNone) {
      ++of(e).dropped;
      record(HopRecord::Kind::dropped, at, e.destination, hops, e);
      return;
    }
    transmit(e, at, route.parent[static_cast<std::size_t>(at)], hops + 1, Routing::shortest_path, nullptr);
  }

  /// A tree broadcast at node `at` after `hops` hops: a copy to each child of
  /// `at` in the origin's tree of the moment (ascending index).
  void relay_down_tree(const Envelope& e, AgentIndex at, int hops) {
    std::vector<AgentIndex> children;
    const Tree& t = tree(e.origin);
    for (const AgentIndex w : current.neighbours(at)) {
      if (t.parent[static_cast<std::size_t>(w)] == at) children.push_back(w);
    }
    for (const AgentIndex w : children) transmit(e, at, w, hops + 1, Routing::tree, nullptr);
  }

  /// Sets the link of the moment; true when it changed.
  bool set_current(AgentIndex a, AgentIndex b, bool up) {
    if (current.linked(a, b) == up) return false;
    if (up) {
      current.link(a, b);
    } else {
      current.unlink(a, b);
      ++downs[link_key(a, b)];
    }
    ++version;
    return true;
  }
  bool set_base(AgentIndex a, AgentIndex b, bool up) {
    if (up) {
      base.link(a, b);
    } else {
      base.unlink(a, b);
    }
    return set_current(a, b, up && !flapped_down.contains(link_key(a, b)));
  }
  void schedule_flap(AgentIndex a, AgentIndex b, bool up, Time after) {
    push({.time = now + after, .type = Item::Type::flap, .from = a, .to = b, .up = up});
  }

  void check_agent(AgentIndex a, const char* what) const {
    if (a < 0 || a >= n) {
      throw std::invalid_argument(std::string(what) + " " + std::to_string(a) + " is not an agent of the " +
                                  std::to_string(n) + "-agent network");
    }
  }
};

Network::Network(Graph initial, Config config, std::vector<std::string> kinds) {
  if (const auto problems = config.validate(); !problems.empty()) throw std::invalid_argument(problems.front());
  if (kinds.empty()) throw std::invalid_argument("a network needs at least one message kind");
  impl_ = std::make_unique<Impl>(std::move(initial), std::move(config), std::move(kinds));
  Impl& m = *impl_;
  std::vector<LinkChange> script = m.config.script;
  std::stable_sort(script.begin(), script.end(),
                   [](const LinkChange& x, const LinkChange& y) { return x.at < y.at; });
  for (const LinkChange& c : script) {
    m.check_agent(c.a, "scripted link change: agent");
    m.check_agent(c.b, "scripted link change: agent");
    m.push({.time = c.at, .type = Item::Type::scripted, .from = c.a, .to = c.b, .up = c.up});
  }
  if (m.config.flaps.mean_up != kForever) {
    for (AgentIndex a = 0; a < m.n; ++a) {
      for (const AgentIndex b : m.base.neighbours(a)) {
        if (a < b) m.schedule_flap(a, b, false, m.exponential(m.flap_rng, m.config.flaps.mean_up));
      }
    }
  }
}

Network::~Network() = default;
Network::Network(Network&&) noexcept = default;
Network& Network::operator=(Network&&) noexcept = default;

Time Network::now() const { return impl_->now; }

std::uint64_t Network::send(Envelope e, Routing routing) {
  Impl& m = *impl_;
  if (e.kind < 0 || static_cast<std::size_t>(e.kind) >= m.kinds.size()) {
    throw std::invalid_argument("message kind " + std::to_string(e.kind) + " is not one of the " +
                                std::to_string(m.kinds.size()) + " kinds of the network");
  }
  m.check_agent(e.origin, "origin");
  if (e.bytes < 0) throw std::invalid_argument("a message of " + std::to_string(e.bytes) + " bytes");
  if (routing == Routing::shortest_path) {
    m.check_agent(e.destination, "destination");
    if (e.destination == e.origin) throw std::invalid_argument("a unicast to its own origin");
  }
  e.id = ++m.next_id;
  KindCounters& c = m.of(e);
  ++c.sent;
  if (!m.node_up[static_cast<std::size_t>(e.origin)]) {
    ++c.dropped;
    m.record(HopRecord::Kind::dropped, e.origin, kNone, 0, e);
    return e.id;
  }
  switch (routing) {
    case Routing::neighbours:
      for (const AgentIndex w : m.current.neighbours(e.origin)) m.transmit(e, e.origin, w, 1, routing, nullptr);
      break;
    case Routing::flood: {
      auto b = std::make_shared<Broadcast>();
      b->seen.assign(static_cast<std::size_t>(m.n), 0);
      b->seen[static_cast<std::size_t>(e.origin)] = 1;
      for (const AgentIndex w : m.current.neighbours(e.origin)) m.transmit(e, e.origin, w, 1, routing, b);
      break;
    }
    case Routing::tree:
      m.relay_down_tree(e, e.origin, 0);
      break;
    case Routing::shortest_path:
      m.forward(e, e.origin, 0);
      break;
  }
  return e.id;
}

void Network::set_timer(AgentIndex agent, Time at, std::uint64_t tag) {
  Impl& m = *impl_;
  m.check_agent(agent, "timer agent");
  if (!(at >= m.now)) {
    throw std::invalid_argument("a timer at " + std::to_string(at) + " s, before now (" + std::to_string(m.now) +
                                " s)");
  }
  m.push({.time = at, .type = Item::Type::timer, .to = agent, .tag = tag});
}

const Graph& Network::graph() const { return impl_->current; }

void Network::set_link(AgentIndex a, AgentIndex b, bool up) {
  impl_->check_agent(a, "link agent");
  impl_->check_agent(b, "link agent");
  if (a == b) throw std::invalid_argument("a link from agent " + std::to_string(a) + " to itself");
  impl_->set_base(a, b, up);
}

void Network::set_graph(Graph graph) {
  Impl& m = *impl_;
  if (graph.size() != m.n) {
    throw std::invalid_argument("a graph of " + std::to_string(graph.size()) + " agents for a network of " +
                                std::to_string(m.n));
  }
  for (AgentIndex a = 0; a < m.n; ++a) {
    for (const AgentIndex b : std::vector<AgentIndex>(m.base.neighbours(a))) {
      if (a < b && !graph.linked(a, b)) m.set_base(a, b, false);
    }
  }
  for (AgentIndex a = 0; a < m.n; ++a) {
    for (const AgentIndex b : graph.neighbours(a)) {
      if (a < b) m.set_base(a, b, true);
    }
  }
}

void Network::set_node(AgentIndex a, bool up) {
  impl_->check_agent(a, "node");
  impl_->node_up[static_cast<std::size_t>(a)] = up ? 1 : 0;
}

bool Network::node_up(AgentIndex a) const {
  impl_->check_agent(a, "node");
  return impl_->node_up[static_cast<std::size_t>(a)] != 0;
}

std::optional<Event> Network::next(Time until) {
  Impl& m = *impl_;
  while (!m.heap.empty() && m.heap.front().time <= until) {
    Item item = m.pop();
    m.now = item.time;
    switch (item.type) {
      case Item::Type::timer:
        return Event{.kind = Event::Kind::timer, .time = m.now, .at = item.to, .tag = item.tag};
      case Item::Type::scripted:
      case Item::Type::flap: {
        bool changed = false;
        if (item.type == Item::Type::scripted) {
          changed = m.set_base(item.from, item.to, item.up);
        } else {
          const std::uint64_t key = link_key(item.from, item.to);
          if (item.up) {
            m.flapped_down.erase(key);
          } else {
            m.flapped_down.insert(key);
          }
          changed = m.set_current(item.from, item.to, item.up && m.base.linked(item.from, item.to));
          const LinkFlaps& f = m.config.flaps;
          m.schedule_flap(item.from, item.to, !item.up, m.exponential(m.flap_rng, item.up ? f.mean_up : f.mean_down));
        }
        if (changed) {
          return Event{.kind = Event::Kind::link_change, .time = m.now, .at = item.from, .from = item.to,
                       .up = item.up};
        }
        break;
      }
      case Item::Type::hop: {
        --m.hops_in_flight;
        const Envelope& e = item.envelope;
        KindCounters& c = m.of(e);
        const auto downs_it = m.downs.find(link_key(item.from, item.to));
        const std::uint32_t epoch = downs_it == m.downs.end() ? 0U : downs_it->second;
        if (!m.current.linked(item.from, item.to) || epoch != item.epoch ||
            !m.node_up[static_cast<std::size_t>(item.to)]) {
          ++c.dropped;
          m.record(HopRecord::Kind::dropped, item.from, item.to, item.hops, e, true);
          break;
        }
        if (item.routing == Routing::flood) {
          char& seen = item.broadcast->seen[static_cast<std::size_t>(item.to)];
          if (seen) {
            ++c.suppressed;
            m.record(HopRecord::Kind::suppressed, item.from, item.to, item.hops, e, true);
            break;
          }
          seen = 1;
        }
        if (item.routing == Routing::shortest_path && item.to != e.destination) {
          m.record(HopRecord::Kind::relayed, item.from, item.to, item.hops, e, true);
          m.forward(e, item.to, item.hops);
          break;
        }
        ++c.delivered;
        c.hops += item.hops;
        c.last_delivery = m.now;
        m.record(HopRecord::Kind::delivered, item.from, item.to, item.hops, e, true);
        if (item.routing == Routing::flood) {
          for (const AgentIndex w : std::vector<AgentIndex>(m.current.neighbours(item.to))) {
            if (w != item.from) m.transmit(e, item.to, w, item.hops + 1, item.routing, item.broadcast);
          }
        } else if (item.routing == Routing::tree) {
          m.relay_down_tree(e, item.to, item.hops);
        }
        return Event{.kind = Event::Kind::delivery, .time = m.now, .at = item.to, .from = item.from,
                     .hops = item.hops, .envelope = e};
      }
    }
  }
  return std::nullopt;
}

void Network::advance_to(Time t) {
  Impl& m = *impl_;
  if (!(t >= m.now) || (!m.heap.empty() && m.heap.front().time < t)) {
    throw std::invalid_argument("cannot advance the network to " + std::to_string(t) + " s (now " +
                                std::to_string(m.now) + " s, next item at " + std::to_string(next_time()) + " s)");
  }
  m.now = t;
}

Time Network::next_time() const { return impl_->heap.empty() ? kForever : impl_->heap.front().time; }

bool Network::idle() const { return impl_->hops_in_flight == 0; }

void Network::observe(std::function<void(const HopRecord&)> observer) { impl_->observer = std::move(observer); }

void Network::set_drop(std::function<bool(const Envelope&, AgentIndex, AgentIndex)> drop) {
  impl_->drop = std::move(drop);
}

const std::vector<std::string>& Network::kinds() const { return impl_->kinds; }

const std::vector<KindCounters>& Network::counters() const { return impl_->counters; }

long long Network::transmissions() const { return impl_->transmissions; }

KindCounters Network::totals() const {
  KindCounters t;
  for (const KindCounters& c : impl_->counters) {
    t.sent += c.sent;
    t.transmissions += c.transmissions;
    t.bytes += c.bytes;
    t.delivered += c.delivered;
    t.lost += c.lost;
    t.duplicated += c.duplicated;
    t.suppressed += c.suppressed;
    t.dropped += c.dropped;
    t.hops += c.hops;
    t.last_delivery = std::max(t.last_delivery, c.last_delivery);
  }
  return t;
}

}  // namespace teamtask::net
