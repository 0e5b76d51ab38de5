#include <chrono>
#include <cmath>
#include <limits>

#include "CbcModel.hpp"
#include "CglClique.hpp"
#include "CglProbing.hpp"
#include "CoinPackedMatrix.hpp"
#include "OsiClpSolverInterface.hpp"
#include "solvers/exact/master.hpp"
#include "solvers/exact/tolerance.hpp"

namespace teamtask::exact {
namespace {

/// The master as an OsiClpSolverInterface: binaries, minimise -score.
void load(OsiClpSolverInterface& solver, int num_tasks, int num_agents,
          const std::vector<Column>& columns) {
  const int rows = num_tasks + num_agents;
  std::vector<CoinBigIndex> starts{0};
  std::vector<int> indices;
  std::vector<double> obj, lower(columns.size(), 0.0), upper(columns.size(), 1.0);
  for (const Column& c : columns) {
    indices.insert(indices.end(), c.order.begin(), c.order.end());
    indices.push_back(num_tasks + c.agent);
    starts.push_back(static_cast<CoinBigIndex>(indices.size()));
    obj.push_back(-c.score);
  }
  const std::vector<double> ones(indices.size(), 1.0);
  // Built in one go: appending columns one by one is quadratic in CoinUtils.
  const CoinPackedMatrix matrix(true, rows, static_cast<int>(columns.size()),
                                static_cast<CoinBigIndex>(indices.size()), ones.data(),
                                indices.data(), starts.data(), nullptr);
  const std::vector<double> row_lower(static_cast<std::size_t>(rows), -COIN_DBL_MAX);
  const std::vector<double> row_upper(static_cast<std::size_t>(rows), 1.0);
  solver.loadProblem(matrix, lower.data(), upper.data(), obj.data(), row_lower.data(),
                     row_upper.data());
  std::vector<int> all(columns.size());
  for (std::size_t k = 0; k < all.size(); ++k) all[k] = static_cast<int>(k);
  solver.setInteger(all.data(), static_cast<int>(all.size()));
}

void silence(OsiClpSolverInterface& solver) {
  solver.messageHandler()->setLogLevel(0);
  solver.getModelPtr()->setLogLevel(0);
  solver.setHintParam(OsiDoReducePrint, true, OsiHintTry);
}

}  // namespace

MipResult solve_master_mip(int num_tasks, int num_agents, const std::vector<Column>& columns,
                           const MipOptions& options) {
  MipResult result;
  double start_value = 0.0;
  for (const int k : options.start) start_value += columns[static_cast<std::size_t>(k)].score;
  result.chosen = options.start;
  result.objective = start_value;
  if (columns.empty()) {
    result.bound = 0.0;
    result.optimal = true;
    return result;
  }
  OsiClpSolverInterface solver;
  silence(solver);
  load(solver, num_tasks, num_agents, columns);
  // The root LP, solved here by Clp's dual simplex under the time limit:
  // CBC does not check its clock inside it (docs/exact.md, step 6). CBC
  // then starts from this optimal basis.
  solver.getModelPtr()->setMaximumWallSeconds(std::max(0.01, options.seconds));
  const auto lp_started = std::chrono::steady_clock::now();
  solver.getModelPtr()->dual(0);
  const double lp_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - lp_started).count();
  if (!solver.isProvenOptimal()) {
    // Nothing proved: keep the start, no bound beyond it.
    result.solve_seconds = lp_seconds;
    result.time_limited = true;
    result.bound = std::numeric_limits<double>::infinity();
    return result;
  }
  solver.getModelPtr()->setMaximumWallSeconds(-1.0);

  CbcModel model(solver);
  model.setLogLevel(0);
  model.messageHandler()->setLogLevel(0);
  silence(*dynamic_cast<OsiClpSolverInterface*>(model.solver()));
  CglProbing probing;
  probing.setUsingObjective(1);
  probing.setMaxPass(3);
  probing.setMaxProbe(100);
  probing.setMaxLook(50);
  CglClique clique;
  clique.setStarCliqueReport(false);
  clique.setRowCliqueReport(false);
  model.addCutGenerator(&clique, -1, "Clique");
  model.addCutGenerator(&probing, -1, "Probing");
  // docs/exact.md "Tolerances": CBC proves its optimum only up to these, and
  // tol(start) <= tol(z) for every z >= start, so what it proves holds
  // within tol(z) of the final objective z.
  const double tol = objective_tolerance(start_value);
  model.setCutoffIncrement(tol);       // default 1e-5 would hide smaller improvements
  model.setAllowableGap(tol);
  model.setAllowableFractionGap(0.0);  // the absolute gap above is already tol(start)
  model.setIntegerTolerance(kObjectiveTolerance);
  model.setUseElapsedTime(true);
  model.setMaximumSeconds(std::max(0.01, options.seconds - lp_seconds));
  if (options.max_nodes > 0) model.setMaximumNodes(options.max_nodes);
  {  // the start (possibly empty, value 0) is the first incumbent
    std::vector<double> x(columns.size(), 0.0);
    for (const int k : options.start) x[static_cast<std::size_t>(k)] = 1.0;
    model.setBestSolution(x.data(), static_cast<int>(x.size()), -start_value, true);
  }
  model.branchAndBound();

  const double* best = model.bestSolution();
  if (best != nullptr && -model.getObjValue() > start_value) {
    result.chosen.clear();
    result.objective = 0.0;
    for (int k = 0; k < static_cast<int>(columns.size()); ++k) {
      if (best[k] > 0.5) {
        result.chosen.push_back(k);
        result.objective += columns[static_cast<std::size_t>(k)].score;
      }
    }
  }
  result.solve_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - lp_started).count();
  result.nodes = model.getNodeCount();
  result.node_limited = model.isNodeLimitReached();
  result.time_limited = model.isSecondsLimitReached();
  const bool proven = model.isProvenOptimal();
  // What CBC proved: open nodes are bounded by its best possible value,
  // nodes it pruned by the cutoff by (incumbent at the time + tol) <=
  // objective + tol. A missing best possible proves nothing unless the
  // search is complete.
  double possible = -model.getBestPossibleObjValue();
  if (!std::isfinite(possible) || std::abs(possible) >= 1e50) {
    possible = proven ? -std::numeric_limits<double>::infinity()
                      : std::numeric_limits<double>::infinity();
  }
  result.bound = std::max(possible, result.objective + tol);
  // CBC's claim, re-checked against what it proved.
  result.optimal = proven && proves_optimal(result.bound, result.objective);
  return result;
}

}  // namespace teamtask::exact
