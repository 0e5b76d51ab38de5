#pragma once
// Test oracle for small Chao, Golden & Wasil TOP files, written independently
// of instances/, scoring/ and solvers/: its own reader, Held–Karp shortest
// paths over every customer subset, and a branch-and-bound over disjoint
// feasible subsets (data/benchmarks/top_chao/TOP_format.txt).

#include <string>
#include <vector>

namespace teamtask::testing {

struct TopOptimum {
  int score = 0;                        ///< the optimum total score
  std::vector<std::vector<int>> paths;  ///< customers per path (file row numbers, 1-based)
  long long feasible_sets = 0;          ///< customer sets one path can visit
};

/// The optimum of the TOP file: at most m paths from the first point to the
/// last, each of Euclidean length <= tmax (unrounded; no tolerance), every
/// customer's score counted once. Customers out of reach of every path (start
/// -> customer -> end longer than tmax) are dropped first; practical up to
/// about 20 reachable customers; throws std::invalid_argument for more or an
/// unreadable file.
TopOptimum top_optimum(const std::string& file);

}  // namespace teamtask::testing
