#pragma once
// Importers for the public orienteering benchmarks (docs/spec.md §6 `import`): the
// depot is every agent's start and return position, Tmax is `return_by`,
// velocity 1, fuel 0, discount 0, max_bundle = number of customers, and the
// benchmark's distance convention.

#include <string>

#include "model/problem.hpp"

namespace teamtask::instances {

/// OPTW/TOPTW (Vansteenwegen/Montemanni format, TOPTW_format.txt): vertex 0 is
/// the depot, its closing time the tour deadline. Solomon-based files truncate
/// distances to 1 decimal, Cordeau-based (pr*) files to 2. Throws InputError
/// naming the file and line on malformed input.
Problem import_toptw(const std::string& file, int vehicles);

/// TOP (Chao, Golden & Wasil 1996, TOP_format.txt): first point start, last
/// point end depot, path length <= tmax, distances not rounded.
/// `vehicles` = kVehiclesFromFile: the number of paths P the file states.
inline constexpr int kVehiclesFromFile = 0;
Problem import_top(const std::string& file, int vehicles);

}  // namespace teamtask::instances
