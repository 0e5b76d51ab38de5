# exact: proved optima and bounds — column enumeration / labeling
# pricing, the set-packing master with CBC over Clp, the LP bound, and the
# L_t = 1 assignment by min-cost flow (LEMON) and by CBC.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CBC REQUIRED IMPORTED_TARGET cbc)
pkg_check_modules(LEMON IMPORTED_TARGET lemon)

add_library(teamtask_exact
  agent_graph.cpp
  agent_classes.cpp
  labeling_price.cpp
  labeling_dssr.cpp
  labeling_enumerate.cpp
  labeling_time_bound.cpp
  master_lp.cpp
  subset_row.cpp
  master_cbc.cpp
  column_generation.cpp
  branching.cpp
  branch_and_price.cpp
  solution_build.cpp
  tolerance.cpp
  exact.cpp
  lp_bound.cpp
  assignment.cpp)
teamtask_target(teamtask_exact)
target_link_libraries(teamtask_exact PUBLIC teamtask_model
  PRIVATE teamtask_scoring teamtask_timing teamtask_sga teamtask_ils PkgConfig::CBC)
if(LEMON_FOUND)
  target_sources(teamtask_exact PRIVATE assignment_flow.cpp)
  target_link_libraries(teamtask_exact PRIVATE PkgConfig::LEMON)
  target_compile_definitions(teamtask_exact PUBLIC TEAMTASK_HAVE_LEMON)
endif()

teamtask_method(exact LIBS teamtask_exact)
