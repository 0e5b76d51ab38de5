#include <algorithm>

#include "ClpSimplex.hpp"
#include "solvers/exact/master.hpp"

namespace teamtask::exact {

struct MasterLp::Impl {
  ClpSimplex lp;
};

MasterLp::MasterLp(int num_tasks, int num_agents)
    : impl_(std::make_unique<Impl>()), num_tasks_(num_tasks), num_agents_(num_agents),
      forced_(static_cast<std::size_t>(num_tasks), 0) {
  ClpSimplex& lp = impl_->lp;
  lp.setLogLevel(0);
  lp.messageHandler()->setLogLevel(0);
  lp.setOptimizationDirection(1.0);  // minimise -score
  lp.resize(num_tasks + num_agents, 0);
  for (int r = 0; r < num_tasks + num_agents; ++r) {
    lp.setRowLower(r, -COIN_DBL_MAX);
    lp.setRowUpper(r, 1.0);
  }
}

MasterLp::~MasterLp() = default;

void MasterLp::force_task(int task, double penalty) {
  if (forced_[static_cast<std::size_t>(task)] != 0) return;
  forced_[static_cast<std::size_t>(task)] = 1;
  impl_->lp.setRowLower(task, 1.0);
  const CoinBigIndex starts[2] = {0, 1};
  const int rows[1] = {task};
  const double one[1] = {1.0}, lower[1] = {0.0}, upper[1] = {1.0}, obj[1] = {penalty};
  impl_->lp.addColumns(1, lower, upper, obj, starts, rows, one);  // minimises -score: +penalty
  ++artificial_;
}

double MasterLp::artificial_sum() const {
  if (artificial_ == 0) return 0.0;
  const double* x = impl_->lp.primalColumnSolution();
  double sum = 0.0;
  for (int k = 0; k < artificial_; ++k) sum += x[k];
  return sum;
}

void MasterLp::add(const Column& column) { add(std::vector<Column>{column}); }

void MasterLp::add(const std::vector<Column>& columns) {
  if (columns.empty()) return;
  std::vector<CoinBigIndex> starts{0};
  std::vector<int> rows;
  std::vector<double> obj, lower(columns.size(), 0.0), upper(columns.size(), 1.0);
  const int first_cut = num_tasks_ + num_agents_;
  for (const Column& c : columns) {
    rows.insert(rows.end(), c.order.begin(), c.order.end());
    rows.push_back(num_tasks_ + c.agent);
    for (std::size_t q = 0; q < cuts_.size(); ++q) {
      if (cut_coefficient(cuts_[q], c.order) > 0) rows.push_back(first_cut + static_cast<int>(q));
    }
    starts.push_back(static_cast<CoinBigIndex>(rows.size()));
    obj.push_back(-c.optimistic);  // the LP relaxes with the optimistic scores
  }
  const std::vector<double> ones(rows.size(), 1.0);
  impl_->lp.addColumns(static_cast<int>(columns.size()), lower.data(), upper.data(), obj.data(),
                       starts.data(), rows.data(), ones.data());
  columns_.insert(columns_.end(), columns.begin(), columns.end());
}

void MasterLp::add_cuts(const std::vector<SubsetRowCut>& cuts) {
  if (cuts.empty()) return;
  // Row-wise: each cut row holds the columns with two or three of its tasks
  // (coefficient floor(|k ∩ S| / 2) = 1); Clp's columns start after the artificials.
  std::vector<CoinBigIndex> starts{0};
  std::vector<int> cols;
  const std::vector<double> lower(cuts.size(), -COIN_DBL_MAX), upper(cuts.size(), 1.0);
  for (const SubsetRowCut& cut : cuts) {
    for (std::size_t k = 0; k < columns_.size(); ++k) {
      if (cut_coefficient(cut, columns_[k].order) > 0) cols.push_back(artificial_ + static_cast<int>(k));
    }
    starts.push_back(static_cast<CoinBigIndex>(cols.size()));
  }
  const std::vector<double> ones(cols.size(), 1.0);
  impl_->lp.addRows(static_cast<int>(cuts.size()), lower.data(), upper.data(), starts.data(), cols.data(),
                    ones.data());
  cuts_.insert(cuts_.end(), cuts.begin(), cuts.end());
}

bool MasterLp::solve() {
  ClpSimplex& lp = impl_->lp;
  if (columns_.empty() && artificial_ == 0) return true;
  lp.primal(1);  // warm start from the current basis
  if (lp.status() != 0 && lp.status() != 3) lp.dual();
  return lp.status() == 0;
}

int MasterLp::status() const { return columns_.empty() && artificial_ == 0 ? 0 : impl_->lp.status(); }

void MasterLp::set_iteration_limit(int iterations) {
  impl_->lp.setMaximumIterations(iterations > 0 ? iterations : 2'147'483'647);
}

double MasterLp::objective() const {
  return columns_.empty() && artificial_ == 0 ? 0.0 : -impl_->lp.objectiveValue();
}

std::vector<double> MasterLp::task_duals() const {
  std::vector<double> pi(static_cast<std::size_t>(num_tasks_), 0.0);
  if (columns_.empty() && artificial_ == 0) return pi;
  const double* dual = impl_->lp.dualRowSolution();
  for (int j = 0; j < num_tasks_; ++j) {
    // An equality row's dual has either sign (the Lagrangian bound holds for any).
    pi[static_cast<std::size_t>(j)] = forced_[static_cast<std::size_t>(j)] != 0 ? -dual[j] : std::max(0.0, -dual[j]);
  }
  return pi;
}

std::vector<double> MasterLp::agent_duals() const {
  std::vector<double> mu(static_cast<std::size_t>(num_agents_), 0.0);
  if (columns_.empty() && artificial_ == 0) return mu;
  const double* dual = impl_->lp.dualRowSolution();
  for (int i = 0; i < num_agents_; ++i) {
    mu[static_cast<std::size_t>(i)] = std::max(0.0, -dual[num_tasks_ + i]);
  }
  return mu;
}

CutDuals MasterLp::cut_duals() const {
  CutDuals out{.cuts = cuts_, .sigma = std::vector<double>(cuts_.size(), 0.0)};
  if (columns_.empty() && artificial_ == 0) return out;
  const double* dual = impl_->lp.dualRowSolution();
  for (std::size_t c = 0; c < cuts_.size(); ++c) {
    out.sigma[c] = std::max(0.0, -dual[num_tasks_ + num_agents_ + static_cast<int>(c)]);
  }
  return out;
}

std::vector<double> MasterLp::values() const {
  if (columns_.empty()) return {};
  const double* x = impl_->lp.primalColumnSolution() + artificial_;
  return std::vector<double>(x, x + columns_.size());
}

}  // namespace teamtask::exact
