#pragma once
// Random tasks with score functions of every kind, for property tests.

#include <random>
#include <string>
#include <vector>

#include "model/problem.hpp"

namespace teamtask::testing {

enum class ScoreCase {
  exponential,
  linear_falling,
  linear_rising,
  gaussian_one,
  gaussian_several,  ///< no closed form: the global solver
  triangular,
  piecewise,         ///< random, neither concave nor monotone
  piecewise_concave,
};
const std::vector<ScoreCase>& all_score_cases();
std::string name(ScoreCase c);

/// A task with window [start, end] and a random score of case `c`.
Task random_task(ScoreCase c, std::mt19937_64& rng, double start, double end);

/// Dense-sampling maximum of c_j over [lo, hi] (n + 1 evenly spaced points).
double sampled_max(const Task& task, double lo, double hi, int n = 20000);

}  // namespace teamtask::testing
