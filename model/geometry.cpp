#include "model/geometry.hpp"

namespace teamtask {

double DistanceRule::apply(double d) const {
  if (round == Rounding::none) return d;
  const double scale = std::pow(10.0, decimals);
  const double scaled = d * scale;
  return (round == Rounding::floor ? std::floor(scaled) : std::round(scaled)) / scale;
}

}  // namespace teamtask
