# tests/model: task score functions (evaluation, classification, breakpoints, validation).
teamtask_test(test_model SOURCES score_function_test.cpp LIBS teamtask_model)
