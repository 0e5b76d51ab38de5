// Every number of the generators, per profile and family. docs/instances.md
// tabulates them; keep the two in step.
#include "instances/family_params.hpp"

namespace teamtask::instances::detail {
namespace {

// ---------------------------------------------------------------- teamtask
// Metres and seconds: a 10 km x 10 km area, UAV-class speeds, a one-hour
// horizon. Tuned so that with L_t = 4 a greedy allocation fills most bundles
// but not all, most tasks are profitable for some agent, and the
// tight-windows and return families visibly bind (docs/instances.md).

constexpr double kArea = 10000.0;     // side of the square area (m)
constexpr double kHorizon = 3600.0;   // planning horizon (s)

const AgentKind kUav{.type = "uav", .velocity = {20.0, 50.0}, .fuel = {0.002, 0.006},
                     .z = {0.0, 0.0}};
const TaskKind kTarget{.type = "target", .value = {10.0, 100.0}, .duration = {10.0, 120.0},
                       .discount = {0.0005, 0.002}, .z = {0.0, 100.0}};

FamilyParams teamtask_base() {
  return FamilyParams{
      .task_area = {{0.0, kArea}, {0.0, kArea}},
      .agent_area = {{0.0, kArea}, {0.0, kArea}},
      .avail = {0.0, 300.0},
      .agent_kinds = {kUav},
      .task_kinds = {kTarget},
      .rule = KindRule::cyclic,
      .compatibility = std::nullopt,
      .windows = {.span = kHorizon, .fit_in_span = true, .per_duration = 0.0,
                  .width = {300.0, 1200.0}},
      .endurance = std::nullopt,
      .clusters = std::nullopt,
      .position_decimals = 1,
      .time_decimals = 1,
      .default_max_bundle = 4,
      .target_speed = {2.0, 10.0},  // agents fly 20-50 m/s
  };
}

FamilyParams teamtask_params(Family family) {
  FamilyParams p = teamtask_base();
  switch (family) {
    case Family::uniform:
      break;
    case Family::clustered:
      p.clusters = ClusterRule{.radius = 800.0};
      break;
    case Family::tight_windows:
      // A 20-minute horizon with 20-120 s windows: chaining tasks needs the
      // next window to open after the previous finish plus travel.
      p.windows = {.span = 1200.0, .fit_in_span = true, .per_duration = 0.0,
                   .width = {20.0, 120.0}};
      p.avail = {0.0, 120.0};
      break;
    case Family::heterogeneous:
      p.agent_kinds = {
          {.type = "quad", .velocity = {10.0, 20.0}, .fuel = {0.001, 0.003}, .z = {0.0, 0.0}},
          {.type = "fixedwing", .velocity = {30.0, 50.0}, .fuel = {0.004, 0.008},
           .z = {0.0, 0.0}},
          {.type = "car", .velocity = {8.0, 15.0}, .fuel = {0.0005, 0.0015}, .z = {0.0, 0.0}},
      };
      p.task_kinds = {
          {.type = "track", .value = {30.0, 100.0}, .duration = {30.0, 120.0},
           .discount = {0.001, 0.002}, .z = {0.0, 100.0}},
          {.type = "rescue", .value = {50.0, 100.0}, .duration = {60.0, 120.0},
           .discount = {0.0015, 0.003}, .z = {0.0, 0.0}},
          {.type = "survey", .value = {10.0, 60.0}, .duration = {60.0, 120.0},
           .discount = {0.0005, 0.001}, .z = {50.0, 150.0}},
      };
      p.target_speed = {1.0, 5.0};  // the slowest agents (cars) drive 8-15 m/s
      p.compatibility = std::map<std::string, std::vector<std::string>>{
          {"quad", {"track", "rescue"}},
          {"fixedwing", {"track", "survey"}},
          {"car", {"rescue"}},
      };
      break;
    case Family::return_deadline:
      // Wide windows, so that the endurance (not the windows) is what binds.
      p.windows = {.span = kHorizon, .fit_in_span = true, .per_duration = 0.0,
                   .width = {1800.0, 3600.0}};
      p.endurance = Range{600.0, 1200.0};
      break;
    case Family::tethered:
      // The seed's tethered-UAV self-assignment (Part IV, 2.7): N UAVs deploy
      // one to each of N locations in a 2 km x 2 km area; every pair is
      // profitable, so the optimum covers every location.
      p.task_area = {{0.0, 2000.0}, {0.0, 2000.0}};
      p.agent_area = p.task_area;
      p.avail = {0.0, 0.0};
      p.agent_kinds = {{.type = "uav", .velocity = {10.0, 20.0}, .fuel = {0.002, 0.005},
                        .z = {0.0, 0.0}}};
      p.task_kinds = {{.type = "location", .value = {50.0, 100.0}, .duration = {0.0, 0.0},
                       .discount = {0.0005, 0.002}, .z = {50.0, 100.0}}};
      p.windows = {.span = kHorizon, .fit_in_span = true, .per_duration = 0.0,
                   .width = {kHorizon, kHorizon}};
      p.default_max_bundle = 1;
      p.target_speed = {1.0, 5.0};  // the UAVs fly 10-20 m/s
      break;
  }
  return p;
}

// --------------------------------------------------------------------- mit
// The defaults of the MIT Aerospace Controls Laboratory CBBA MATLAB code
// (MainTestScript.m / CBBA_Init.m), as found in public copies of it:
//   Dymsia/CNP_CBBA- Codes/New_Cbba_USARSim/New_Cbba/CBBA_Init.m (agent types
//     QUAD, CAR; task types TRACK, RESCUE; CM(QUAD,TRACK) = CM(CAR,RESCUE) = 1)
//     and MainTestScript.m (field layout, nom_vel 2 and fuel 1 for both agent
//     types, value 100, lambda 0.1, first half of the agents quads and of the
//     tasks tracks, end = start + 1 * duration; that copy changed the world
//     and durations for USARSim);
//   a CreateModel.m derived from the MIT script (WORLD.XMIN -2.0, XMAX 2.5,
//     YMIN -1.5, YMAX 5.5, ZMIN 0, ZMAX 2; track duration 5, rescue 15; start
//     = rand * 100).
// MAX_DEPTH: the copy found sets 3 ("remember to set it for each scenario");
// we use 10, the value we recall from the original MIT release (unverified).

const AgentKind kQuad{.type = "quad", .velocity = {2.0, 2.0}, .fuel = {1.0, 1.0},
                      .z = {0.0, 0.0}};
const AgentKind kCar{.type = "car", .velocity = {2.0, 2.0}, .fuel = {1.0, 1.0}, .z = {0.0, 0.0}};
const TaskKind kTrack{.type = "track", .value = {100.0, 100.0}, .duration = {5.0, 5.0},
                      .discount = {0.1, 0.1}, .z = {0.0, 2.0}};
const TaskKind kRescue{.type = "rescue", .value = {100.0, 100.0}, .duration = {15.0, 15.0},
                       .discount = {0.1, 0.1}, .z = {0.0, 2.0}};

FamilyParams mit_base() {
  return FamilyParams{
      .task_area = {{-2.0, 2.5}, {-1.5, 5.5}},
      .agent_area = {{-2.0, 2.5}, {-1.5, 5.5}},
      .avail = {0.0, 0.0},
      .agent_kinds = {kQuad, kCar},
      .task_kinds = {kTrack, kRescue},
      .rule = KindRule::halves,
      .compatibility = std::map<std::string, std::vector<std::string>>{
          {"quad", {"track"}},
          {"car", {"rescue"}},
      },
      .windows = {.span = 100.0, .fit_in_span = false, .per_duration = 1.0, .width = {0.0, 0.0}},
      .endurance = std::nullopt,
      .clusters = std::nullopt,
      .position_decimals = 2,
      .time_decimals = 2,
      .default_max_bundle = 10,
      .target_speed = {0.2, 1.0},  // every agent moves at 2 m/s
  };
}

FamilyParams mit_params(Family family) {
  FamilyParams p = mit_base();
  switch (family) {
    case Family::uniform:
    case Family::heterogeneous:  // the MIT scenario is already two-type
      break;
    case Family::clustered:
      p.clusters = ClusterRule{.radius = 0.5};
      break;
    case Family::tight_windows:
      p.windows.per_duration = 0.5;
      break;
    case Family::return_deadline:
      p.endurance = Range{60.0, 120.0};
      break;
    case Family::tethered:
      p.windows = {.span = 100.0, .fit_in_span = true, .per_duration = 0.0,
                   .width = {100.0, 100.0}};
      p.default_max_bundle = 1;
      break;
  }
  return p;
}

}  // namespace

FamilyParams family_params(Family family, Profile profile) {
  return profile == Profile::mit ? mit_params(family) : teamtask_params(family);
}

}  // namespace teamtask::instances::detail
