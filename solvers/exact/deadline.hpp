#pragma once
// A wall-clock deadline shared by the phases of the exact solver.

#include <atomic>
#include <chrono>

namespace teamtask::exact {

class Deadline {
 public:
  using Clock = std::chrono::steady_clock;
  /// Expires `seconds` after construction, or as soon as `*stop` is set
  /// (the caller's stop flag, exact::Options::stop; null: never).
  explicit Deadline(double seconds, const std::atomic<bool>* stop = nullptr)
      : start_(Clock::now()),
        end_(start_ + std::chrono::duration_cast<Clock::duration>(
                          std::chrono::duration<double>(seconds))),
        stop_(stop) {}
  bool expired() const { return stopped() || Clock::now() >= end_; }
  /// Has the caller set the stop flag?
  bool stopped() const { return stop_ != nullptr && stop_->load(std::memory_order_relaxed); }
  /// Seconds left (>= 0; 0 once stopped).
  double remaining() const {
    if (stopped()) return 0.0;
    const double left = std::chrono::duration<double>(end_ - Clock::now()).count();
    return left > 0.0 ? left : 0.0;
  }
  /// Seconds since construction.
  double elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  /// A deadline that expires no later than this one, `fraction` of the remaining time from now.
  Deadline share(double fraction) const { return Deadline(remaining() * fraction, end_, stop_); }

 private:
  Deadline(double seconds, Clock::time_point cap, const std::atomic<bool>* stop)
      : Deadline(seconds, stop) {
    if (cap < end_) end_ = cap;
  }
  Clock::time_point start_;
  Clock::time_point end_;
  const std::atomic<bool>* stop_ = nullptr;
};

}  // namespace teamtask::exact
