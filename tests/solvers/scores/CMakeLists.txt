# SGA, CBBA and CNP under every score mode: eq. 2.2 insertions audited by the
# independent checker, CBBA == SGA with constant fuel, warping convergence.
teamtask_test(test_scores
  SOURCES score_kinds_test.cpp
  LIBS teamtask_cbba teamtask_cnp teamtask_sga teamtask_scoring teamtask_timing teamtask_instances
       teamtask_io teamtask_verify teamtask_model)
