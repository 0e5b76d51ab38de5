// The built-in campaigns. Each is an ordinary campaign document, so
// `teamtask campaign --print-preset NAME > my.json` is a starting point for
// one's own. Every exact and lp-bound run is bounded by the deterministic
// work limits (docs/exact.md "Work limits"); its time limit is only a
// safety net far above them, so results do not depend on the machine.

#include <array>
#include <utility>

#include "cli/campaign/config.hpp"
#include "model/error.hpp"

namespace teamtask::cli::campaign {
namespace {

// All methods, a few tiny instances: well under a minute on 2 cores.
constexpr const char* kSmoke = R"({
  "format": "teamtask-campaign/1",
  "name": "smoke",
  "instances": [
    {"family": "uniform", "agents": 3, "tasks": 8, "max_bundle": 3, "seeds": [1, 2]},
    {"family": "heterogeneous", "agents": 3, "tasks": 8, "max_bundle": 3, "seeds": [1]},
    {"family": "return", "agents": 3, "tasks": 8, "max_bundle": 3, "seeds": [1],
     "fuel_model": "path", "network": "line"},
    {"family": "tethered", "agents": 4, "seeds": [1]}
  ],
  "methods": [
    {"method": "sga"},
    {"method": "cbba"},
    {"method": "cbba", "options": {"bid-warping": true}},
    {"method": "cnp"},
    {"method": "cnp", "options": {"subcontract": true}},
    {"method": "exact", "options": {"time-limit": 60, "max-labels": 1000000, "max-nodes": 10000, "max-columns": 100000, "max-cg-rounds": 500}},
    {"method": "lp-bound", "options": {"time-limit": 60, "max-labels": 1000000, "max-nodes": 10000, "max-columns": 100000, "max-cg-rounds": 500}},
    {"method": "assignment", "when": {"max_bundle": 1}}
  ]
})";

// The README's main job: every family and method at sizes where `exact`
// proves optima, plus larger sizes held against `lp-bound`, and a few small
// instances with half of the tasks moving (docs/spec.md §4) next to their
// static versions (the first block's seeds 1-3). 590 jobs, about 30 s on 2 cores.
constexpr const char* kDefault = R"({
  "format": "teamtask-campaign/1",
  "name": "default",
  "instances": [
    {"family": ["uniform", "clustered", "tight-windows", "heterogeneous", "return"],
     "agents": 4, "tasks": 12, "max_bundle": 3, "seeds": [1, 2, 3, 4]},
    {"family": "uniform", "agents": 4, "tasks": 12, "max_bundle": 3, "seeds": [1, 2, 3, 4],
     "fuel_model": "path", "network": ["line", "ring"]},
    {"family": ["uniform", "clustered", "tight-windows", "heterogeneous", "return"],
     "agents": 8, "tasks": 40, "max_bundle": 4, "seeds": [1, 2]},
    {"family": "tethered", "agents": [6, 12, 40], "seeds": [1, 2]},
    {"family": ["uniform", "tight-windows", "heterogeneous"], "agents": 20, "tasks": 100,
     "max_bundle": 5, "seeds": [1, 2], "network": ["full", "tree"]},
    {"family": ["uniform", "tight-windows"], "agents": 4, "tasks": 12, "max_bundle": 3,
     "seeds": [1, 2], "score": ["revisit-triangular", "piecewise", "revisit-gaussian"]},
    {"family": ["uniform", "clustered"], "agents": 4, "tasks": 12, "max_bundle": 3,
     "seeds": [1, 2, 3], "moving": {"fraction": 0.5}}
  ],
  "methods": [
    {"method": "sga"},
    {"method": "sga", "options": {"timing": "earliest"},
     "when": {"scores": ["revisit-triangular", "piecewise", "revisit-gaussian"]}},
    {"method": "cbba"},
    {"method": "cbba", "options": {"bid-warping": true}},
    {"method": "cbba", "options": {"no-stale-release": true}},
    {"method": "cnp"},
    {"method": "cnp", "options": {"subcontract": true}},
    {"method": "exact", "options": {"time-limit": 300, "max-labels": 4000000, "max-nodes": 20000,
                                    "max-columns": 200000, "max-cg-rounds": 1000},
     "when": {"max_tasks": 40, "scores": ["exponential", "revisit-triangular", "piecewise"]}},
    {"method": "lp-bound", "options": {"time-limit": 600, "max-labels": 12000000, "max-nodes": 5000,
                                       "max-columns": 200000, "max-cg-rounds": 1000},
     "when": {"scores": ["exponential", "revisit-triangular", "piecewise"]}},
    {"method": "assignment", "when": {"max_bundle": 1}}
  ]
})";

