// `teamtask verify INSTANCE SOLUTION`: exit 0 when the solution is feasible
// and its objective is right, 1 naming the first violation otherwise.

#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "io/json_io.hpp"
#include "verify/check.hpp"

namespace teamtask::cli {
namespace {

struct VerifyArgs {
  std::string instance;
  std::string solution;
};

void run_verify(const VerifyArgs& args) {
  const Problem problem = io::read_problem(args.instance);
  const SolutionRecord record = io::read_solution(args.solution);
  const verify::CheckReport report = verify::check(problem, record);
  if (!report.ok()) {
    std::cout << "FAIL " << args.solution << ": " << verify::to_string(report.violation->kind)
              << ": " << report.violation->message << "\n";
    throw VerificationFailed{};
  }
  std::cout << "OK " << args.solution << ": feasible, objective " << report.objective << "\n";
}

}  // namespace

void add_verify(CLI::App& app) {
  auto args = std::make_shared<VerifyArgs>();
  CLI::App* cmd = app.add_subcommand(
      "verify", "Independently re-check a solution's feasibility and objective (exit 0/1/2)");
  cmd->add_option("instance", args->instance, "Instance file")->required();
  cmd->add_option("solution", args->solution, "Solution file")->required();
  cmd->callback([args] { run_verify(*args); });
}

}  // namespace teamtask::cli
