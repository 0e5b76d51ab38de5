#pragma once
// A small fixed pool for the per-agent phases of a round. Each index is
// processed by exactly one thread and the work of an index depends only on
// that index's data, so results never depend on the number of threads.

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace teamtask::cbba {

class ThreadPool {
 public:
  /// `threads` >= 1 workers in total, the calling thread included.
  explicit ThreadPool(int threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  /// Calls fn(0..n-1), each index once, and returns when all are done.
  /// Rethrows the first exception thrown by fn.
  void parallel_for(int n, const std::function<void(int)>& fn);

 private:
  void work();
  void worker_loop();

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_;
  std::condition_variable done_;
  const std::function<void(int)>* job_ = nullptr;  ///< current job, valid during parallel_for
  int count_ = 0;                                  ///< indices of the current job
  std::atomic<int> next_{0};                       ///< next index to hand out
  int busy_ = 0;                                   ///< workers still in the current job
  std::uint64_t generation_ = 0;                   ///< job counter the workers wait on
  bool stop_ = false;
  std::exception_ptr error_;
};

}  // namespace teamtask::cbba
