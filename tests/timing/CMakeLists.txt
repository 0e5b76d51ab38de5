# tests/timing: eq. 2.2's 1-D solvers against each other and dense sampling;
# the path re-timing methods against each other and a grid search, also
# with moving targets.
teamtask_test(test_timing
  SOURCES best_time_test.cpp retime_test.cpp moving_retime_test.cpp random_scores.cpp
  LIBS teamtask_timing teamtask_model)
