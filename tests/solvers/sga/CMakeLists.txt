teamtask_test(test_sga SOURCES sga_test.cpp
  LIBS teamtask_sga teamtask_scoring teamtask_instances teamtask_verify teamtask_model)
