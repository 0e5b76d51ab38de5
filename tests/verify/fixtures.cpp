#include "tests/verify/fixtures.hpp"

#include <stdexcept>
#include <string>
#include <utility>

#include "verify/check.hpp"

namespace teamtask::verify::testing {

Problem tiny_problem(const std::function<void(Problem::Data&)>& edit) {
  Problem::Data data{
      .name = "tiny",
      .max_bundle = 2,
      .fuel_model = FuelModel::constant,
      .agents = {Agent{.id = 0, .type = "quad", .avail = 0.0, .start = {0.0, 0.0, 0.0},
                       .velocity = 10.0, .fuel = 0.01, .return_by = {},
                       .return_to = {}},
                 Agent{.id = 1, .type = "car", .avail = 0.0, .start = {0.0, 100.0, 0.0},
                       .velocity = 10.0, .fuel = 0.0, .return_by = {}, .return_to = {}}},
      .tasks = {Task{.id = 10, .type = "track", .value = 100.0, .start = 5.0, .end = 100.0,
                     .duration = 5.0, .pos = {100.0, 0.0, 0.0}, .discount = 0.02, .vel = {}},
                Task{.id = 11, .type = "track", .value = 50.0, .start = 40.0, .end = 200.0,
                     .duration = 0.0, .pos = {200.0, 0.0, 0.0}, .discount = 0.01, .vel = {}},
                Task{.id = 12, .type = "rescue", .value = 30.0, .start = 0.0, .end = 100.0,
                     .duration = 0.0, .pos = {0.0, 200.0, 0.0}, .discount = 0.0, .vel = {}}},
      .compatibility = std::map<std::string, std::vector<std::string>>{
          {"quad", {"track", "rescue"}}, {"car", {"rescue"}}},
      .network = {},
      .distance = {},
      .extensions = {},
  };
  if (edit) edit(data);
  return Problem(std::move(data));
}

void path_fuel(Problem::Data& d) { d.fuel_model = FuelModel::path; }
void constant_fuel(Problem::Data& d) { d.fuel_model = FuelModel::constant; }

SolutionRecord valid_solution() {
  return SolutionRecord{
      .instance = "tiny",
      .method = "hand",
      .objective = kConstantObjective,
      .agents = {AgentRecord{.id = 0, .path = {10, 11}, .times = {10.0, 45.0}},
                 AgentRecord{.id = 1, .path = {12}, .times = {10.0}}},
      .status = Status::feasible,
      .bound = std::nullopt,
      .stats = {},
      .options = {},
  };
}

SolutionRecord with_consistent_objective(const Problem& problem, SolutionRecord record) {
  record.objective = recompute_objective(problem, record);
  return record;
}

std::string kind_of(const CheckReport& report) {
  return report.violation ? to_string(report.violation->kind) : "ok";
}

AgentRecord& agent(SolutionRecord& s, int id) {
  for (AgentRecord& a : s.agents) {
    if (a.id == id) return a;
  }
  throw std::logic_error("no agent " + std::to_string(id) + " in the fixture");
}

}  // namespace teamtask::verify::testing
