#pragma once
// Internal: the fully resolved parameter set of one family under one profile
// (every number a generator uses), and the sampling helpers shared by the
// family generators. Not part of the public API; see docs/instances.md for the
// tables these structs encode.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "instances/generate.hpp"
#include "instances/rng.hpp"
#include "model/problem.hpp"

namespace teamtask::instances::detail {

/// A closed sampling range [lo, hi]; lo == hi gives a constant.
struct Range {
  double lo = 0.0;
  double hi = 0.0;
};

/// An axis-aligned box of positions (m).
struct Box {
  Range x;
  Range y;
};

/// One agent type and its sampled attributes.
struct AgentKind {
  std::string type;
  Range velocity;  ///< m/s
  Range fuel;      ///< cost per metre
  Range z;         ///< start altitude (m)
};

/// One task type and its sampled attributes.
struct TaskKind {
  std::string type;
  Range value;
  Range duration;  ///< s
  Range discount;  ///< 1/s
  Range z;         ///< altitude (m)
};

/// How types are dealt to the k-th of n items (agents or tasks).
enum class KindRule {
  cyclic,  ///< item k gets kind k mod (number of kinds)
  halves,  ///< MIT rule for two kinds: item k (0-based) gets kind 0 iff (k+1)/n <= 1/2
};

/// Time windows: width w = per_duration * duration + U(width); the start is
/// U[0, span - w] when fit_in_span (the window ends inside the horizon), else
/// U[0, span]; end = start + w.
struct WindowRule {
  double span = 0.0;
  bool fit_in_span = true;
  double per_duration = 0.0;
  Range width;
};

/// Clustered task positions: `count` clusters of radius `radius`.
struct ClusterRule {
  double radius = 0.0;  ///< m; centres are drawn at least `radius` inside the area
};

struct FamilyParams {
  Box task_area;                 ///< task positions (x, y)
  Box agent_area;                ///< agent start positions (x, y)
  Range avail;                   ///< agent availability (s)
  std::vector<AgentKind> agent_kinds;
  std::vector<TaskKind> task_kinds;
  KindRule rule = KindRule::cyclic;
  /// agent type -> task types; nullopt: everyone does everything.
  std::optional<std::map<std::string, std::vector<std::string>>> compatibility;
  WindowRule windows;
  std::optional<Range> endurance;      ///< return_by = avail + U(endurance), when set
  std::optional<ClusterRule> clusters;  ///< clustered task positions, when set
  int position_decimals = 1;           ///< grid of positions: 10^-k m
  int time_decimals = 1;               ///< grid of times and durations: 10^-k s
  int default_max_bundle = 4;          ///< L_t when the user gives none
  /// Speeds of moving targets when none are given: below every agent
  /// speed of the family (docs/instances.md, "Moving targets").
  Range target_speed;
};

/// The parameters of `family` under `profile` (profiles.cpp).
FamilyParams family_params(Family family, Profile profile);

/// x rounded to the grid 10^-decimals: std::round(x * 10^k) / 10^k.
double snap(double x, int decimals);

/// A draw from `r`, snapped to the grid.
double draw(Rng& rng, const Range& r, int decimals);

/// Index of the kind of item k of n under `rule` with `kinds` kinds.
std::size_t kind_of(KindRule rule, std::size_t k, std::size_t n, std::size_t kinds);

/// The agents of an instance: ids 0..n-1, drawn from `rng` (sampling.cpp).
std::vector<Agent> make_agents(const FamilyParams& p, int n, Rng& rng);

/// The tasks of an instance: ids 0..m-1, positions uniform in the area or
/// clustered (sampling.cpp).
std::vector<Task> make_tasks(const FamilyParams& p, int m, Rng& rng);

/// The compatibility map restricted to task types that some task uses, or
/// nullopt when the family has none. Unused types would be accepted
/// (docs/spec.md §1); leaving them out keeps generated files minimal and
/// byte-identical to those of earlier versions.
std::optional<std::map<std::string, std::vector<std::string>>> used_compatibility(
    const FamilyParams& p, const std::vector<Task>& tasks);

/// Gives round(fraction * N_t) of `tasks` a horizontal velocity (vz = 0) of
/// speed U[speed.lo, speed.hi] and a direction uniform on the circle, every
/// draw from `rng` (moving.cpp); the other tasks and fields are untouched.
void make_moving(std::vector<Task>& tasks, double fraction, const SpeedRange& speed, Rng& rng);

/// The `network` (docs/spec.md §1) object for the requested shape over agent ids 0..n-1
/// (networks.cpp). `rng` is used by the random tree only.
Network make_network(NetworkShape shape, int n, double range, Rng& rng);

}  // namespace teamtask::instances::detail
