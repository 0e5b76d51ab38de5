#pragma once
// The registration list: CMake generates its definition from the method
// folders of solvers/CMakeLists.txt, in that order (docs/methods.md).

#include <vector>

#include "solvers/method.hpp"

namespace teamtask::methods {

/// Every registered method, in registration order (each folder's
/// `register_<folder>()` in turn).
const std::vector<Method>& registered();

}  // namespace teamtask::methods
