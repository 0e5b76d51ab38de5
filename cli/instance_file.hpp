#pragma once
// Reading an instance file for a subcommand: io::read_problem, then the
// model's advice printed on stderr (docs/formats.md "compatibility").

#include <string>

#include "model/problem.hpp"

namespace teamtask::cli {

/// The instance in `file` (throws InputError as io::read_problem does); each
/// warning of compatibility_warnings is printed on stderr as
/// "<file>: warning: <JSON path>: <text>".
Problem read_instance(const std::string& file);

}  // namespace teamtask::cli
