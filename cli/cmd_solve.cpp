// `teamtask solve INSTANCE --method M [--out FILE] ...`

#include <cmath>
#include <iostream>
#include <sstream>
#include <memory>
#include <optional>

#include "cli/arguments.hpp"
#include "cli/commands.hpp"
#include "cli/instance_file.hpp"
#include "cli/method_flags.hpp"
#include "io/json_io.hpp"
#include "model/error.hpp"
#include "solvers/registry.hpp"

namespace teamtask::cli {
namespace {

struct SolveArgs {
  std::string instance;
  std::string method;
  std::string out;
  MethodFlags flags;
};

void run_solve(const SolveArgs& args) {
  const std::map<std::string, std::string> options = given_options(args.flags);
  // Before the instance is read: an unknown method, an option the method
  // does not take or a bad value is a usage error (docs/methods.md).
  methods::check_options(args.method, options);
  const Problem problem = read_instance(args.instance);
  Solution solution;
  try {
    solution = methods::solve(problem, args.method, options, {.instance_file = args.instance});
  } catch (const UnsupportedError& e) {
    throw InputError(e.what());  // "<file>: <JSON path>: <reason>" (docs/formats.md, exit 2)
  }
  if (!std::isfinite(solution.objective)) {
    // JSON has no infinities: never write a null objective.
    std::ostringstream value;
    value << solution.objective;
    throw InputError(args.instance + ": the objective of method " + solution.method + " is " +
                     value.str() + ", not a finite number (a sum of the instance's values " +
                     "overflows a double); nothing written");
  }
  const std::string json = io::solution_to_json(to_record(problem, solution));
  if (args.out.empty()) {
    std::cout << json;
    return;
  }
  io::write_file_atomic(args.out, json);
  std::cout << problem.name() << "  method=" << solution.method
            << "  status=" << to_string(solution.status) << "  objective=" << solution.objective
            << "  runtime_s=" << solution.stats.runtime_s << "  -> " << args.out << "\n";
}

}  // namespace

void add_solve(CLI::App& app) {
  auto args = std::make_shared<SolveArgs>();
  CLI::App* cmd = app.add_subcommand("solve", "Solve an instance with one method");
  cmd->add_option("instance", args->instance, "Instance file (teamtask-instance/1 JSON)")
      ->required();
  cmd->add_option("--method,-m", args->method,
                  "Method: " + methods::names() + " (`teamtask methods --options` lists each one's options)")
      ->required();
  cmd->add_option("--out,-o", args->out,
                  "Solution file to write (teamtask-solution/1); default: print to stdout");
  add_method_flags(*cmd, args->flags);
  cmd->callback([args] { run_solve(*args); });
}

}  // namespace teamtask::cli
