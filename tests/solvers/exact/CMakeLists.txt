# exact, lp-bound and assignment against an independent brute-force oracle
# (brute_force.cpp) on random tiny instances and every instance family, with
# every score kind (score_kinds_test.cpp).
teamtask_test(test_exact
  SOURCES brute_force.cpp tiny.cpp oracle_test.cpp family_test.cpp assignment_test.cpp
          time_limit_test.cpp labeling_test.cpp labeling_dssr_test.cpp labeling_carry_test.cpp labeling_time_bound_test.cpp score_kinds_test.cpp
          soundness_test.cpp
          work_limits_test.cpp moving_oracle.cpp moving_test.cpp latest_start_test.cpp
          top_oracle.cpp top_test.cpp branch_and_price_test.cpp start_test.cpp
  LIBS teamtask_exact teamtask_ils teamtask_sga teamtask_scoring teamtask_timing teamtask_instances
       teamtask_verify teamtask_model)
# The brute force's own timing (shares no code with timing/, scoring/, solvers/).
target_sources(test_exact PRIVATE oracle_timing.cpp oracle_timing_test.cpp)
# The heuristics checked against the proved optimum, when they are built.
foreach(method cbba cnp)
  if(TARGET teamtask_${method})
    string(TOUPPER ${method} upper)
    target_link_libraries(test_exact PRIVATE teamtask_${method})
    target_compile_definitions(test_exact PRIVATE TEAMTASK_TEST_${upper})
  endif()
endforeach()
# exact == a compact arc/time MILP (compact_milp.cpp, CBC directly) == the
# brute force on seeded micro-instances at the tolerance edges (micro.cpp);
# TEAMTASK_MICRO_COUNT sets how many. Identical agents (agent_classes.hpp) are
# checked against the same oracles (identical_agents_test.cpp).
find_package(PkgConfig REQUIRED)
pkg_check_modules(CBC REQUIRED IMPORTED_TARGET cbc)
teamtask_test(test_exact_micro
  SOURCES brute_force.cpp oracle_timing.cpp tiny.cpp micro.cpp compact_milp.cpp micro_test.cpp
          identical_agents_test.cpp subset_row_test.cpp
  LIBS teamtask_exact teamtask_instances teamtask_verify teamtask_io teamtask_model PkgConfig::CBC)
