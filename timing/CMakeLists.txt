# timing: eq. 2.2's continuous-time choice of execution time — the
# 1-D best-time solvers (closed forms, NLopt) and path re-timing (dynamic
# programme, Clp LP, Ipopt, coordinate ascent). Depends on the model only.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CBC REQUIRED IMPORTED_TARGET cbc)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
# The C++ build of NLopt (a plain find picks a reduced C build: docs/dependencies.md).
find_package(NLopt CONFIG REQUIRED HINTS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt_cxx)

add_library(teamtask_timing
  best_time.cpp
  global_search.cpp
  piecewise_linear.cpp
  retime.cpp
  retime_dp.cpp
  retime_lp.cpp
  retime_ipopt.cpp
  retime_ascent.cpp)
teamtask_target(teamtask_timing)
target_link_libraries(teamtask_timing PUBLIC teamtask_model PRIVATE NLopt::nlopt_cxx PkgConfig::CBC PkgConfig::IPOPT)
