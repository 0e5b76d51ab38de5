#pragma once
// The method registry (docs/methods.md): every solution method built into
// this library, each one registered unit (its folder's method.cpp) with its
// name, summary, typed options and what it accepts. The CLI (`solve`,
// `methods`, campaigns, the report's method order), the C++ API and the
// Python bindings all go through these entry points.

#include <atomic>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "model/problem.hpp"
#include "model/solution.hpp"

namespace teamtask::methods {

struct OptionInfo {
  std::string name;          ///< flag name without dashes: "time-limit", "bid-warping"
  std::string kind;          ///< "flag" | "integer" | "number" | "text" | "list" (repeatable text)
  std::string default_text;  ///< default as text ("60", "false", "nearest", "" for lists)
  std::string help;          ///< one line
  bool required = false;     ///< the method cannot run without it (external's command)
};

struct MethodInfo {
  std::string name;                 ///< --method value
  std::string summary;              ///< one line
  std::vector<OptionInfo> options;  ///< every option the method takes (common ones such as retime included)
  std::string accepts;              ///< one line: fuel models, score kinds, moving targets, networks
};

/// Every method built into this library, in the registry's (= report's) order.
std::vector<MethodInfo> list();
/// Is `name` a registered method?
bool has(const std::string& name);

struct SolveContext {
  std::string instance_file;                ///< names the file in refusal messages ("" : "instance")
  const std::atomic<bool>* stop = nullptr;  ///< set by the caller (e.g. Python Ctrl-C): the solve ends early
};

/// Solves `problem` with `method`; `options` are {"time-limit": "10", "bid-warping": "true", ...}
/// (a list option's items are separated by ',' or a space: "1,2@5"). Throws InputError (unknown method, an option
/// the method does not take, a bad value: the message names the method and the option),
/// UnsupportedError (the method refuses this instance: the message names the file and the
/// reason), teamtask::Interrupted (model/error.hpp) when `stop` was set.
Solution solve(const Problem& problem, const std::string& method,
               const std::map<std::string, std::string>& options, const SolveContext& context = {});

// ---- Beyond the fixed contract: what the CLI needs to check before it reads an instance.

/// "exact, lp-bound, ..." in registry order, for messages.
std::string names();

/// The first problem of `options` for `method`.
struct OptionProblem {
  std::string option;   ///< the offending option's name ("" when the method is unknown)
  std::string message;  ///< one sentence naming the method and the option
};
/// nullopt when `method` is registered and takes every option with a valid value.
std::optional<OptionProblem> option_problem(const std::string& method,
                                            const std::map<std::string, std::string>& options);
/// Throws InputError(option_problem(...)->message) when there is a problem.
void check_options(const std::string& method, const std::map<std::string, std::string>& options);

}  // namespace teamtask::methods
