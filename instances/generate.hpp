#pragma once
// Seeded instance families: the same options give a byte-identical
// instance on every run and machine (own generator, see instances/rng.hpp).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "instances/scores.hpp"
#include "model/problem.hpp"

namespace teamtask::instances {

enum class Family { uniform, clustered, tight_windows, heterogeneous, return_deadline, tethered };
/// CLI name of a family: "uniform", "clustered", "tight-windows", "heterogeneous", "return", "tethered".
const char* to_string(Family f);
std::optional<Family> parse_family(const std::string& name);
std::vector<std::string> family_names();

/// Communication graph requested on the command line; range and the named
/// shapes become `network` (docs/spec.md §1) objects ("range" or explicit "edges").
enum class NetworkShape { full, range, line, ring, star, tree };
const char* to_string(NetworkShape s);
std::optional<NetworkShape> parse_network_shape(const std::string& name);

/// Parameter ranges: `teamtask` (documented in docs/instances.md) or `mit`
/// (the MIT reference CBBA code's defaults).
enum class Profile { teamtask, mit };

/// A closed range of target speeds [lo, hi] (m/s), `generate --target-speed LO:HI`.
struct SpeedRange {
  double lo = 0.0;
  double hi = 0.0;
  bool operator==(const SpeedRange&) const = default;
};

/// The target speeds used when moving targets are asked for without a range:
/// below the slowest agent speed of the family under the profile
/// (docs/instances.md, "Moving targets").
SpeedRange default_target_speed(Family family, Profile profile);

struct GeneratorOptions {
  Family family = Family::uniform;
  int agents = 5;                         ///< N_a >= 1
  int tasks = 20;                         ///< N_t >= 0 (tethered: must equal agents)
  std::uint64_t seed = 1;
  std::optional<int> max_bundle;          ///< L_t; default per family
  NetworkShape network = NetworkShape::full;
  double range = 0.0;                     ///< for NetworkShape::range (m)
  Profile profile = Profile::teamtask;
  FuelModel fuel_model = FuelModel::constant;
  ScoreMode score = ScoreMode::exponential;  ///< task score functions (scores.hpp)
  /// The instance's `distance` convention (docs/spec.md §1); rounding changes no drawn
  /// value, only how legs are measured. decimals 0..9.
  DistanceRule distance;
  /// Fraction of the tasks that move (docs/instances.md, "Moving targets"):
  /// round(moving * N_t) tasks, chosen with their velocities from a random
  /// stream of their own, so every other field is that of moving = 0. In [0, 1].
  double moving = 0.0;
  /// Speed range of the moving tasks; nullopt: default_target_speed(family, profile).
  /// Only meaningful with moving > 0; finite, 0 <= lo <= hi.
  std::optional<SpeedRange> target_speed;
  /// Every problem in the options; returns one message per problem (empty: valid).
  std::vector<std::string> validate() const;
};

/// The instance named "<family>-a<N>-t<M>-s<seed>" (then "-mit", "-<score>",
/// "-floor<K>" / "-nearest<K>" when those differ from the defaults, and
/// "-mv<F>" with moving targets, followed by "-ts<LO>-<HI>" when the speed
/// range is not the default). Throws std::invalid_argument
/// when options.validate() is not empty.
Problem generate(const GeneratorOptions& options);

}  // namespace teamtask::instances
