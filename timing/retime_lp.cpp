// Re-timing as a linear program (Clp) when every reward is concave and
// piecewise linear on its window: c_k(t) = min over its segments s of
// (a_s t + b_s), so with an epigraph variable r_k
//   max sum_k r_k   s.t.  r_k - a_s tau_k <= b_s  (every segment s of k),
//                         tau_{k+1} - tau_k >= gap_k,  L_k <= tau_k <= U_k.
// Column order: tau_1..tau_m, r_1..r_m.

#include <ClpSimplex.hpp>
#include <CoinPackedMatrix.hpp>

#include <limits>
#include <stdexcept>

#include "timing/retime.hpp"

namespace teamtask::timing::detail {

Retimed retime_lp(const Problem& problem, const Chain& chain) {
  const int m = chain.size();
  Retimed out{.times = std::vector<double>(m), .proved = true, .method = RetimeMethod::lp};
  if (m == 0) return out;
  constexpr double inf = std::numeric_limits<double>::infinity();
  CoinPackedMatrix rows(false, 0, 0);
  rows.setDimensions(0, 2 * m);
  std::vector<double> row_lo, row_hi;
  auto add_row = [&](std::vector<int> idx, std::vector<double> val, double lo, double hi) {
    rows.appendRow(static_cast<int>(idx.size()), idx.data(), val.data());
    row_lo.push_back(lo);
    row_hi.push_back(hi);
  };
  for (int k = 0; k < m; ++k) {
    const std::vector<ScorePoint> bp = reward_breakpoints(problem.task(chain.tasks[k]));
    if (bp.size() == 1) {
      add_row({m + k}, {1.0}, -inf, bp[0].r);
      continue;
    }
    for (std::size_t s = 1; s < bp.size(); ++s) {
      const double a = (bp[s].r - bp[s - 1].r) / (bp[s].t - bp[s - 1].t);
      const double b = bp[s - 1].r - a * bp[s - 1].t;
      add_row({m + k, k}, {1.0, -a}, -inf, b);
    }
  }
  for (int k = 0; k + 1 < m; ++k) add_row({k + 1, k}, {1.0, -1.0}, chain.gap[k], inf);

  const auto columns = static_cast<std::size_t>(2 * m);
  std::vector<double> col_lo(columns, -inf), col_hi(columns, inf), obj(columns, 0.0);
  for (int k = 0; k < m; ++k) {
    col_lo[k] = chain.lower[k];
    col_hi[k] = chain.upper[k];
    obj[m + k] = -1.0;  // Clp minimises
  }
  ClpSimplex lp;
  lp.setLogLevel(0);
  lp.loadProblem(rows, col_lo.data(), col_hi.data(), obj.data(), row_lo.data(), row_hi.data());
  lp.primal();
  if (!lp.isProvenOptimal()) throw std::runtime_error("re-timing LP: Clp did not prove optimality");
  const double* x = lp.primalColumnSolution();
  for (int k = 0; k < m; ++k) out.times[k] = std::clamp(x[k], chain.lower[k], chain.upper[k]);
  out.reward = total_reward(problem, chain, out.times);
  return out;
}

}  // namespace teamtask::timing::detail
