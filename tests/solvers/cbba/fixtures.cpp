#include "tests/solvers/cbba/fixtures.hpp"

namespace teamtask::cbba::testing {

Problem line_problem(int agents, int max_bundle, std::vector<std::pair<int, int>> edges,
                     const std::function<void(Problem::Data&)>& edit) {
  Problem::Data d{.name = "cbba-line", .max_bundle = max_bundle};
  for (int i = 0; i < agents; ++i) {
    d.agents.push_back(Agent{.id = i, .type = "u", .start = {0, 5000.0 * i, 0}, .velocity = 1});
  }
  for (int j = 0; j < 4; ++j) {
    d.tasks.push_back(Task{.id = j, .type = "t", .value = 100.0 - 10.0 * j, .start = 0,
                           .end = 1000, .pos = {10.0 * (j + 1), 0, 0}});
  }
  if (!edges.empty()) {
    d.network.kind = Network::Kind::edges;
    d.network.edges = std::move(edges);
  }
  if (edit) edit(d);
  return Problem(std::move(d));
}

}  // namespace teamtask::cbba::testing
