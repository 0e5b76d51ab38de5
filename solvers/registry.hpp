#pragma once
// TEMPORARY COPY of the method registry's public entry points, for the
// library API until the registry (target teamtask_methods) is merged; it is
// implemented by api/registry_shim.cpp over cli::find_method. The registry's
// own solvers/registry.hpp replaces this file.

#include <atomic>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "model/problem.hpp"
#include "model/solution.hpp"

namespace teamtask {
/// A solve ended early because its caller asked it to (SolveContext::stop).
/// (The registry declares it in model/error.hpp.)
class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(const std::string& what) : std::runtime_error(what) {}
};
}  // namespace teamtask

namespace teamtask::methods {
struct OptionInfo {
  std::string name;          // flag name without dashes: "time-limit", "bid-warping"
  std::string kind;          // "flag" | "integer" | "number" | "text" | "list" (repeatable text)
  std::string default_text;  // default as text ("60", "false", "nearest", "" for lists)
  std::string help;          // one line
};
struct MethodInfo {
  std::string name;                  // --method value
  std::string summary;               // one line
  std::vector<OptionInfo> options;   // every option the method takes (common ones such as retime included)
  std::string accepts;               // one line: fuel models, score kinds, moving targets, networks
};
/// Every method built into this library, in the registry's (= report's) order.
std::vector<MethodInfo> list();
/// Is `name` a registered method?
bool has(const std::string& name);
struct SolveContext {
  std::string instance_file;                  // names the file in refusal messages ("" : "instance")
  const std::atomic<bool>* stop = nullptr;    // set by the caller (e.g. Python Ctrl-C): the solve ends early
};
/// Solves `problem` with `method`; `options` are {"time-limit": "10", "bid-warping": "true", ...}.
/// Throws InputError (unknown method, an option the method does not take, a bad value: the message
/// names the method and the option), UnsupportedError (the method refuses this instance: names
/// the file and the reason), teamtask::Interrupted (model/error.hpp) when `stop` was set.
Solution solve(const Problem& problem, const std::string& method,
               const std::map<std::string, std::string>& options, const SolveContext& context = {});
}  // namespace teamtask::methods
