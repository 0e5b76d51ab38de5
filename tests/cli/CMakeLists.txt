# End-to-end tests of the `teamtask` executable: exit statuses, messages,
# no half-written output, determinism, generate -> solve -> verify.
set(CLI_TEST ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh)
set(CLI_ENV "TEAMTASK=$<TARGET_FILE:teamtask>;TEST_DATA=${TEAMTASK_TEST_DATA};BENCHMARKS=${TEAMTASK_BENCHMARKS_DIR};MPIEXEC=${TEAMTASK_MPIEXEC};TEAMTASK_SOURCE=${PROJECT_SOURCE_DIR}")

foreach(scenario help_exits_0 cnp_network_options compatibility_unused_types usage_error_exits_2 unknown_method_exits_2 generate_is_deterministic
    every_family_solves_and_verifies tampered_objective_fails_verify missing_agent_fails_verify
    import_c101 import_top optw_listed_incumbent_beaten networks_generate count_writes_folder campaign_writes_results
    campaign_survives_kill campaign_jobs_equal_single campaign_mpi_equals_single campaign_bad_config_exits_2
    campaign_unverified_exits_1 campaign_above_optimum_exits_1 campaign_resume_finished_never_hangs campaign_mpi_rank_dies
    gap_flags_objective_above_reference campaign_records_format_and_runs
    report_from_campaign bench_scaling_quick bench_network_quick bench_network_resume scenario_generate_and_check simulate_static_mission simulate_replanning simulate_replay_in_chromium verify_trace cbba_round_costing timing_audit generate_rounded_distances
    cbba_no_stale_release non_finite_objective_is_an_error
    deep_json_refused magnitude_limits integer_options_strict solver_refusals_name_path
    method_flags_from_registry
    input_size_limit memory_linear_in_agents external_solve_verifies campaign_external_mixed
    exact_moving_targets generate_moving_targets campaign_moving_block campaign_missions_report campaign_missions_mpi)
  add_test(NAME cli.${scenario} COMMAND bash ${CLI_TEST} ${scenario})
  set_tests_properties(cli.${scenario} PROPERTIES ENVIRONMENT "${CLI_ENV}" TIMEOUT 120)
endforeach()

# One test per broken fixture: exit 2, file and JSON path named, nothing written.
if(EXISTS ${TEAMTASK_TEST_DATA}/bad/EXPECTED.tsv)
  file(STRINGS ${TEAMTASK_TEST_DATA}/bad/EXPECTED.tsv fixtures)
  foreach(line IN LISTS fixtures)
    string(REPLACE "\t" ";" fields "${line}")
    list(LENGTH fields n)
    if(n LESS 2)
      continue()
    endif()
    list(GET fields 0 fixture)
    list(GET fields 1 json_path)
    add_test(NAME cli.bad_input.${fixture}
             COMMAND bash ${CLI_TEST} bad_fixture ${fixture} ${json_path})
    set_tests_properties(cli.bad_input.${fixture} PROPERTIES ENVIRONMENT "${CLI_ENV}" TIMEOUT 60)
  endforeach()
endif()

# The exit status of errors that reach main (2 bad input, 3 internal error).
teamtask_test(test_exit_status SOURCES exit_status_test.cpp LIBS teamtask_cli_lib teamtask_model)

# results.csv and the campaign's summary table.
teamtask_test(test_campaign_results SOURCES campaign_results_test.cpp
  LIBS teamtask_cli_lib teamtask_report teamtask_model)

# The campaign config's `moving` block and the default preset's moving instances.
teamtask_test(test_campaign_config SOURCES campaign_config_test.cpp
  LIBS teamtask_cli_lib teamtask_io teamtask_model)

# Mission jobs (docs/campaign.md "Missions"): the missions preset, bounds,
# resumption, findings and the report's Missions section (needs gnuplot).
teamtask_test(test_campaign_missions SOURCES campaign_missions_test.cpp
  LIBS teamtask_cli_lib teamtask_report teamtask_io teamtask_mission teamtask_instances teamtask_model
    nlohmann_json::nlohmann_json)

# The presets' method filters against the exact methods' acceptance rules.
if(TARGET teamtask_exact)
  teamtask_test(test_presets SOURCES presets_test.cpp LIBS teamtask_cli_lib teamtask_exact teamtask_model)
endif()
