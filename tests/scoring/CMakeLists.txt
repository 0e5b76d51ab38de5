teamtask_test(test_scoring SOURCES path_score_test.cpp insertion_test.cpp repair_test.cpp moving_insertion_test.cpp
  LIBS teamtask_scoring teamtask_model)
