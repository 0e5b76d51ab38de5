#pragma once
// Descriptive statistics and the power-law fit used by the report.

#include <cstddef>
#include <optional>
#include <vector>

namespace teamtask::report {

/// Arithmetic mean; nullopt for an empty sample.
std::optional<double> mean(const std::vector<double>& values);
/// The p-quantile, 0 <= p <= 1, by linear interpolation between order
/// statistics (Hyndman & Fan type 7, the default of R and NumPy); nullopt for
/// an empty sample. Throws std::invalid_argument when p is outside [0, 1].
std::optional<double> quantile(std::vector<double> values, double p);
/// quantile(values, 0.5).
std::optional<double> median(const std::vector<double>& values);
/// The largest value (the worst gap); nullopt for an empty sample.
std::optional<double> worst(const std::vector<double>& values);

/// The five numbers a box plot draws.
struct BoxStats {
  double min = 0.0;
  double q1 = 0.0;
  double median = 0.0;
  double q3 = 0.0;
  double max = 0.0;
};
/// nullopt for an empty sample.
std::optional<BoxStats> box_stats(const std::vector<double>& values);

/// y = exp(a) * x^b, fitted as log y = a + b log x by least squares.
struct PowerFit {
  double a = 0.0;          ///< intercept of log y on log x
  double b = 0.0;          ///< the exponent
  double r_squared = 0.0;  ///< coefficient of determination in log space
  std::size_t points = 0;  ///< number of (x, y) pairs used
};

/// Least-squares fit of log(y) = a + b log(x) (Eigen, column-pivoting QR).
/// nullopt when fewer than two distinct x values are given. Throws
/// std::invalid_argument when the sizes differ or a value is not positive.
std::optional<PowerFit> fit_power_law(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace teamtask::report
