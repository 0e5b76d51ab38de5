// Public entry points of the generators: names, option validation, and the
// assembly of a Problem from a family's parameters (profiles.cpp), the agent
// and task samplers (sampling.cpp) and the network shapes (networks.cpp).
#include "instances/generate.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "instances/family_params.hpp"
#include "instances/rng.hpp"

namespace teamtask::instances {
namespace {

constexpr std::array<std::pair<Family, const char*>, 6> kFamilies{{
    {Family::uniform, "uniform"},
    {Family::clustered, "clustered"},
    {Family::tight_windows, "tight-windows"},
    {Family::heterogeneous, "heterogeneous"},
    {Family::return_deadline, "return"},
    {Family::tethered, "tethered"},
}};

constexpr std::array<std::pair<NetworkShape, const char*>, 6> kShapes{{
    {NetworkShape::full, "full"},
    {NetworkShape::range, "range"},
    {NetworkShape::line, "line"},
    {NetworkShape::ring, "ring"},
    {NetworkShape::star, "star"},
    {NetworkShape::tree, "tree"},
}};

/// Independent random streams of one seed, so that e.g. changing the number
/// of tasks leaves the agents unchanged (rng.hpp, Rng(seed, stream)).
/// The moving targets have a stream of their own, so that the static part of
/// an instance is the same with and without them.
enum Stream : std::uint64_t {
  kAgentStream = 1,
  kTaskStream = 2,
  kNetworkStream = 3,
  kScoreStream = 4,
  kMovingStream = 5,
};

/// Sizes beyond these are almost certainly typing mistakes.
constexpr int kMaxAgents = 100000;
constexpr int kMaxTasks = 1000000;

const char* rounding_name(Rounding r) {
  switch (r) {
    case Rounding::none: return "none";
    case Rounding::floor: return "floor";
    case Rounding::nearest: return "nearest";
  }
  return "?";
}

/// Shortest text that reads back as exactly `v` (names and provenance).
std::string number_text(double v) {
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  return ec == std::errc{} ? std::string(buffer, end) : std::string("nan");
}

SpeedRange resolved_speed(const GeneratorOptions& o) {
  return o.target_speed.value_or(default_target_speed(o.family, o.profile));
}

std::string instance_name(const GeneratorOptions& o) {
  std::string name = std::string(to_string(o.family)) + "-a" + std::to_string(o.agents) + "-t" +
                     std::to_string(o.tasks) + "-s" + std::to_string(o.seed);
  if (o.profile == Profile::mit) name += "-mit";
  if (o.score != ScoreMode::exponential) name += std::string("-") + to_string(o.score);
  if (o.distance.round != Rounding::none) {
    name += std::string("-") + rounding_name(o.distance.round) + std::to_string(o.distance.decimals);
  }
  if (o.moving > 0.0) {
    name += "-mv" + number_text(o.moving);
    const SpeedRange speed = resolved_speed(o);
    if (speed != default_target_speed(o.family, o.profile)) {
      name += "-ts" + number_text(speed.lo) + "-" + number_text(speed.hi);
    }
  }
  return name;
}

// The options, as the JSON text of the "x-generator" extension member.
std::string provenance(const GeneratorOptions& o, int max_bundle) {
  std::string json = "{\"family\":\"" + std::string(to_string(o.family)) + "\"";
  json += ",\"profile\":\"" + std::string(o.profile == Profile::mit ? "mit" : "teamtask") + "\"";
  json += ",\"agents\":" + std::to_string(o.agents);
  json += ",\"tasks\":" + std::to_string(o.tasks);
  json += ",\"seed\":" + std::to_string(o.seed);
  json += ",\"max_bundle\":" + std::to_string(max_bundle);
  json += ",\"network\":\"" + std::string(to_string(o.network)) + "\"";
  if (o.score != ScoreMode::exponential) json += ",\"score\":\"" + std::string(to_string(o.score)) + "\"";
  if (o.distance.round != Rounding::none) {
    json += ",\"distance\":{\"round\":\"" + std::string(rounding_name(o.distance.round)) +
            "\",\"decimals\":" + std::to_string(o.distance.decimals) + "}";
  }
  if (o.moving > 0.0) {
    const SpeedRange speed = resolved_speed(o);
    json += ",\"moving\":" + number_text(o.moving) + ",\"target_speed\":[" +
            number_text(speed.lo) + "," + number_text(speed.hi) + "]";
  }
  json += ",\"generator\":\"teamtask-instances/1\"}";
  return json;
}

}  // namespace

SpeedRange default_target_speed(Family family, Profile profile) {
  const detail::Range r = detail::family_params(family, profile).target_speed;
  return {.lo = r.lo, .hi = r.hi};
}

const char* to_string(Family f) {
  for (const auto& [family, name] : kFamilies) {
    if (family == f) return name;
  }
  return "?";
}

std::optional<Family> parse_family(const std::string& name) {
  for (const auto& [family, text] : kFamilies) {
    if (name == text) return family;
  }
  return std::nullopt;
}

std::vector<std::string> family_names() {
  std::vector<std::string> names;
  for (const auto& entry : kFamilies) names.emplace_back(entry.second);
  return names;
}

const char* to_string(NetworkShape s) {
  for (const auto& [shape, name] : kShapes) {
    if (shape == s) return name;
  }
  return "?";
}

std::optional<NetworkShape> parse_network_shape(const std::string& name) {
  for (const auto& [shape, text] : kShapes) {
    if (name == text) return shape;
  }
  return std::nullopt;
}

std::vector<std::string> GeneratorOptions::validate() const {
  std::vector<std::string> problems;
  if (agents < 1) {
    problems.push_back("agents: expected at least 1 agent, got " + std::to_string(agents));
  } else if (agents > kMaxAgents) {
    problems.push_back("agents: expected at most " + std::to_string(kMaxAgents) + ", got " +
                       std::to_string(agents));
  }
  if (tasks < 0) {
    problems.push_back("tasks: expected a number of tasks >= 0, got " + std::to_string(tasks));
  } else if (tasks > kMaxTasks) {
    problems.push_back("tasks: expected at most " + std::to_string(kMaxTasks) + ", got " +
                       std::to_string(tasks));
  }
  if (max_bundle && *max_bundle < 1) {
    problems.push_back("max_bundle: expected L_t >= 1, got " + std::to_string(*max_bundle));
  }
  if (network == NetworkShape::range && !(std::isfinite(range) && range > 0.0)) {
    problems.push_back("range: the range network needs a communication range > 0 m, got " +
                       std::to_string(range));
  }
  if (family == Family::tethered) {
    if (tasks != agents) {
      problems.push_back("tasks: the tethered family deploys N UAVs to N locations, so tasks (" +
                         std::to_string(tasks) + ") must equal agents (" +
                         std::to_string(agents) + ")");
    }
    if (max_bundle && *max_bundle != 1) {
      problems.push_back("max_bundle: the tethered family has L_t = 1 (one location per UAV), "
                         "got " + std::to_string(*max_bundle));
    }
  }
  if (distance.decimals < 0 || distance.decimals > 9) {
    problems.push_back("distance.decimals: expected 0..9 digits after the decimal point, got " +
                       std::to_string(distance.decimals));
  }
  if (!(std::isfinite(moving) && moving >= 0.0 && moving <= 1.0)) {
    problems.push_back("moving: expected a fraction of moving tasks in [0, 1], got " +
                       number_text(moving));
  }
  if (target_speed) {
    const SpeedRange& v = *target_speed;
    if (!(std::isfinite(v.lo) && std::isfinite(v.hi) && v.lo >= 0.0 && v.lo <= v.hi &&
          v.hi <= limits::kVelocity)) {
      problems.push_back("target_speed: expected speeds 0 <= LO <= HI <= 1e9 m/s, got " +
                         number_text(v.lo) + ":" + number_text(v.hi));
    } else if (!(moving > 0.0)) {
      problems.push_back("target_speed: only meaningful with a moving fraction > 0");
    }
  }
  if (moving > 0.0 && distance.round != Rounding::none) {
    problems.push_back("moving: distance rounding is not defined for moving targets "
                       "(docs/spec.md §4); use moving targets or distance rounding, not both");
  }
  if (fuel_model != FuelModel::constant && fuel_model != FuelModel::path) {
    problems.push_back("fuel_model: expected constant or path");
  }
  return problems;
}

Problem generate(const GeneratorOptions& options) {
  const std::vector<std::string> problems = options.validate();
  if (!problems.empty()) {
    std::string what = "invalid generator options: " + problems.front();
    for (std::size_t k = 1; k < problems.size(); ++k) what += "; " + problems[k];
    throw std::invalid_argument(what);
  }
  const detail::FamilyParams params = detail::family_params(options.family, options.profile);

  Rng agent_rng(options.seed, kAgentStream);
  Rng task_rng(options.seed, kTaskStream);
  Rng network_rng(options.seed, kNetworkStream);

  Problem::Data data;
  data.name = instance_name(options);
  data.max_bundle = options.max_bundle.value_or(params.default_max_bundle);
  data.fuel_model = options.fuel_model;
  data.agents = detail::make_agents(params, options.agents, agent_rng);
  data.tasks = detail::make_tasks(params, options.tasks, task_rng);
  Rng score_rng(options.seed, kScoreStream);
  detail::draw_scores(data.tasks, options.score, score_rng);
  data.compatibility = detail::used_compatibility(params, data.tasks);
  if (options.moving > 0.0) {
    Rng moving_rng(options.seed, kMovingStream);
    detail::make_moving(data.tasks, options.moving, resolved_speed(options), moving_rng);
  }
  data.distance = options.distance;
  data.network = detail::make_network(options.network, options.agents, options.range, network_rng);
  data.extensions["x-generator"] = provenance(options, data.max_bundle);
  return Problem(std::move(data));
}

}  // namespace teamtask::instances
