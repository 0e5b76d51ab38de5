#pragma once
// The exit status and message of an error that reaches main (README
// "Exit status"): 1 for a method that ran but failed (MethodFailed), 2 for bad input, usage or an instance a method refuses,
// 3 for an internal error (InternalError, e.g. a proved bound below a verified
// objective, and anything unexpected).

#include <exception>
#include <ostream>

namespace teamtask::cli {

/// A method ran but gave no usable solution (MethodFailed: an external
/// program that crashed, timed out or wrote an invalid file; docs/external.md).
inline constexpr int kExitMethodFailed = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitInternalError = 3;

/// Writes "teamtask: error: ..." or "teamtask: internal error: ..." to `err`
/// and returns the exit status for `e`.
int report_error(const std::exception& e, std::ostream& err);

}  // namespace teamtask::cli
