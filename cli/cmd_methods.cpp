// `teamtask methods`: the solution methods built into this executable.

#include <iomanip>
#include <iostream>

#include "cli/commands.hpp"
#include "cli/methods.hpp"

namespace teamtask::cli {

void add_methods(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("methods", "List the solution methods (one per line)");
  cmd->callback([] {
    for (const MethodInfo& m : methods()) {
      std::cout << std::left << std::setw(12) << m.name << " " << m.summary << "\n";
    }
  });
}

}  // namespace teamtask::cli
