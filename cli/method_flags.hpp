#pragma once
// The command-line flags of MethodOptions, shared by `solve` and the
// campaign's per-method "options" (which are parsed as these same flags, so
// every solve option works in a campaign config too).

#include <CLI/CLI.hpp>
#include <map>
#include <string>

#include "cli/methods.hpp"

namespace teamtask::cli {

/// Registers every MethodOptions flag on `cmd`, bound to `options`.
void add_method_flags(CLI::App& cmd, MethodOptions& options);

/// MethodOptions from {"time-limit": "20", "bid-warping": "true", ...}: each
/// key is a flag name without dashes. Throws InputError naming `context` on
/// an unknown flag or a bad value.
MethodOptions parse_method_options(const std::map<std::string, std::string>& flags,
                                   const std::string& context);

}  // namespace teamtask::cli
