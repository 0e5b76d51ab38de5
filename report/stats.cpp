// Statistics: quantiles (type 7) and the log-log least-squares fit.

#include "report/stats.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace teamtask::report {

std::optional<double> mean(const std::vector<double>& values) {
  if (values.empty()) return std::nullopt;
  return std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
}

std::optional<double> quantile(std::vector<double> values, double p) {
  if (!(p >= 0.0 && p <= 1.0)) throw std::invalid_argument("quantile: p must be in [0, 1]");
  if (values.empty()) return std::nullopt;
  std::sort(values.begin(), values.end());
  const double h = p * static_cast<double>(values.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (h - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

std::optional<double> median(const std::vector<double>& values) { return quantile(values, 0.5); }

std::optional<double> worst(const std::vector<double>& values) {
  if (values.empty()) return std::nullopt;
  return *std::max_element(values.begin(), values.end());
}

std::optional<BoxStats> box_stats(const std::vector<double>& values) {
  if (values.empty()) return std::nullopt;
  return BoxStats{.min = *quantile(values, 0.0),
                  .q1 = *quantile(values, 0.25),
                  .median = *quantile(values, 0.5),
                  .q3 = *quantile(values, 0.75),
                  .max = *quantile(values, 1.0)};
}

std::optional<PowerFit> fit_power_law(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size()) throw std::invalid_argument("fit_power_law: x and y differ in size");
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!(x[i] > 0.0) || !(y[i] > 0.0)) {
      throw std::invalid_argument("fit_power_law: every x and y must be positive");
    }
  }
  if (x.empty() || std::all_of(x.begin(), x.end(), [&](double v) { return v == x.front(); })) {
    return std::nullopt;
  }
  const auto n = static_cast<Eigen::Index>(x.size());
  Eigen::MatrixXd design(n, 2);
  Eigen::VectorXd rhs(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    design(i, 0) = 1.0;
    design(i, 1) = std::log(x[k]);
    rhs(i) = std::log(y[k]);
  }
  const Eigen::Vector2d coef = design.colPivHouseholderQr().solve(rhs);
  const Eigen::VectorXd residual = rhs - design * coef;
  const double mean_log_y = rhs.mean();
  const double total = (rhs.array() - mean_log_y).square().sum();
  const double r2 = total > 0.0 ? 1.0 - residual.squaredNorm() / total : 1.0;
  return PowerFit{.a = coef(0), .b = coef(1), .r_squared = r2, .points = x.size()};
}

}  // namespace teamtask::report
