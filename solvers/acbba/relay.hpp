#pragma once
// Relay pruning (docs/acbba.md "Relay pruning"): the table says
// "rebroadcast", but a relay by agent i of an entry it took from sender k
// can reach no neighbour that k's own broadcast did not reach when every
// neighbour of i other than k is a neighbour of k:
// N(i) \ {k} is a subset of N(k). On a complete graph that holds for every
// pair. This is the multipoint-relay idea of OLSR (Clausen & Jacquet, RFC
// 3626, section 8.3: a node retransmits only what reaches a two-hop
// neighbour the sender does not cover), reduced to the one-hop test an
// agent can make from the topology it knows.

#include <vector>

#include "net/graph.hpp"
#include "net/network.hpp"

namespace teamtask::acbba {

/// How an agent relays the entries the table tells it to rebroadcast.
enum class Relay {
  flood,   ///< every rebroadcast goes out (the table as written)
  pruned,  ///< a relay of the sender's entry is skipped when the sender covers every neighbour
};

/// Per sender k (size graph.size()): 1 when k is a neighbour of `receiver`,
/// `receiver` has another neighbour, and N(receiver) \ {k} is a subset of
/// N(k), so a relay of k's entry by `receiver` would reach no agent k's
/// broadcast did not. A leaf (the sender its only neighbour) is never covered.
std::vector<char> covering_senders(const net::Graph& graph, AgentIndex receiver);

/// Is the topology the agents know (the instance's network) the one the
/// messages travel on for the whole run? Not with link flaps or a scripted
/// change: an agent cannot know which links are down at the moment, so
/// pruning falls back to flooding there (docs/acbba.md "Relay pruning").
bool topology_is_static(const net::Config& network);

}  // namespace teamtask::acbba
