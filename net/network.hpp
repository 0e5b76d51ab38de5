#pragma once
// The discrete-event network model of the decentralized methods
// (docs/network.md): continuous simulated time, a seeded event queue,
// per-hop latency (fixed, uniform, exponential) plus serialisation
// (bytes / bandwidth), independent loss and duplication, reordering,
// broadcast to neighbours and multi-hop relay, and a topology that changes
// during a run (seeded link flaps, a scripted list, or a graph the caller
// replaces, e.g. the range graph of moving agents). Same configuration and
// seed, same run, bit for bit.
//
// The network carries envelopes; what a message says is the protocol's
// business (an envelope holds an opaque payload handle). Protocols: CNP
// (solvers/cnp), ACBBA (solvers/acbba), the cost of synchronous CBBA rounds
// (docs/network.md "Synchronous rounds").

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "net/graph.hpp"

namespace teamtask::net {

using Time = double;  ///< simulated seconds
inline constexpr Time kForever = std::numeric_limits<Time>::infinity();

/// Per-hop latency model; every draw is >= 0.
struct Latency {
  enum class Kind { fixed, uniform, exponential };
  Kind kind = Kind::fixed;
  double a = 1.0;  ///< fixed: the delay; uniform: low; exponential: the minimum
  double b = 0.0;  ///< uniform: high (>= low); exponential: mean of the exponential part (> 0)
};
/// Parses docs/network.md's latency text: "D" or "fixed:D"; "LO:HI" or
/// "uniform:LO:HI"; "D~J" (uniform on [D - J, D + J], J <= D); "exp:MEAN" or
/// "exp:MIN:MEAN". Seconds, finite, >= 0. Throws std::invalid_argument with
/// a sentence naming what was expected.
Latency parse_latency(const std::string& text);
std::string to_string(const Latency& latency);
/// The mean per-hop delay (fixed: a; uniform: (a + b) / 2; exponential: a + b),
/// the time unit of protocol deadlines (docs/network.md "Latency").
Time mean(const Latency& latency);

/// Seeded link flaps: every link of the initial graph alternates between up
/// (exponential duration, mean `mean_up`) and down (mean `mean_down`),
/// independently; all links start up. mean_up = kForever: no flaps.
struct LinkFlaps {
  Time mean_up = kForever;
  Time mean_down = 0.0;
};
/// Parses "UP:DOWN" (mean seconds up and down, both > 0) or "none".
LinkFlaps parse_link_flaps(const std::string& text);

/// One scripted topology change: link a-b goes up or down at `at`.
struct LinkChange {
  Time at = 0.0;
  AgentIndex a = kNone;
  AgentIndex b = kNone;
  bool up = false;
};

/// How a sent envelope travels.
enum class Routing {
  neighbours,     ///< one hop: a copy to every current neighbour of the origin
  flood,          ///< multi-hop broadcast: every node relays the first copy it gets to all its
                  ///< neighbours but the one it came from; later copies are suppressed (counted)
  tree,           ///< multi-hop broadcast along the origin's shortest-path tree (BFS visiting
                  ///< neighbours in ascending index: a node's parent is the first node, in BFS
                  ///< order, of the previous level that links to it): the origin and every relay
                  ///< send to their children in the origin's tree over the graph of the moment;
                  ///< one copy per reachable node while the graph does not change
  shortest_path,  ///< unicast to `destination` (!= origin), each relay forwarding to its parent
                  ///< in the BFS tree (as for `tree`) rooted at the destination over the graph
                  ///< of the moment: a neighbour on a shortest path
};

struct Config {
  Latency latency;                 ///< per hop
  double bandwidth = 0.0;          ///< bytes/s per directed link; 0: no serialisation delay
  double loss = 0.0;               ///< probability that one hop transmission is lost, [0, 1)
  double duplication = 0.0;        ///< probability that a hop delivers a second copy, [0, 1)
  bool fifo_links = false;         ///< true: a directed link never reorders (arrival = max with the previous)
  LinkFlaps flaps;                 ///< seeded flap process over the initial graph's links
  std::vector<LinkChange> script;  ///< scripted changes, applied in time order
  std::uint64_t seed = 1;          ///< one independent stream per purpose (latency, loss, duplication, flaps)
  /// Every problem, one sentence each (empty: valid).
  std::vector<std::string> validate() const;
};

/// What a protocol hands to the network.
struct Envelope {
  int kind = 0;                    ///< index into the kind names given to the Network
  AgentIndex origin = kNone;
  AgentIndex destination = kNone;  ///< Routing::shortest_path only
  long long bytes = 0;             ///< size on the wire (serialisation, counters)
  std::uint64_t payload = 0;       ///< the protocol's handle of the message body
  std::uint64_t id = 0;            ///< set by send(): unique per send, in send order
};

/// Counters of one message kind (docs/network.md "Counters").
struct KindCounters {
  long long sent = 0;           ///< send() calls
  long long transmissions = 0;  ///< hop transmissions (lost and dropped ones included)
  long long bytes = 0;          ///< bytes of those transmissions
  long long delivered = 0;      ///< copies handed to a receiving protocol agent
  long long lost = 0;           ///< hops dropped by the loss draw
  long long duplicated = 0;     ///< extra copies made by the duplication draw
  long long suppressed = 0;     ///< flood copies that reached a node that had the envelope
  long long dropped = 0;        ///< hops over a link that was down, or to/at a node that is down,
                                ///< or unicasts with no route
  long long hops = 0;           ///< sum over delivered copies of their hop count
  Time last_delivery = 0.0;     ///< time of the last delivery (0: none)
};

/// One hop as the network saw it (Network::observe: message traces, tests).
struct HopRecord {
  enum class Kind {
    sent,        ///< a hop transmission left `from` for `to`
    lost,        ///< a hop transmission lost by the loss draw or the drop hook
    dropped,     ///< arrived over a down link or at a down node; or a send from a down
                 ///< origin (to = kNone); or a unicast at `from` with no route (to = destination)
    suppressed,  ///< a flood copy at a node that had the envelope
    delivered,   ///< handed to the protocol agent `to`
    relayed,     ///< a unicast reached relay `to`, which forwards it (a sent or dropped record follows)
    duplicated,  ///< the duplication draw made a second copy of the hop just sent
  };
  Kind kind = Kind::sent;
  Time time = 0.0;
  AgentIndex from = kNone;
  AgentIndex to = kNone;
  int hops = 0;  ///< hops of this copy once it reaches `to`
  bool arrived = false;  ///< this record ends a copy that was in flight (begun by a sent or
                         ///< duplicated record)
  Envelope envelope;
};

/// One thing that happens; events come out in (time, sequence) order, the
/// sequence being the order in which they were scheduled.
struct Event {
  enum class Kind { delivery, timer, link_change };
  Kind kind = Kind::delivery;
  Time time = 0.0;
  AgentIndex at = kNone;     ///< delivery: the receiver; timer: its agent; link_change: a
  AgentIndex from = kNone;   ///< delivery: the last hop's sender; link_change: b
  int hops = 0;              ///< delivery: hops travelled
  bool up = false;           ///< link_change: the new state
  std::uint64_t tag = 0;     ///< timer: the caller's tag
  Envelope envelope;         ///< delivery only
};

class Network {
 public:
  /// `kinds` names the message kinds (counters, statistics keys).
  /// Throws std::invalid_argument when config.validate() is not empty.
  Network(Graph initial, Config config, std::vector<std::string> kinds);
  ~Network();
  Network(Network&&) noexcept;
  Network& operator=(Network&&) noexcept;

