# Moving targets across every method (docs/moving.md), through the registry.
teamtask_test(test_moving_methods SOURCES moving_methods_test.cpp
  LIBS teamtask_methods teamtask_verify teamtask_instances teamtask_io teamtask_scoring teamtask_model)
