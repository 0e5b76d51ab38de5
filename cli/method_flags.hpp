#pragma once
// The method options of `teamtask solve` as command-line flags, from the
// registry (solvers/registry.hpp): every option of every registered method,
// annotated with the methods that take it. Values are kept as text; the
// registry validates them for the chosen method.

#include <CLI/CLI.hpp>
#include <map>
#include <string>
#include <vector>

namespace teamtask::cli {

/// What the flags captured.
struct MethodFlags {
  std::map<std::string, std::string> text;           ///< integer, number, text and list options
  std::map<std::string, bool> flags;                 ///< flag options
  std::map<std::string, const CLI::Option*> options;  ///< every registered flag, by option name
};

/// Registers every registered method's options on `cmd`, bound to `flags`
/// (which must outlive the parse).
void add_method_flags(CLI::App& cmd, MethodFlags& flags);

/// The options given on the command line, as methods::solve() takes them
/// (list items joined with methods::kListSeparator).
std::map<std::string, std::string> given_options(const MethodFlags& flags);

/// The registry's method names in order: the display order of the report
/// and of the campaign's summary table.
std::vector<std::string> method_order();

}  // namespace teamtask::cli
