#pragma once
// The exit status and message of an error that reaches main (README
// "Exit status"): 2 for bad input, usage or an instance a method refuses,
// 3 for an internal error (InternalError, e.g. a proved bound below a verified
// objective, and anything unexpected).

#include <exception>
#include <ostream>

namespace teamtask::cli {

inline constexpr int kExitBadInput = 2;
inline constexpr int kExitInternalError = 3;

/// Writes "teamtask: error: ..." or "teamtask: internal error: ..." to `err`
/// and returns the exit status for `e`.
int report_error(const std::exception& e, std::ostream& err);

}  // namespace teamtask::cli
