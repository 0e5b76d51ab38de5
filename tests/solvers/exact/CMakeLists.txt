# exact, lp-bound and assignment against an independent brute-force oracle
# (brute_force.cpp) on random tiny instances and every instance family.
teamtask_test(test_exact
  SOURCES brute_force.cpp tiny.cpp oracle_test.cpp family_test.cpp assignment_test.cpp
          time_limit_test.cpp labeling_test.cpp
  LIBS teamtask_exact teamtask_sga teamtask_scoring teamtask_instances teamtask_verify
       teamtask_model)
