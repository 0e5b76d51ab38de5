#pragma once
// CBBA, the Consensus-Based Bundle Algorithm (seed ch. 2, sections 2.3-2.6;
// Choi, Brunet & How 2009) with the reproducibility rules of docs/spec.md §3.
// docs/cbba.md describes the algorithm as implemented.

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "model/problem.hpp"
#include "model/solution.hpp"

namespace teamtask::cbba {

/// How a receiver walks a message in the consensus phase. Both give the same
/// result (tests check it); `exhaustive` is the literal reading of seed 2.5.
enum class ConsensusScan {
  sparse,      ///< only tasks whose decision row can change anything (docs/cbba.md)
  exhaustive,  ///< every task of every message
};

struct Options {
  int threads = 1;           ///< worker threads of the build and consensus phases; results never depend on it
  long long max_rounds = 0;  ///< round limit; 0 = default_max_rounds(problem)
  bool bid_warping = false;  ///< bid min(c_ij, previous bid in the bundle) (docs/spec.md §3)
  ConsensusScan scan = ConsensusScan::sparse;  ///< consensus implementation (same result)
  /// Also release bundle choices that a changed belief made stale
  /// (release_stale, docs/cbba.md). Needed for the docs/spec.md §3 fact CBBA == SGA;
  /// false runs the seed's release rule alone.
  bool release_stale = true;
  /// Fill Solution::insertions with every insertion any agent made (verify --timing).
  bool record_insertions = false;
  /// Called after every round with (round, agents whose state changed); for
  /// progress output on long runs. Never influences the result.
  std::function<void(long long round, int changed)> on_round;
  /// Called after the building phase of every round with the size in bytes
  /// (message_bytes) of each agent's message, indexed by agent; that message
  /// goes to each of its neighbours. Never influences the result.
  std::function<void(long long round, const std::vector<long long>& bytes)> on_publish;
  /// When set (by another thread), the run ends before its next round and
  /// throws teamtask::Interrupted (methods::SolveContext::stop).
  const std::atomic<bool>* stop = nullptr;
  /// Storage chosen by size (docs/cbba.md "Storage chosen by size"):
  /// messages copy the sender's rows up to this many agent-task pairs
  /// (N_a x N_t; above it receivers stage their writes), and the lazy cache
  /// keeps one slot per task up to dense_slot_tasks tasks (a hash table
  /// above). Results never depend on them; the tests force the large-instance
  /// kinds on small instances.
  long long copied_rows_pairs = 1'000'000;
  int dense_slot_tasks = 4096;
  /// Every problem with the options, one sentence each (empty: valid).
  std::vector<std::string> validate() const;
};

/// The default round limit: max(1000, 4 * min(N_t, L_t * N_a) * D + 10), D the
/// network diameter (Theorem 1 of Choi et al. bounds `constant`-model runs by
/// min(N_t, L_t * N_a) * D rounds).
long long default_max_rounds(const Problem& problem);

/// Runs CBBA in synchronous rounds (docs/spec.md §3) until the first round in which no
/// agent's bundle, z or y changes (status `converged`) or the round limit
/// (status `not_converged`; the plans are then the agents' current paths and
/// may conflict). Stats: rounds (last round that changed something),
/// messages (one per directed neighbour pair per executed round), bytes
/// (message_bytes of each message), runtime_s.
/// Throws UnsupportedError for a disconnected network or moving targets, and
/// std::invalid_argument when options.validate() is not empty.
Solution solve(const Problem& problem, const Options& options = {});

/// Size model of one consensus message as sent (docs/cbba.md, "Statistics
/// and the message size model"): only the `entries` (z, y) rows that differ
/// from the sender's previous message, each as task, z, y (4 + 4 + 8 bytes),
/// after a 16-byte header (sender, round, flags) and a 4-byte entry count,
/// then s in full (N_a * 8). The receiver rebuilds the full table from it
/// (rounds are lossless).
long long message_bytes(const Problem& problem, long long entries);

/// The full-table message of the seed: a 16-byte header + N_t * (4 + 8) for
/// z and y + N_a * 8 for s (reported as the statistic full_table_bytes).
long long full_message_bytes(const Problem& problem);

}  // namespace teamtask::cbba
