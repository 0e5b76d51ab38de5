#pragma once
// JSON at the edge (docs/spec.md §1 and §5): reading and writing instance and solution
// files. Core headers stay JSON-free; only io/ includes nlohmann_json.
//
// Every read error is an InputError whose message has the form
//   "<file>: <json.path>: expected <what>[, got <what>]"
// e.g. "inst.json: tasks[2].end: expected a number, got string". A syntax
// error names the byte offset instead of a path.

#include <cstddef>
#include <string>

#include "model/problem.hpp"
#include "model/solution.hpp"

namespace teamtask::io {

/// Parses and validates an instance document. `origin` names the source in
/// messages (usually the file name). Throws InputError.
Problem parse_problem(const std::string& text, const std::string& origin);
/// Reads an instance file. Throws InputError (also for an unreadable file).
Problem read_problem(const std::string& file);

/// The instance as `teamtask-instance/1` JSON text (pretty-printed, keys in a
/// fixed order, so equal problems give byte-identical text; parsing it gives
/// back the same data, every double bit for bit). Throws InputError when an
/// extension key does not start with "x-" or its text is not valid JSON.
std::string problem_to_json(const Problem& problem);

/// Parses a `teamtask-solution/1` document (structure and types only; the
/// contents are the checker's business). Throws InputError.
SolutionRecord parse_solution(const std::string& text, const std::string& origin);
SolutionRecord read_solution(const std::string& file);

/// The solution as `teamtask-solution/1` JSON text (agents in the record's
/// order; absent counters written as null).
std::string solution_to_json(const SolutionRecord& solution);

/// Writes `content` to `file` atomically: to a temporary file in the same
/// directory, flushed, then renamed over `file`. On failure nothing is left
/// behind and InputError is thrown.
void write_file_atomic(const std::string& file, const std::string& content);

/// Default largest input file teamtask reads, in bytes (256 MiB; the
/// largest generated instances are a few MB). The environment variable
/// TEAMTASK_MAX_INPUT_BYTES overrides it (docs/formats.md, "Limits").
inline constexpr std::size_t kDefaultMaxInputBytes = std::size_t{256} << 20;

/// The input limit in force: TEAMTASK_MAX_INPUT_BYTES if set, else the
/// default. Throws InputError when the variable is not a byte count >= 1.
std::size_t max_input_bytes();

/// Whole content of a file, of at most max_input_bytes() bytes (a larger
/// regular file is refused before reading; a pipe or device as soon as it
/// passes the limit). Throws InputError when it cannot be read.
std::string read_file(const std::string& file);

}  // namespace teamtask::io