  Time now() const;
  /// Hands `e` from e.origin to the network at now(); returns its id. An
  /// origin that is down sends nothing (counted as dropped).
  std::uint64_t send(Envelope e, Routing routing);
  /// A timer event for `agent` at time `at` (>= now()).
  void set_timer(AgentIndex agent, Time at, std::uint64_t tag);

  /// The topology of the moment.
  const Graph& graph() const;
  /// Link a-b up or down from now(); in-flight hops over it are dropped at arrival when down.
  void set_link(AgentIndex a, AgentIndex b, bool up);
  /// Replaces the whole topology from now() (e.g. Graph::within_range of the current positions).
  void set_graph(Graph graph);
  /// A node that is down neither sends, receives nor relays (a crashed agent).
  void set_node(AgentIndex a, bool up);
  bool node_up(AgentIndex a) const;

  /// Removes and returns the earliest event with time <= until, advancing
  /// now() to it; nullopt when there is none (now() is then unchanged).
  std::optional<Event> next(Time until = kForever);
  /// Moves now() to `t` (>= now()); throws std::invalid_argument when an item
  /// is pending before `t` (next() must take it first).
  void advance_to(Time t);
  /// Time of the earliest pending event (kForever: none).
  Time next_time() const;
  /// No hop in flight (timers and pending topology changes do not count).
  bool idle() const;

  /// Calls `observer` (when set) for every HopRecord, in the order they happen.
  void observe(std::function<void(const HopRecord&)> observer);
  /// Test hook: a hop transmission for which `drop` returns true is lost
  /// (counted as lost; the loss draw is made all the same).
  void set_drop(std::function<bool(const Envelope&, AgentIndex from, AgentIndex to)> drop);

  const std::vector<std::string>& kinds() const;
  const std::vector<KindCounters>& counters() const;  ///< by kind
  KindCounters totals() const;                       ///< summed over kinds (last_delivery: the max)
  long long transmissions() const;                   ///< totals().transmissions, without the sum

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace teamtask::net
