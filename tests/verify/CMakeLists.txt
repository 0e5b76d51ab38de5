# One test per violation kind (violation_test.cpp), and what must be accepted
# (accept_test.cpp), on the hand-checked instance of fixtures.hpp.
teamtask_test(test_verify
  SOURCES violation_test.cpp accept_test.cpp timing_audit_test.cpp fixtures.cpp
  LIBS teamtask_verify teamtask_model)
