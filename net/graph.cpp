#include "net/graph.hpp"

#include <algorithm>
#include <deque>

namespace teamtask::net {

Graph::Graph(int n) : lists_(static_cast<std::size_t>(std::max(0, n))) {}

Graph Graph::complete(int n) {
  Graph g(n);
  for (std::size_t i = 0; i < g.lists_.size(); ++i) {
    g.lists_[i].reserve(g.lists_.size() - 1);
    for (std::size_t k = 0; k < g.lists_.size(); ++k) {
      if (k != i) g.lists_[i].push_back(static_cast<AgentIndex>(k));
    }
  }
  g.complete_ = true;
  return g;
}

Graph Graph::within_range(const std::vector<Point>& positions, double range) {
  Graph g(static_cast<int>(positions.size()));
  for (std::size_t i = 0; i < positions.size(); ++i) {
    for (std::size_t k = 0; k < positions.size(); ++k) {
      if (k != i && euclidean(positions[i], positions[k]) <= range) {
        g.lists_[i].push_back(static_cast<AgentIndex>(k));
      }
    }
  }
  return g;
}

Graph Graph::of(const Problem& problem) {
  const Network& network = problem.data().network;
  switch (network.kind) {
    case Network::Kind::full:
      return complete(problem.num_agents());
    case Network::Kind::range: {
      std::vector<Point> starts;
      for (const Agent& a : problem.agents()) starts.push_back(a.start);
      return within_range(starts, network.range);
    }
    case Network::Kind::edges: {
      Graph g(problem.num_agents());
      for (const auto& [u, v] : network.edges) g.link(problem.agent_index(u), problem.agent_index(v));
      return g;
    }
  }
  return Graph(problem.num_agents());
}

bool Graph::linked(AgentIndex a, AgentIndex b) const {
  if (complete_) return a != b && b >= 0 && b < size() && a >= 0 && a < size();
  const auto& list = neighbours(a);
  return std::binary_search(list.begin(), list.end(), b);
}

bool Graph::link(AgentIndex a, AgentIndex b) {
  if (a == b || linked(a, b)) return false;
  auto& la = lists_[static_cast<std::size_t>(a)];
  auto& lb = lists_[static_cast<std::size_t>(b)];
  la.insert(std::lower_bound(la.begin(), la.end(), b), b);
  lb.insert(std::lower_bound(lb.begin(), lb.end(), a), a);
  return true;
}

bool Graph::unlink(AgentIndex a, AgentIndex b) {
  if (!linked(a, b)) return false;
  auto& la = lists_[static_cast<std::size_t>(a)];
  auto& lb = lists_[static_cast<std::size_t>(b)];
  la.erase(std::lower_bound(la.begin(), la.end(), b));
  lb.erase(std::lower_bound(lb.begin(), lb.end(), a));
  complete_ = false;
  return true;
}

long long Graph::links() const {
  long long twice = 0;
  for (const auto& list : lists_) twice += static_cast<long long>(list.size());
  return twice / 2;
}

std::vector<int> Graph::hops_from(AgentIndex source) const {
  std::vector<int> dist(lists_.size(), kNone);
  std::deque<AgentIndex> queue{source};
  dist[static_cast<std::size_t>(source)] = 0;
  while (!queue.empty()) {
    const AgentIndex u = queue.front();
    queue.pop_front();
    for (const AgentIndex v : neighbours(u)) {
      if (dist[static_cast<std::size_t>(v)] == kNone) {
        dist[static_cast<std::size_t>(v)] = dist[static_cast<std::size_t>(u)] + 1;
        queue.push_back(v);
      }
    }
  }
  return dist;
}

bool Graph::connected() const {
  if (size() <= 1 || complete_) return true;
  const auto dist = hops_from(0);
  return std::none_of(dist.begin(), dist.end(), [](int d) { return d == kNone; });
}

int Graph::diameter() const {
  const int n = size();
  if (n <= 1) return 0;
  if (complete_) return 1;
  int diameter = 0;
  for (AgentIndex s = 0; s < n; ++s) {
    for (const int d : hops_from(s)) {
      if (d == kNone) return kNone;
      diameter = std::max(diameter, d);
    }
  }
  return diameter;
}

}  // namespace teamtask::net
