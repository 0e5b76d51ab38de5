#pragma once
// How finished jobs reach the process that writes results: directly in a
// single process, or over MPI to rank 0 (cli/campaign/transport_mpi.cpp).

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace teamtask::cli::campaign {

/// A finished job: its index in the job list and its solution JSON text.
using ResultSink = std::function<void(std::size_t job, const std::string& solution_json)>;

class Transport {
 public:
  /// Initialises MPI when the process was started by mpirun (and MPI support
  /// is built in); otherwise a single process of rank 0.
  Transport();
  ~Transport();
  Transport(const Transport&) = delete;
  Transport& operator=(const Transport&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }

  /// Rank 0: `sink` receives every result, its own and the other ranks'.
  /// Other ranks: send(...) forwards to rank 0.
  void send(std::size_t job, const std::string& solution_json);
  /// Rank 0: deliver the results that have arrived so far to `sink`.
  void poll(const ResultSink& sink);
  /// Every rank waits here until all have arrived, then holds rank 0's
  /// `values`; false on every rank when rank 0 says `abort` (it failed
  /// before the jobs started). Without MPI: !abort.
  bool broadcast(std::vector<std::size_t>& values, bool abort);
  /// Rank 0: deliver results until every other rank has said it is done.
  /// Other ranks: say done.
  void finish(const ResultSink& sink);

 private:
  int rank_ = 0;
  int size_ = 1;
  bool mpi_ = false;
  int done_ranks_ = 0;
};

}  // namespace teamtask::cli::campaign
