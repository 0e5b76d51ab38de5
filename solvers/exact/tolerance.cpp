#include "solvers/exact/tolerance.hpp"

#include <iomanip>
#include <sstream>

#include "model/error.hpp"

namespace teamtask::exact {

void require_consistent(double bound, double objective, const std::string& what) {
  const double tol = objective_tolerance(objective);
  if (bound >= objective - tol) return;  // false for NaN
  std::ostringstream out;
  out << std::setprecision(17) << what << " " << bound << " is below the verified objective "
      << objective << " by more than the tolerance " << tol
      << " (docs/exact.md, \"Tolerances\"): a proof contradicts a feasible solution";
  throw InternalError(out.str());
}

}  // namespace teamtask::exact
