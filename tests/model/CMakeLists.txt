# tests/model: task score functions (evaluation, classification, breakpoints,
# validation) and the compatibility table's advice.
teamtask_test(test_model SOURCES score_function_test.cpp compatibility_check_test.cpp LIBS teamtask_model)
