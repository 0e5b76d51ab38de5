# ACBBA: the receiver action table row by row; runs on the network model
# (conflict-free and verified at quiescence on every network shape, with
# jitter, loss and link flaps; determinism); comparison with SGA; the value
# names skip only what comparing by value skips.
teamtask_test(test_acbba
  SOURCES decide_test.cpp acbba_test.cpp recovery_test.cpp continuation_test.cpp value_ids_test.cpp relay_test.cpp digest_test.cpp
  LIBS teamtask_acbba teamtask_cbba teamtask_sga teamtask_scoring teamtask_instances teamtask_verify
       teamtask_model teamtask_net)
