# CBBA: the decision table row by row, release cases, bundle building on
# hand-made states; CBBA == SGA on every family and network shape, also
# with moving targets.
teamtask_test(test_cbba
  SOURCES decision_table_test.cpp timestamps_test.cpp mailbox_test.cpp release_test.cpp bundle_test.cpp
          fixtures.cpp cbba_vs_sga_test.cpp cbba_test.cpp rounded_test.cpp moving_test.cpp storage_test.cpp
  LIBS teamtask_cbba teamtask_sga teamtask_scoring teamtask_instances teamtask_verify
       teamtask_model teamtask_net)
