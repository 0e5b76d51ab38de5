// `teamtask solve INSTANCE --method M [--out FILE] ...`

#include <cmath>
#include <iostream>
#include <sstream>
#include <memory>

#include "cli/arguments.hpp"
#include "cli/commands.hpp"
#include "cli/instance_file.hpp"
#include "cli/method_flags.hpp"
#include "cli/methods.hpp"
#include "io/json_io.hpp"
#include "model/error.hpp"

namespace teamtask::cli {
namespace {

struct SolveArgs {
  std::string instance;
  std::string method;
  std::string out;
  MethodOptions options;
};

void run_solve(const SolveArgs& args) {
  const MethodInfo* method = find_method(args.method);
  if (method == nullptr) {
    throw InputError("--method: expected one of " + method_names() + ", got '" + args.method +
                     "'");
  }
  if (const auto problems = args.options.validate(); !problems.empty()) {
    throw InputError(problems.front());
  }
  const Problem problem = read_instance(args.instance);
  Solution solution;
  try {
    solution = method->run(problem, args.options);
  } catch (const UnsupportedError& e) {
    throw refusal(args.instance, e);
  }
  if (!std::isfinite(solution.objective)) {
    // JSON has no infinities: never write a null objective.
    std::ostringstream value;
    value << solution.objective;
    throw InputError(args.instance + ": the objective of method " + solution.method + " is " +
                     value.str() + ", not a finite number (a sum of the instance's values " +
                     "overflows a double); nothing written");
  }
  solution.options["threads"] = std::to_string(args.options.threads);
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
  cmd->add_option("--method,-m", args->method, "Method: " + method_names())->required();
  cmd->add_option("--out,-o", args->out,
                  "Solution file to write (teamtask-solution/1); default: print to stdout");
  add_method_flags(*cmd, args->options);
  cmd->callback([args] { run_solve(*args); });
}

}  // namespace teamtask::cli
