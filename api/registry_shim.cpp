// TEMPORARY: the registry's entry points (solvers/registry.hpp) over today's
// cli::find_method / cli::parse_method_options, so that the library API and
// the Python module can be built before the method registry is merged. The
// registry (target teamtask_methods, TEAMTASK_METHODS_TARGET in the top-level
// CMakeLists.txt) replaces this file and solvers/registry.hpp.

#include <CLI/CLI.hpp>

#include <sstream>

#include "cli/arguments.hpp"
#include "cli/method_flags.hpp"
#include "cli/methods.hpp"
#include "model/error.hpp"
#include "solvers/registry.hpp"

namespace teamtask::methods {
namespace {

/// Every option of today's shared flag list (each method reads those it uses).
std::vector<OptionInfo> shared_options() {
  cli::MethodOptions unused;
  CLI::App parser{"method options"};
  cli::add_method_flags(parser, unused);
  std::vector<OptionInfo> out;
  for (const CLI::Option* opt : parser.get_options()) {
    if (opt->get_name() == "--help") continue;
    OptionInfo info;
    info.name = opt->get_name().substr(2);
    const std::string type = opt->get_type_name();
    if (opt->get_expected_min() == 0) {
      info.kind = "flag";
      info.default_text = "false";
    } else if (opt->get_multi_option_policy() == CLI::MultiOptionPolicy::TakeAll) {
      info.kind = "list";
    } else {
      info.kind = type.find("INT") != std::string::npos     ? "integer"
                  : type.find("FLOAT") != std::string::npos ? "number"
                                                            : "text";
      info.default_text = opt->get_default_str();
    }
    info.help = opt->get_description();
    out.push_back(std::move(info));
  }
  return out;
}

}  // namespace

std::vector<MethodInfo> list() {
  std::vector<MethodInfo> out;
  for (const cli::MethodInfo& m : cli::methods()) {
    out.push_back({.name = m.name, .summary = m.summary, .options = shared_options(), .accepts = ""});
  }
  return out;
}

bool has(const std::string& name) { return cli::find_method(name) != nullptr; }

Solution solve(const Problem& problem, const std::string& method,
               const std::map<std::string, std::string>& options, const SolveContext& context) {
  const cli::MethodInfo* info = cli::find_method(method);
  if (info == nullptr) {
    throw InputError("--method: expected one of " + cli::method_names() + ", got '" + method + "'");
  }
  // A "list" option holds its values separated by commas.
  std::map<std::string, std::string> single = options;
  std::vector<std::string> fails;
  if (const auto it = single.find("fail"); it != single.end()) {
    std::stringstream in(it->second);
    for (std::string item; std::getline(in, item, ',');) fails.push_back(item);
    single.erase(it);
  }
  cli::MethodOptions parsed = cli::parse_method_options(single, "method '" + method + "'");
  parsed.fail = fails;
  const auto stopped = [&] { return context.stop != nullptr && context.stop->load(); };
  if (stopped()) throw Interrupted("method '" + method + "': interrupted before it started");
  Solution solution;
  try {
    solution = info->run(problem, parsed);
  } catch (const UnsupportedError& e) {
    const std::string file = context.instance_file.empty() ? "instance" : context.instance_file;
    throw UnsupportedError(cli::refusal(file, e).what());
  }
  if (stopped()) throw Interrupted("method '" + method + "': interrupted");
  solution.options["threads"] = std::to_string(parsed.threads);  // as `teamtask solve` records it
  return solution;
}

}  // namespace teamtask::methods
