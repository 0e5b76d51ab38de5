#pragma once
// A wall-clock deadline shared by the phases of the exact solver.

#include <chrono>

namespace teamtask::exact {

class Deadline {
 public:
  using Clock = std::chrono::steady_clock;
  /// Expires `seconds` after construction.
  explicit Deadline(double seconds)
      : start_(Clock::now()),
        end_(start_ + std::chrono::duration_cast<Clock::duration>(
                          std::chrono::duration<double>(seconds))) {}
  bool expired() const { return Clock::now() >= end_; }
  /// Seconds left (>= 0).
  double remaining() const {
    const double left = std::chrono::duration<double>(end_ - Clock::now()).count();
    return left > 0.0 ? left : 0.0;
  }
  /// Seconds since construction.
  double elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  /// A deadline that expires no later than this one, `fraction` of the remaining time from now.
  Deadline share(double fraction) const { return Deadline(remaining() * fraction, end_); }

 private:
  Deadline(double seconds, Clock::time_point cap) : Deadline(seconds) {
    if (cap < end_) end_ = cap;
  }
  Clock::time_point start_;
  Clock::time_point end_;
};

}  // namespace teamtask::exact
