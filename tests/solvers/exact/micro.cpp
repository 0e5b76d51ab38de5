#include "micro.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>
#include <random>
#include <string>
#include <vector>

namespace teamtask::testing {
namespace {

/// Offsets of a window end or return deadline from the reference arrival:
/// exactly at it, and on both sides of the 1e-6 s tolerance.
constexpr double kShifts[] = {0.0, 0.0, 0.0, 0.5e-6, -0.5e-6, 1e-6, -1e-6, 0.999e-6, -1.001e-6, 2e-6, -2e-6};
/// Values whose sums tie to 1e-5 (1.0 vs 0.6 + 0.400005) or nearly so.
constexpr double kTieValues[] = {1.0, 0.6, 0.400005, 0.4, 0.399995, 0.2, 0.8, 0.600001, 1.000005};

}  // namespace

Problem micro_problem(std::uint64_t seed, const MicroOptions& o) {
  std::mt19937_64 rng(seed * 0x2545F4914F6CDD1DULL + 7);
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  auto integer = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  auto chance = [&](double q) { return uniform(0.0, 1.0) < q; };
  auto shift = [&] { return kShifts[integer(0, static_cast<int>(std::size(kShifts)) - 1)]; };
  // Coordinates with few decimals (exact sums on a line) or raw.
  const int digits = integer(0, 3);
  auto coordinate = [&](double lo, double hi) {
    const double v = uniform(lo, hi);
    if (digits == 3) return v;
    const double scale = std::pow(10.0, digits);
    return std::round(v * scale) / scale;
  };

  const int na = integer(1, 2);
  const int nt = integer(2, 5);
  Problem::Data d{.name = "micro-" + std::to_string(seed),
                  .max_bundle = chance(0.5) ? nt : integer(1, nt),
                  .fuel_model = chance(0.5) ? FuelModel::constant : FuelModel::path};
  switch (integer(0, 9)) {
    case 0: case 1: case 2: break;
    case 8: case 9: d.distance = {.round = Rounding::nearest, .decimals = std::array{0, 1, 6}[integer(0, 2)]}; break;
    default: d.distance = {.round = Rounding::floor, .decimals = std::array{0, 1, 2, 3, 6, 6}[integer(0, 5)]}; break;
  }
  const bool line = chance(0.5);
  const Point origin{coordinate(0, 5), coordinate(0, 5), 0};
  const Point direction = std::array{Point{1, 0, 0}, Point{0.6, 0.8, 0}, Point{0, 0, 1}}[integer(0, 2)];
  auto place = [&] {
    if (!line) return Point{coordinate(0, 20), coordinate(0, 20), 0};
    const double s = coordinate(-15, 15);
    return Point{origin.x + s * direction.x, origin.y + s * direction.y, origin.z + s * direction.z};
  };
  const bool ties = chance(0.4);  // values from kTieValues, or tied per route below
  const bool typed = na == 2 && chance(0.15);
  d.name += std::string(line ? " line" : " plane") + (ties ? " ties" : "") + (typed ? " typed" : "") +
            " round" + std::to_string(static_cast<int>(d.distance.round)) + "." +
            std::to_string(d.distance.decimals);

  for (int i = 0; i < na; ++i) {
    d.agents.push_back(Agent{.id = i,
                             .type = typed && i == 1 ? "car" : "quad",
                             .avail = chance(0.7) ? 0.0 : coordinate(0, 5),
                             .start = place(),
                             .velocity = std::array{1.0, 1.0, 2.0, 0.5, 3.0, uniform(0.7, 3.0)}[integer(0, 5)],
                             .fuel = chance(0.5) ? 0.0 : uniform(0.0, 0.05)});
  }
  for (int j = 0; j < nt; ++j) {
    Task t{.id = j,
           .type = typed && chance(0.5) ? "b" : "a",
           .value = ties ? kTieValues[integer(0, static_cast<int>(std::size(kTieValues)) - 1)]
                         : std::round(uniform(1, 10) * 100) / 100,
           .start = 0.0,
           .end = 0.0,
           .duration = chance(0.6) ? 0.0 : std::array{1.0, 2.0, 0.5, uniform(0, 3)}[integer(0, 3)],
           .pos = place()};
    if (o.discounted && chance(0.8)) t.discount = std::array{0.01, 0.05, 0.2, uniform(0, 0.1)}[integer(0, 3)];
    d.tasks.push_back(t);
  }

  // Reference routes, alternatives for their agents (route r belongs to
  // agent r mod na): each task on a random route (or none), in random order;
  // windows and deadlines are placed around the arrival times along them.
  const int routes = na + integer(0, 2);
  std::vector<int> order(static_cast<std::size_t>(nt));
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng);
  std::vector<double> ready(static_cast<std::size_t>(routes));
  std::vector<Point> at(static_cast<std::size_t>(routes));
  std::vector<std::vector<int>> members(static_cast<std::size_t>(routes));
  for (int r = 0; r < routes; ++r) {
    ready[r] = d.agents[r % na].avail;
    at[r] = d.agents[r % na].start;
  }
  for (const int j : order) {
    Task& t = d.tasks[j];
    const int r = integer(0, routes);  // routes: on none
    if (r == routes) {
      t.start = coordinate(0, 30);
      t.end = t.start + (chance(0.4) ? 0.0 : coordinate(0, 20));
      continue;
    }
    const Agent& a = d.agents[r % na];
    const double arrive = ready[r] + d.distance.apply(euclidean(at[r], t.pos)) / a.velocity;
    switch (integer(0, 5)) {
      case 0: case 1: t.start = t.end = std::max(0.0, arrive + shift()); break;  // width 0 at the arrival
      case 2: t.end = std::max(0.0, arrive + shift()); t.start = std::max(0.0, t.end - coordinate(0.5, 10)); break;
      case 3: t.start = arrive + std::abs(shift()) * 3 + (chance(0.5) ? 0.0 : coordinate(0, 3));
              t.end = t.start + coordinate(0, 10); break;  // waits for the start
      default: t.start = 0.0; t.end = arrive + coordinate(0, 40); break;
    }
    ready[r] = std::max(t.start, arrive) + t.duration;
    at[r] = t.pos;
    members[r].push_back(j);
  }
  if (ties) {
    // Every route worth 1 up to a few 1e-6: 1.0 vs 0.6 + 0.400005, ...
    constexpr double kSplits[][3] = {{1.0, 0, 0}, {0.6, 0.4, 0}, {0.5, 0.3, 0.2}};
    constexpr double kNudges[] = {0.0, 5e-6, -5e-6, 1e-6, 2e-6};
    for (const auto& route : members) {
      for (std::size_t k = 0; k < route.size(); ++k) {
        d.tasks[route[k]].value = route.size() <= 3 ? kSplits[route.size() - 1][k] : 0.25;
      }
      if (!route.empty()) d.tasks[route.back()].value += kNudges[integer(0, 4)];
    }
    for (Agent& a : d.agents) {
      if (chance(0.8)) a.fuel = 0.0;
    }
  }
  for (int i = 0; i < na; ++i) {
    Agent& a = d.agents[i];
    if (chance(0.3)) a.return_to = place();
    const int r = i + na * integer(0, (routes - 1 - i) / na);  // one of the agent's routes
    const double back = ready[r] + d.distance.apply(euclidean(at[r], a.home())) / a.velocity;
    const int kind = integer(0, 4);
    if (!members[r].empty() && kind <= 1) {
      a.return_by = back + shift();  // tight at the reference route
    } else if (kind == 2) {
      a.return_by = back + coordinate(0, 30);
    } else {
      a.return_to = std::nullopt;
    }
  }
  if (typed) {
    bool has_a = false, has_b = false;
    for (const Task& t : d.tasks) (t.type == "a" ? has_a : has_b) = true;
    std::map<std::string, std::vector<std::string>> compatibility{{"quad", {}}, {"car", {}}};
    if (has_a) compatibility["quad"].push_back("a");
    if (has_b) {
      compatibility["quad"].push_back("b");
      compatibility["car"].push_back("b");
    }
    d.compatibility = std::move(compatibility);
  }
  return Problem(std::move(d));
}

}  // namespace teamtask::testing
