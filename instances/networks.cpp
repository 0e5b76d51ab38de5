// Communication graphs requested on the command line, as `network` (docs/spec.md §1)
// objects over agent ids 0..n-1.
#include <algorithm>
#include <numeric>

#include "instances/family_params.hpp"

namespace teamtask::instances::detail {
namespace {

std::pair<int, int> ordered(int u, int v) { return u < v ? std::pair{u, v} : std::pair{v, u}; }

// Random spanning tree: agents in a seeded random order; the k-th agent of
// that order (k >= 1) attaches to a uniformly chosen earlier one.
std::vector<std::pair<int, int>> random_tree(int n, Rng& rng) {
  std::vector<int> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  rng.shuffle(order);
  std::vector<std::pair<int, int>> edges;
  for (int k = 1; k < n; ++k) {
    const auto parent = static_cast<std::size_t>(rng.integer(0, k - 1));
    edges.push_back(ordered(order[parent], order[static_cast<std::size_t>(k)]));
  }
  std::sort(edges.begin(), edges.end());
  return edges;
}

}  // namespace

Network make_network(NetworkShape shape, int n, double range, Rng& rng) {
  Network net;
  switch (shape) {
    case NetworkShape::full:
      net.kind = Network::Kind::full;
      return net;
    case NetworkShape::range:
      net.kind = Network::Kind::range;
      net.range = range;
      return net;
    case NetworkShape::line:
    case NetworkShape::ring:
      for (int k = 1; k < n; ++k) net.edges.emplace_back(k - 1, k);
      // A ring closes the line; with two agents the closing edge would repeat 0-1.
      if (shape == NetworkShape::ring && n >= 3) net.edges.emplace_back(0, n - 1);
      break;
    case NetworkShape::star:
      for (int k = 1; k < n; ++k) net.edges.emplace_back(0, k);
      break;
    case NetworkShape::tree:
      net.edges = random_tree(n, rng);
      break;
  }
  net.kind = Network::Kind::edges;
  return net;
}

}  // namespace teamtask::instances::detail
