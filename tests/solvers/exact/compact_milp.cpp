#include "compact_milp.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <utility>

#include "CbcModel.hpp"
#include "CoinPackedMatrix.hpp"
#include "CoinPackedVector.hpp"
#include "OsiClpSolverInterface.hpp"
#include "oracle_timing.hpp"

namespace teamtask::testing {
namespace {

constexpr double kSlack = 1e-6;          // docs/scoring.md: tolerance on each time inequality
constexpr double kCbcTolerance = 1e-9;   // integrality, primal feasibility
constexpr double kGapTolerance = 1e-9;   // cutoff increment and allowed gap, times max(1, sum of values)
const double kInf = COIN_DBL_MAX;

/// The MILP under construction: columns and rows as plain vectors.
struct Builder {
  std::vector<double> lower, upper, cost;  // cost: maximised
  std::vector<char> integer;
  std::vector<CoinPackedVector> rows;
  std::vector<double> row_lower, row_upper;

  int column(double lo, double hi, double c, bool is_integer) {
    lower.push_back(lo);
    upper.push_back(hi);
    cost.push_back(c);
    integer.push_back(is_integer ? 1 : 0);
    return static_cast<int>(lower.size()) - 1;
  }
  void row(std::vector<std::pair<int, double>> terms, double lo, double hi) {
    CoinPackedVector v;
    for (const auto& [index, coefficient] : terms) v.insert(index, coefficient);
    rows.push_back(std::move(v));
    row_lower.push_back(lo);
    row_upper.push_back(hi);
  }
};

/// Column indices of agent k's variables (-1: the variable does not exist).
struct AgentColumns {
  std::vector<int> y, from_start, to_end, position;
  std::vector<std::vector<int>> arc;  // arc[i][j]
};

std::string num(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

void silence(OsiClpSolverInterface& solver) {
  solver.messageHandler()->setLogLevel(0);
  solver.getModelPtr()->setLogLevel(0);
  solver.setHintParam(OsiDoReducePrint, true, OsiHintTry);
}

void require(bool ok, const char* what) {
  if (!ok) throw std::logic_error(std::string("compact_milp: CBC refused ") + what);
}

struct Optimum {
  double objective = 0.0, bound = 0.0;  // maximisation
  std::vector<double> x;
};

/// CBC on the loaded MILP (minimising -objective) with the tolerances of the header.
Optimum solve_mip(const OsiClpSolverInterface& solver, double scale, const std::string& name) {
  CbcModel model(solver);
  model.setLogLevel(0);
  model.messageHandler()->setLogLevel(0);
  silence(*dynamic_cast<OsiClpSolverInterface*>(model.solver()));
  require(model.setIntegerTolerance(kCbcTolerance), "the integer tolerance");
  require(model.setDblParam(CbcModel::CbcCutoffIncrement, kGapTolerance * scale), "the cutoff increment");
  require(model.setAllowableGap(kGapTolerance * scale), "the allowable gap");
  require(model.setAllowableFractionGap(kGapTolerance), "the allowable fraction gap");
  model.branchAndBound();
  if (!model.isProvenOptimal() || model.bestSolution() == nullptr) {
    throw std::logic_error("compact_milp: CBC did not prove an optimum on " + name);
  }
  const double* x = model.bestSolution();
  return Optimum{.objective = -model.getObjValue(), .bound = -model.getBestPossibleObjValue(),
                 .x = std::vector<double>(x, x + model.getNumCols())};
}

}  // namespace

CompactMilp compact_milp(const Problem& p) {
  const int n = p.num_tasks();
  const int m = p.num_agents();
  if (p.has_moving_tasks()) throw std::invalid_argument("compact_milp: moving targets");
  double value_sum = 0.0;
  for (const Task& t : p.tasks()) {
    if (t.score.kind != ScoreFunction::Kind::exponential || t.discount != 0.0) {
      throw std::invalid_argument("compact_milp: task " + std::to_string(t.id) + "'s reward depends on time");
    }
    value_sum += t.value;
  }
  Builder b;
  std::vector<int> time(static_cast<std::size_t>(n));
  for (TaskIndex j = 0; j < n; ++j) time[j] = b.column(p.task(j).start, p.task(j).end + kSlack, 0.0, false);
  std::vector<AgentColumns> cols(static_cast<std::size_t>(m));
  for (AgentIndex k = 0; k < m; ++k) {
    const Agent& a = p.agent(k);
    const bool path_fuel = p.fuel_model() == FuelModel::path;
    auto tt = [&](const Point& from, const Point& to) { return p.distance(from, to) / a.velocity; };
    std::vector<TaskIndex> tasks;
    for (TaskIndex j = 0; j < n; ++j) {
      if (p.compatible(k, j)) tasks.push_back(j);
    }
    const double positions = std::min<double>(p.max_bundle(), static_cast<double>(tasks.size()));
    AgentColumns& c = cols[static_cast<std::size_t>(k)];
    c.y.assign(static_cast<std::size_t>(n), -1);
    c.from_start = c.to_end = c.position = c.y;
    c.arc.assign(static_cast<std::size_t>(n), c.y);
    for (const TaskIndex j : tasks) {
      const Task& t = p.task(j);
      const double metres_out = p.distance(a.start, t.pos);
      c.y[j] = b.column(0, 1, t.value - (path_fuel ? 0.0 : a.fuel * metres_out), true);
      // o -> j: infeasible when even the direct arrival misses the window.
      const double arrive = a.avail + tt(a.start, t.pos);
      c.from_start[j] = b.column(0, arrive > t.end + kSlack ? 0 : 1, path_fuel ? -a.fuel * metres_out : 0.0, true);
      // j -> e: infeasible when even the earliest start misses return_by.
      double back_cost = 0.0;
      bool back_ok = true;
      if (a.return_by) {
        back_cost = path_fuel ? -a.fuel * p.distance(t.pos, a.home()) : 0.0;
        back_ok = t.start + t.duration + tt(t.pos, a.home()) <= *a.return_by + kSlack;
      }
      c.to_end[j] = b.column(0, back_ok ? 1 : 0, back_cost, true);
      c.position[j] = b.column(1, std::max(1.0, positions), 0.0, false);
      for (const TaskIndex i : tasks) {
        if (i == j) continue;
        const Task& s = p.task(i);
        const double earliest = s.start + s.duration + tt(s.pos, t.pos);
        c.arc[i][j] = b.column(0, earliest > t.end + kSlack ? 0 : 1,
                               path_fuel ? -a.fuel * p.distance(s.pos, t.pos) : 0.0, true);
      }
    }
    std::vector<std::pair<int, double>> leave;
    for (const TaskIndex j : tasks) {
      const Task& t = p.task(j);
      // Flow: in(j) = y_kj = out(j).
      std::vector<std::pair<int, double>> in{{c.from_start[j], 1.0}, {c.y[j], -1.0}};
      std::vector<std::pair<int, double>> out{{c.to_end[j], 1.0}, {c.y[j], -1.0}};
      for (const TaskIndex i : tasks) {
        if (i == j) continue;
        in.emplace_back(c.arc[i][j], 1.0);
        out.emplace_back(c.arc[j][i], 1.0);
      }
      b.row(std::move(in), 0, 0);
      b.row(std::move(out), 0, 0);
      leave.emplace_back(c.from_start[j], 1.0);
      // T_j >= avail + tt(o, j) - M (1 - x_koj), M = arrival - start_j (T_j >= start_j).
      const double arrive = a.avail + tt(a.start, t.pos);
      if (const double big = arrive - t.start; big > 0) {
        b.row({{time[j], 1.0}, {c.from_start[j], -big}}, arrive - big, kInf);
      }
      // T_j + dur_j + tt(j, home) <= return_by + eps + M (1 - x_kje), M from T_j <= end_j + eps.
      if (a.return_by) {
        const double rhs = *a.return_by + kSlack - t.duration - tt(t.pos, a.home());
        if (const double big = t.end + kSlack - rhs; big > 0) {
          b.row({{time[j], 1.0}, {c.to_end[j], big}}, -kInf, rhs + big);
        }
      }
      for (const TaskIndex i : tasks) {
        if (i == j) continue;
        const Task& s = p.task(i);
        const double gap = s.duration + tt(s.pos, t.pos);
        // T_j - T_i >= gap - M (1 - x_kij), M from T_i <= end_i + eps, T_j >= start_j.
        if (const double big = s.end + kSlack + gap - t.start; big > 0) {
          b.row({{time[j], 1.0}, {time[i], -1.0}, {c.arc[i][j], -big}}, gap - big, kInf);
        }
        // MTZ: u_i - u_j + L' x_ij <= L' - 1.
        b.row({{c.position[i], 1.0}, {c.position[j], -1.0}, {c.arc[i][j], positions}}, -kInf, positions - 1);
      }
    }
    if (!tasks.empty()) {
      b.row(leave, -kInf, 1);  // the agent leaves its start at most once
      std::vector<std::pair<int, double>> bundle;
      for (const TaskIndex j : tasks) bundle.emplace_back(c.y[j], 1.0);
      b.row(std::move(bundle), -kInf, p.max_bundle());
    }
  }
  for (TaskIndex j = 0; j < n; ++j) {  // each task at most once
    std::vector<std::pair<int, double>> once;
    for (const AgentColumns& c : cols) {
      if (c.y[j] >= 0) once.emplace_back(c.y[j], 1.0);
    }
    if (!once.empty()) b.row(std::move(once), -kInf, 1);
  }

  CoinPackedMatrix matrix(false, 0, 0);
  matrix.setDimensions(0, static_cast<int>(b.lower.size()));
  for (const CoinPackedVector& r : b.rows) matrix.appendRow(r);
  std::vector<double> minimise(b.cost.size());
  std::transform(b.cost.begin(), b.cost.end(), minimise.begin(), [](double v) { return -v; });
  OsiClpSolverInterface solver;
  silence(solver);
  solver.loadProblem(matrix, b.lower.data(), b.upper.data(), minimise.data(), b.row_lower.data(),
                     b.row_upper.data());
  for (std::size_t k = 0; k < b.integer.size(); ++k) {
    if (b.integer[k]) solver.setInteger(static_cast<int>(k));
  }
  require(solver.setDblParam(OsiPrimalTolerance, kCbcTolerance), "the primal tolerance");
  const double scale = std::max(1.0, value_sum);
  CompactMilp out;
  for (int round = 0;; ++round) {
    if (round > 1000) throw std::logic_error("compact_milp: more than 1000 routes cut off on " + p.name());
    const Optimum best = solve_mip(solver, scale, p.name());
    auto on = [&](int column) { return column >= 0 && best.x[static_cast<std::size_t>(column)] > 0.5; };
    out = CompactMilp{.objective = best.objective, .bound = best.bound, .cuts = round};
    out.paths.assign(static_cast<std::size_t>(m), {});
    double rescored = 0.0;
    bool cut = false;
    for (AgentIndex k = 0; k < m; ++k) {
      const AgentColumns& c = cols[static_cast<std::size_t>(k)];
      std::vector<TaskIndex>& path = out.paths[static_cast<std::size_t>(k)];
      std::vector<std::pair<int, double>> arcs;  // the route's arcs, for a cut
      TaskIndex at = kNone;
      for (TaskIndex j = 0; j < n; ++j) {
        if (on(c.from_start[j])) at = j;
      }
      if (at != kNone) arcs.emplace_back(c.from_start[at], 1.0);
      while (at != kNone && path.size() <= static_cast<std::size_t>(n)) {
        path.push_back(at);
        TaskIndex next = kNone;
        for (TaskIndex j = 0; j < n; ++j) {
          if (on(c.arc[at][j])) next = j;
        }
        arcs.emplace_back(next == kNone ? c.to_end[at] : c.arc[at][next], 1.0);
        at = next;
      }
      int done = 0;
      for (TaskIndex j = 0; j < n; ++j) done += on(c.y[j]) ? 1 : 0;
      if (static_cast<std::size_t>(done) != path.size()) {
        throw std::logic_error("compact_milp: CBC's arcs of agent " + std::to_string(p.agent(k).id) +
                               " do not form one route through its tasks on " + p.name());
      }
      const auto score = oracle::path_score(p, k, path);
      if (!score) {
        // Feasible only within CBC's own tolerances, at the 1e-6 s edge:
        // cut this route off (no-good on its arcs) and solve again.
        CoinPackedVector row;
        for (const auto& [index, coefficient] : arcs) row.insert(index, coefficient);
        solver.addRow(row, -kInf, static_cast<double>(arcs.size()) - 1.0);
        cut = true;
        continue;
      }
      rescored += *score;
    }
    if (cut) continue;
    if (std::fabs(rescored - out.objective) > kGapTolerance * scale * 10) {
      throw std::logic_error("compact_milp: CBC's objective " + num(out.objective) + " differs from its routes' " +
                             num(rescored) + " on " + p.name());
    }
    return out;
  }
}

}  // namespace teamtask::testing
