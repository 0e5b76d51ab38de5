#pragma once
// Runs long C++ work (a solve, a campaign) with the GIL released, so other
// Python threads go on, while the calling thread keeps answering Ctrl-C
// (docs/python.md, "Ctrl-C and threads"): the work runs on a worker thread;
// every 50 ms the caller takes the GIL and runs PyErr_CheckSignals. When a
// signal handler raises (KeyboardInterrupt), `stop` is set, the worker is
// waited for (it ends early when the work honours `stop`) and the Python
// exception is raised again. Exceptions of the work propagate unchanged.

#include <pybind11/pybind11.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>

namespace teamtask::python {

template <typename Work>
auto run_interruptible(Work work) -> decltype(work(std::declval<const std::atomic<bool>&>())) {
  using Result = decltype(work(std::declval<const std::atomic<bool>&>()));
  namespace py = pybind11;
  std::atomic<bool> stop{false};
  std::optional<Result> result;
  std::exception_ptr failure;
  std::optional<py::error_already_set> interrupt;
  {
    py::gil_scoped_release release;
    std::mutex mutex;
    std::condition_variable finished;
    bool done = false;
    std::thread worker([&] {
      try {
        result.emplace(work(stop));
      } catch (...) {
        failure = std::current_exception();
      }
      const std::lock_guard<std::mutex> lock(mutex);
      done = true;
      finished.notify_one();
    });
    std::unique_lock<std::mutex> lock(mutex);
    while (!done) {
      if (finished.wait_for(lock, std::chrono::milliseconds(50), [&] { return done; })) break;
      if (interrupt) continue;  // already asked to stop: wait for the worker
      lock.unlock();
      {
        py::gil_scoped_acquire acquire;
        if (PyErr_CheckSignals() != 0) {
          interrupt.emplace();  // fetches the pending exception (KeyboardInterrupt)
          stop = true;
        }
      }
      lock.lock();
    }
    lock.unlock();
    worker.join();
  }
  if (interrupt) throw std::move(*interrupt);
  if (failure) std::rethrow_exception(failure);
  return std::move(*result);
}

}  // namespace teamtask::python
