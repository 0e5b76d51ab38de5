// `teamtask methods [METHOD] [--options]`: the solution methods of the
// registry (solvers/registry.hpp), with their options and what they accept.

#include <iomanip>
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "model/error.hpp"
#include "solvers/registry.hpp"

namespace teamtask::cli {
namespace {

struct MethodsArgs {
  std::string method;
  bool options = false;
};

void print_options(const methods::MethodInfo& m) {
  std::cout << "  accepts: " << m.accepts << "\n";
  if (m.options.empty()) std::cout << "  (no options)\n";
  for (const methods::OptionInfo& o : m.options) {
    std::cout << "  --" << std::left << std::setw(20) << o.name << " " << std::setw(8) << o.kind
              << " " << std::setw(16)
              << (o.required ? std::string("required")
                             : "default " + (o.default_text.empty() ? std::string("-") : o.default_text))
              << " " << o.help << "\n";
  }
}

void run_methods(const MethodsArgs& args) {
  if (!args.method.empty() && !methods::has(args.method)) {
    throw InputError("methods: expected one of " + methods::names() + ", got '" + args.method + "'");
  }
  for (const methods::MethodInfo& m : methods::list()) {
    if (!args.method.empty() && m.name != args.method) continue;
    std::cout << std::left << std::setw(12) << m.name << " " << m.summary << "\n";
    if (args.options || !args.method.empty()) print_options(m);
  }
}

}  // namespace

void add_methods(CLI::App& app) {
  auto args = std::make_shared<MethodsArgs>();
  CLI::App* cmd = app.add_subcommand(
      "methods", "List the solution methods (one per line; with --options or a METHOD, their options)");
  cmd->add_option("method", args->method, "Only this method, with its options");
  cmd->add_flag("--options", args->options, "Each method's options (name, kind, default, help) and what it accepts");
  cmd->callback([args] { run_methods(*args); });
}

}  // namespace teamtask::cli
