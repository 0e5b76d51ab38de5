teamtask_test(test_external SOURCES external_test.cpp
  LIBS teamtask_external teamtask_io teamtask_verify teamtask_model)