// Heuristics as the team and the task list grow.
constexpr const char* kScaling = R"({
  "format": "teamtask-campaign/1",
  "name": "scaling",
  "instances": [
    {"family": "uniform", "agents": [10, 20, 40, 80], "tasks": [50, 200, 800], "max_bundle": 5,
     "seeds": [1, 2]}
  ],
  "methods": [
    {"method": "sga"},
    {"method": "cbba"},
    {"method": "cnp", "when": {"max_tasks": 200}},
    {"method": "lp-bound", "options": {"time-limit": 300, "max-labels": 2000000, "max-nodes": 2000,
                                       "max-columns": 100000, "max-cg-rounds": 200},
     "when": {"max_tasks": 200}}
  ]
})";

// General score functions (docs/timing.md). Optimal (eq. 2.2) vs earliest (docs/spec.md §3)
// insertion timing, optimal re-timing of the final paths, and exact optima
// where exact accepts the kind (piecewise-linear scores). A few minutes.
constexpr const char* kTiming = R"({
  "format": "teamtask-campaign/1",
  "name": "timing",
  "instances": [
    {"family": ["uniform", "tight-windows", "return"], "agents": 4, "tasks": 12, "max_bundle": 3,
     "seeds": [1, 2, 3], "score": ["linear", "revisit-triangular", "piecewise", "revisit-gaussian"]},
    {"family": ["uniform", "clustered", "heterogeneous"], "agents": 10, "tasks": 60, "max_bundle": 5,
     "seeds": [1, 2], "score": ["revisit-gaussian", "revisit-triangular", "mixed"]}
  ],
  "methods": [
    {"method": "sga"},
    {"method": "sga", "options": {"timing": "earliest"}},
    {"method": "sga", "options": {"retime": true}},
    {"method": "cbba"},
    {"method": "cbba", "options": {"retime": true}},
    {"method": "cnp"},
    {"method": "cnp", "options": {"timing": "earliest"}},
    {"method": "exact", "options": {"time-limit": 300, "max-labels": 4000000, "max-nodes": 20000,
                                    "max-columns": 200000, "max-cg-rounds": 1000},
     "when": {"max_tasks": 12, "scores": ["linear", "revisit-triangular", "piecewise"]}}
  ]
})";

// Every scenario family (docs/scenario.md "Families") flown by every planner
// of this build (no "planners": mission::planner_names()), each scenario's
// clairvoyant bound solved once with exact for at most 10 s and joined to
// every planner's row of missions.csv (docs/campaign.md "Missions"). 12
// scenarios; 4 s on 2 cores with the static planner alone.
constexpr const char* kMissions = R"({
  "format": "teamtask-campaign/1",
  "name": "missions",
  "missions": [
    {"family": ["search-rescue", "moving-track", "pop-up", "attrition", "partitioned"],
     "agents": 8, "tasks": 30, "seeds": [1, 2], "bound_time_limit": 30},
    {"family": "tethered", "agents": 7, "seeds": [1, 2], "bound_time_limit": 30}
  ]
})";

constexpr std::array<std::pair<const char*, const char*>, 5> kPresets{{
    {"smoke", kSmoke},
    {"default", kDefault},
    {"scaling", kScaling},
    {"timing", kTiming},
    {"missions", kMissions},
}};

}  // namespace

std::vector<std::string> preset_names() {
  std::vector<std::string> names;
  for (const auto& [name, text] : kPresets) names.emplace_back(name);
  return names;
}

std::string preset_text(const std::string& name) {
  for (const auto& [preset_name, text] : kPresets) {
    if (name == preset_name) return text;
  }
  std::string known;
  for (const auto& n : preset_names()) known += (known.empty() ? "" : ", ") + n;
  throw InputError("--preset: expected one of " + known + ", got '" + name + "'");
}

Config preset(const std::string& name) {
  return parse_config(preset_text(name), "preset '" + name + "'");
}

}  // namespace teamtask::cli::campaign
