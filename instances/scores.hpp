#pragma once
// Score functions for generated tasks (`teamtask generate --score MODE`,
// docs/timing.md): the same agents and tasks as without the option (the scores are
// drawn from their own random stream), each task given a score of the mode's
// kind shaped by its own window. docs/instances.md gives the ranges.

#include <optional>
#include <string>
#include <vector>

#include "model/problem.hpp"

namespace teamtask::instances {

class Rng;

enum class ScoreMode {
  exponential,         ///< the default: docs/spec.md §2's discounted reward (no "score" member)
  linear,              ///< value - slope (t - start): zero within 0.5-2 window widths; 1 in 4 rising
  revisit_gaussian,    ///< one gaussian peak inside the window, width 5-25% of the window
  revisit_triangular,  ///< one or two triangular peaks inside the window, half-width 10-40%
  piecewise,           ///< 3-5 breakpoints across the window, rewards in [0.2, 1] x value (not concave)
  mixed,               ///< each task one of the five kinds above, drawn uniformly
};
/// CLI names: exponential, linear, revisit-gaussian, revisit-triangular, piecewise, mixed.
const char* to_string(ScoreMode mode);
std::optional<ScoreMode> parse_score_mode(const std::string& name);
std::vector<std::string> score_mode_names();

namespace detail {
/// Gives every task a score of `mode` (tasks in id order; draws in that order).
void draw_scores(std::vector<Task>& tasks, ScoreMode mode, Rng& rng);
}  // namespace detail

}  // namespace teamtask::instances
