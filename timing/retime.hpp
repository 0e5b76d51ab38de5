#pragma once
// Path re-timing: for a fixed order of one agent's tasks, the start times that
// maximise sum_k c_k(tau_k) subject to docs/spec.md §2's constraints
//   tau_1 >= avail + travel(start, j_1),
//   tau_{k+1} >= tau_k + duration_k + travel(j_k, j_{k+1}),
//   start_k <= tau_k <= end_k,  tau_m + duration_m + travel(j_m, home) <= return_by.
// Fuel does not depend on the times, so this is the best score of the path.
// Methods (docs/timing.md):
//   earliest  the earliest feasible times: optimal when every reward is non-increasing
//   dp        dynamic programming over breakpoints: exact for piecewise-linear rewards
//   lp        Clp linear program: exact for rewards concave and piecewise linear on the window
//   ipopt     Ipopt interior point: smooth and concave piecewise-linear rewards; a local
//             optimum (global when the objective is concave), serialised (not thread-safe)
//   ascent    block-coordinate ascent with the 1-D solvers of best_time.hpp: any reward, local
//   automatic earliest, else dp, else the best of ascent from the given times and
//             the DP on densely sampled rewards polished by ascent and Ipopt (not proved);
//             with a moving leg: earliest when proved, else ascent (not proved)
// Moving targets (docs/spec.md §4): a leg's travel depends on the times, so
// the separations are the intercept functions of Chain (FIFO keeps them
// monotone); under the `path` fuel model the fuel then depends on the times
// too, and these methods still maximise the reward only (docs/timing.md).

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "model/problem.hpp"

namespace teamtask::timing {

enum class RetimeMethod { automatic, earliest, dp, lp, ipopt, ascent };

const char* to_string(RetimeMethod method);

struct Retimed {
  std::vector<double> times;  ///< per path position
  double reward = 0.0;        ///< sum of c_k(tau_k)
  bool proved = false;        ///< the method proves these times optimal
  RetimeMethod method = RetimeMethod::automatic;  ///< the method that produced them
};

/// The feasible bounds of each position after propagating the chain both
/// ways (lower = earliest times, upper = latest times), and the minimal
/// separation gap[k] = duration_k + travel(k, k+1) between positions k, k+1.
/// A leg with a moving task (docs/spec.md §4) has no constant separation:
/// moving_leg[k] is set, gap[k] is NaN, and earliest_next / latest_prev give
/// the bound from the intercept (both monotone in t by FIFO). For a static
/// leg they are t + gap[k] and t - gap[k].
struct Chain {
  std::vector<TaskIndex> tasks;
  std::vector<double> lower, upper, gap;
  std::vector<char> moving_leg;  ///< per leg k -> k+1: task k or k+1 moves
  const Problem* problem = nullptr;
  AgentIndex agent = kNone;
  int size() const { return static_cast<int>(tasks.size()); }
  bool has_moving_leg() const;
  /// Earliest start of position k+1 when position k starts at t (window not applied).
  double earliest_next(int k, double t) const;
  /// Latest start of position k when position k+1 starts at t (window not applied).
  double latest_prev(int k, double t) const;
};

/// nullopt when the order has no feasible times.
std::optional<Chain> make_chain(const Problem& problem, AgentIndex agent, std::span<const TaskIndex> order);

/// Can `method` re-time this chain (exactly for earliest/dp/lp)? ipopt needs
/// each reward smooth or concave piecewise linear; ascent and automatic take any.
/// dp, lp and ipopt model the legs as constant separations: false for a
/// chain with a moving leg (docs/timing.md#moving-targets).
bool applicable(const Problem& problem, const Chain& chain, RetimeMethod method);

/// Re-times `order` for `agent`; nullopt when the order is infeasible.
/// `start` (optional, same length) seeds the local methods.
/// Throws std::invalid_argument when `method` is not applicable.
std::optional<Retimed> retime_path(const Problem& problem, AgentIndex agent, std::span<const TaskIndex> order,
                                   RetimeMethod method = RetimeMethod::automatic,
                                   std::span<const double> start = {});

namespace detail {
Retimed retime_earliest(const Problem& problem, const Chain& chain);
Retimed retime_dp(const Problem& problem, const Chain& chain);
Retimed retime_lp(const Problem& problem, const Chain& chain);
Retimed retime_ipopt(const Problem& problem, const Chain& chain, std::span<const double> start);
Retimed retime_ascent(const Problem& problem, const Chain& chain, std::span<const double> start);
/// The DP on each reward's piecewise-linear interpolation at dense samples
/// (a global heuristic for non-piecewise-linear rewards; not a proof).
Retimed retime_sampled_dp(const Problem& problem, const Chain& chain);
double total_reward(const Problem& problem, const Chain& chain, std::span<const double> times);
/// Clamps `times` into the chain's ranges, then pushes each forwards to
/// keep the separations (earliest_next; times from local solvers or callers).
void make_feasible(const Chain& chain, std::vector<double>& times);
/// Is the reward concave on the task's window (piecewise linear, slopes non-increasing)?
bool concave_piecewise_linear(const Task& task);
/// Is the reward twice continuously differentiable (exponential, gaussian revisit)?
bool smooth(const Task& task);
}  // namespace detail

}  // namespace teamtask::timing
