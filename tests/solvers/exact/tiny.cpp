#include "tiny.hpp"

#include <algorithm>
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

Problem::Data identical_team(std::uint64_t seed, int m, int max_tasks, FuelModel fuel) {
  const Problem base = tiny_problem(seed, {.max_agents = 1, .max_tasks = max_tasks, .fuel = fuel});
  Problem::Data d = base.data();
  for (Task& t : d.tasks) t.discount = 0.0;
  const Agent a = d.agents.front();
  d.agents.clear();
  for (int k = 0; k < m; ++k) {
    Agent b = a;
    b.id = 10 + 3 * k;
    d.agents.push_back(b);
  }
  d.name += "-team" + std::to_string(m);
  return d;
}

Problem family_problem(instances::Family family, int agents, int tasks, std::uint64_t seed,
                       FuelModel fuel, int max_bundle) {
  instances::GeneratorOptions g{.family = family, .agents = agents, .tasks = tasks, .seed = seed,
                                .fuel_model = fuel};
  if (max_bundle > 0) g.max_bundle = max_bundle;
  return instances::generate(g);
}

const char* to_string(ScoreMix mix) {
  switch (mix) {
    case ScoreMix::linear_rising: return "linear_rising";
    case ScoreMix::linear_falling: return "linear_falling";
    case ScoreMix::triangular_one: return "triangular_one";
    case ScoreMix::triangular_two: return "triangular_two";
    case ScoreMix::piecewise: return "piecewise";
    case ScoreMix::mixed: return "mixed";
    case ScoreMix::non_increasing: return "non_increasing";
    case ScoreMix::gaussian: return "gaussian";
  }
  return "?";
}

Problem with_scores(const Problem& problem, ScoreMix mix, std::uint64_t seed) {
  std::mt19937_64 rng(seed * 0x9e3779b97f4a7c15ULL + 17);
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  auto integer = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  Problem::Data d = problem.data();
  for (Task& t : d.tasks) {
    const double w = std::max(1.0, t.end - t.start);
    ScoreMix kind = mix;
    if (mix == ScoreMix::mixed) {
      const int k = integer(0, 5);
      kind = k == 5 ? ScoreMix::mixed : static_cast<ScoreMix>(k);  // mixed here: exponential, discount 0
    }
    ScoreFunction f;
    switch (kind) {
      case ScoreMix::linear_rising:
        f.kind = ScoreFunction::Kind::linear;
        f.slope = -t.value * uniform(0.2, 2.0) / w;
        break;
      case ScoreMix::linear_falling:
        f.kind = ScoreFunction::Kind::linear;
        f.slope = t.value * uniform(0.2, 2.0) / w;
        break;
      case ScoreMix::triangular_one:
      case ScoreMix::triangular_two:
      case ScoreMix::gaussian: {
        f.kind = ScoreFunction::Kind::revisit;
        f.shape = kind == ScoreMix::gaussian ? ScoreFunction::Shape::gaussian : ScoreFunction::Shape::triangular;
        const int peaks = kind == ScoreMix::triangular_one ? 1 : 2;
        for (int k = 0; k < peaks; ++k) {
          f.peaks.push_back({.time = uniform(t.start - 0.2 * w, t.end + 0.2 * w),
                             .width = uniform(0.1 * w, 0.8 * w) + 1.0,
                             .weight = k == 0 ? 1.0 : uniform(0.3, 1.0)});
        }
        break;
      }
      case ScoreMix::piecewise: {
        f.kind = ScoreFunction::Kind::piecewise;
        std::vector<double> times;
        for (int k = 0; k < 4; ++k) times.push_back(uniform(t.start - 0.1 * w, t.end + 0.1 * w));
        std::sort(times.begin(), times.end());
        for (std::size_t k = 0; k < times.size(); ++k) {
          if (k > 0 && times[k] <= times[k - 1]) continue;
          f.points.push_back({.t = times[k], .r = t.value * uniform(0.0, 1.0)});
        }
        break;
      }
      case ScoreMix::mixed:
        t.discount = 0.0;  // exponential without discount: constant, piecewise linear
        break;
      case ScoreMix::non_increasing:
        switch (integer(0, 3)) {
          case 0:
            f.kind = ScoreFunction::Kind::linear;
            f.slope = t.value * uniform(0.0, 2.0) / w;
            break;
          case 1: break;  // the default exponential, discount as drawn
          case 2: {
            f.kind = ScoreFunction::Kind::piecewise;
            double r = t.value;
            for (int k = 0; k < 3; ++k) {
              f.points.push_back({.t = t.start + k * w / 3.0, .r = r});
              r *= uniform(0.2, 1.0);
            }
            break;
          }
          default:
            f.kind = ScoreFunction::Kind::revisit;
            f.shape = integer(0, 1) == 0 ? ScoreFunction::Shape::gaussian : ScoreFunction::Shape::triangular;
            f.peaks.push_back({.time = t.start - uniform(0.0, 0.5 * w), .width = uniform(0.2, 1.0) * w});
            break;
        }
        break;
    }
    t.score = f;
  }
  return Problem(std::move(d));
}

std::string violation(const Problem& problem, const Solution& solution) {
  const verify::CheckReport r = verify::check(problem, to_record(problem, solution));
  return r.ok() ? std::string() : r.violation->message;
}

}  // namespace teamtask::testing
