#include "solvers/acbba/relay.hpp"

#include <algorithm>

namespace teamtask::acbba {

std::vector<char> covering_senders(const net::Graph& graph, AgentIndex receiver) {
  const int n = graph.size();
  std::vector<char> covers(static_cast<std::size_t>(n), 0);
  const std::vector<AgentIndex>& mine = graph.neighbours(receiver);
  // A complete graph (every agent has n - 1 neighbours): every neighbour covers.
  const bool complete = static_cast<long long>(mine.size()) == n - 1 && graph.links() == static_cast<long long>(n) * (n - 1) / 2;
  // A receiver whose only neighbour is the sender (a leaf) keeps its relay:
  // it reaches the sender alone, as the sender's one word of what the leaf
  // holds, and pruning it changed which lossy runs livelock on lines and
  // trees for no saving worth having (docs/acbba.md "Relay pruning").
  if (mine.size() < 2) return covers;
  for (const AgentIndex k : mine) {
    if (complete) {
      covers[static_cast<std::size_t>(k)] = 1;
      continue;
    }
    const std::vector<AgentIndex>& theirs = graph.neighbours(k);
    bool all = true;
    for (const AgentIndex w : mine) {
      if (w != k && !std::binary_search(theirs.begin(), theirs.end(), w)) {
        all = false;
        break;
      }
    }
    covers[static_cast<std::size_t>(k)] = all ? 1 : 0;
  }
  return covers;
}

bool topology_is_static(const net::Config& network) {
  return network.flaps.mean_up == net::kForever && network.script.empty();
}

}  // namespace teamtask::acbba
