# tests/model: task score functions (evaluation, classification, breakpoints,
# validation), the compatibility table's advice and the moving-target
# travel model (intercept, latest departure, FIFO).
teamtask_test(test_model SOURCES score_function_test.cpp compatibility_check_test.cpp motion_test.cpp
  LIBS teamtask_model)
