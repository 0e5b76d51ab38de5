#include "tiny.hpp"

#include <random>

#include "verify/check.hpp"

namespace teamtask::testing {

Problem tiny_problem(std::uint64_t seed, const TinyOptions& o) {
  std::mt19937_64 rng(seed);
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  auto integer = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  Problem::Data d{.name = "tiny-" + std::to_string(seed),
                  .max_bundle = o.max_bundle > 0 ? o.max_bundle : integer(1, 4),
                  .fuel_model = o.fuel};
  const int na = integer(1, o.max_agents);
  const int nt = integer(0, o.max_tasks);
  const bool typed = integer(0, 2) == 0;
  for (int i = 0; i < na; ++i) {
    Agent a{.id = 10 + 3 * i,
            .type = typed && i % 2 == 1 ? "car" : "quad",
            .avail = integer(0, 3) == 0 ? uniform(0, 30) : 0.0,
            .start = {uniform(0, 100), uniform(0, 100), uniform(0, 5)},
            .velocity = uniform(1, 4),
            .fuel = integer(0, 2) == 0 ? 0.0 : uniform(0, 0.3)};
    if (integer(0, 2) == 0) a.return_by = uniform(60, 250);
    if (a.return_by && integer(0, 1) == 0) a.return_to = Point{uniform(0, 100), uniform(0, 100), 0};
    d.agents.push_back(a);
  }
  for (int j = 0; j < nt; ++j) {
    const double start = uniform(0, 120);
    Task t{.id = 5 * j + 1,
           .type = typed && j % 3 == 0 ? "rescue" : "track",
           .value = uniform(5, 100),
           .start = start,
           .end = start + (integer(0, 3) == 0 ? 0.0 : uniform(0, 150)),
           .duration = integer(0, 3) == 0 ? 0.0 : uniform(0, 20),
           .pos = {uniform(0, 100), uniform(0, 100), 0},
           .discount = integer(0, 2) == 0 ? 0.0 : uniform(0, 0.05)};
    d.tasks.push_back(t);
  }
  if (typed) {
    d.compatibility = std::map<std::string, std::vector<std::string>>{
        {"quad", {"track", "rescue"}}, {"car", {"rescue"}}};
    bool rescue = false, track = false;
    for (const Task& t : d.tasks) (t.type == "rescue" ? rescue : track) = true;
    for (auto& [type, tasks] : *d.compatibility) {
      std::erase_if(tasks, [&](const std::string& s) { return s == "rescue" ? !rescue : !track; });
    }
  }
  if (integer(0, 3) == 0) d.distance = DistanceRule{.round = Rounding::floor, .decimals = 1};
  return Problem(std::move(d));
}

Problem family_problem(instances::Family family, int agents, int tasks, std::uint64_t seed,
                       FuelModel fuel, int max_bundle) {
  instances::GeneratorOptions g{.family = family, .agents = agents, .tasks = tasks, .seed = seed,
                                .fuel_model = fuel};
  if (max_bundle > 0) g.max_bundle = max_bundle;
  return instances::generate(g);
}

std::string violation(const Problem& problem, const Solution& solution) {
  const verify::CheckReport r = verify::check(problem, to_record(problem, solution));
  return r.ok() ? std::string() : r.violation->message;
}

}  // namespace teamtask::testing
