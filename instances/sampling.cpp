// Drawing agents and tasks from a FamilyParams. The order of draws is part of
// the determinism contract: changing it changes every generated instance, so
// treat it like a file format (docs/instances.md, "Determinism").
#include <algorithm>
#include <cmath>

#include "instances/family_params.hpp"

namespace teamtask::instances::detail {
namespace {

struct Centre {
  double x = 0.0;
  double y = 0.0;
};

// Cluster count for m tasks: ceil(m / 8) clamped to [2, 6], never more than m.
int cluster_count(int m) {
  if (m <= 0) return 0;
  const int c = std::clamp((m + 7) / 8, 2, 6);
  return std::min(c, m);
}

// Uniform point in the disc of radius r around c, by rejection from the
// enclosing square (no trigonometry, so libm cannot change the result).
Centre point_in_disc(Rng& rng, const Centre& c, double r) {
  for (;;) {
    const double u = rng.uniform(-1.0, 1.0);
    const double v = rng.uniform(-1.0, 1.0);
    if (u * u + v * v <= 1.0) return {c.x + r * u, c.y + r * v};
  }
}

}  // namespace

double snap(double x, int decimals) {
  double scale = 1.0;
  for (int k = 0; k < decimals; ++k) scale *= 10.0;
  const double y = std::round(x * scale) / scale;
  return y == 0.0 ? 0.0 : y;  // no negative zero in files
}

double draw(Rng& rng, const Range& r, int decimals) {
  return snap(rng.uniform(r.lo, r.hi), decimals);
}

std::size_t kind_of(KindRule rule, std::size_t k, std::size_t n, std::size_t kinds) {
  if (rule == KindRule::halves && kinds == 2) return 2 * (k + 1) <= n ? 0 : 1;
  return k % kinds;
}

std::vector<Agent> make_agents(const FamilyParams& p, int n, Rng& rng) {
  constexpr int kVelocityDecimals = 1;
  constexpr int kFuelDecimals = 5;
  std::vector<Agent> agents;
  agents.reserve(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    const AgentKind& kind = p.agent_kinds[kind_of(p.rule, static_cast<std::size_t>(k),
                                                  static_cast<std::size_t>(n),
                                                  p.agent_kinds.size())];
    Agent a;
    a.id = k;
    a.type = kind.type;
    a.start.x = draw(rng, p.agent_area.x, p.position_decimals);
    a.start.y = draw(rng, p.agent_area.y, p.position_decimals);
    a.start.z = draw(rng, kind.z, p.position_decimals);
    a.velocity = draw(rng, kind.velocity, kVelocityDecimals);
    a.fuel = draw(rng, kind.fuel, kFuelDecimals);
    a.avail = draw(rng, p.avail, p.time_decimals);
    if (p.endurance) {
      a.return_by = snap(a.avail + rng.uniform(p.endurance->lo, p.endurance->hi), p.time_decimals);
    }
    agents.push_back(std::move(a));
  }
  return agents;
}

std::vector<Task> make_tasks(const FamilyParams& p, int m, Rng& rng) {
  constexpr int kValueDecimals = 1;
  constexpr int kDiscountDecimals = 5;
  std::vector<Centre> centres;
  if (p.clusters) {
    const double r = p.clusters->radius;
    const int count = cluster_count(m);
    for (int c = 0; c < count; ++c) {
      const double x = rng.uniform(p.task_area.x.lo + r, p.task_area.x.hi - r);
      const double y = rng.uniform(p.task_area.y.lo + r, p.task_area.y.hi - r);
      centres.push_back({x, y});
    }
  }
  std::vector<Task> tasks;
  tasks.reserve(static_cast<std::size_t>(m));
  for (int j = 0; j < m; ++j) {
    const TaskKind& kind = p.task_kinds[kind_of(p.rule, static_cast<std::size_t>(j),
                                                static_cast<std::size_t>(m), p.task_kinds.size())];
    Task t;
    t.id = j;
    t.type = kind.type;
    if (centres.empty()) {
      t.pos.x = draw(rng, p.task_area.x, p.position_decimals);
      t.pos.y = draw(rng, p.task_area.y, p.position_decimals);
    } else {
      const auto c = static_cast<std::size_t>(
          rng.integer(0, static_cast<std::int64_t>(centres.size()) - 1));
      const Centre q = point_in_disc(rng, centres[c], p.clusters->radius);
      t.pos.x = snap(q.x, p.position_decimals);
      t.pos.y = snap(q.y, p.position_decimals);
    }
    t.pos.z = draw(rng, kind.z, p.position_decimals);
    t.duration = draw(rng, kind.duration, p.time_decimals);
    const WindowRule& w = p.windows;
    const double width = snap(
        w.per_duration * t.duration + rng.uniform(w.width.lo, w.width.hi), p.time_decimals);
    const double latest = w.fit_in_span ? std::max(0.0, w.span - width) : w.span;
    t.start = draw(rng, {0.0, latest}, p.time_decimals);
    t.end = snap(t.start + width, p.time_decimals);
    t.value = draw(rng, kind.value, kValueDecimals);
    t.discount = draw(rng, kind.discount, kDiscountDecimals);
    tasks.push_back(std::move(t));
  }
  return tasks;
}

std::optional<std::map<std::string, std::vector<std::string>>> used_compatibility(
    const FamilyParams& p, const std::vector<Task>& tasks) {
  if (!p.compatibility) return std::nullopt;
  std::map<std::string, std::vector<std::string>> used;
  for (const auto& [agent_type, allowed] : *p.compatibility) {
    std::vector<std::string>& out = used[agent_type];
    for (const std::string& type : allowed) {
      const bool present = std::any_of(tasks.begin(), tasks.end(),
                                       [&](const Task& t) { return t.type == type; });
      if (present) out.push_back(type);
    }
  }
  return used;
}

}  // namespace teamtask::instances::detail
