# cli: the `teamtask` executable (SPEC 6). On top of every other module.
add_library(teamtask_cli_lib methods.cpp cmd_generate.cpp cmd_import.cpp cmd_solve.cpp
  cmd_verify.cpp cmd_gap.cpp cmd_methods.cpp method_flags.cpp cmd_campaign.cpp
  campaign/config.cpp campaign/presets.cpp campaign/jobs.cpp campaign/runner.cpp
  campaign/summary.cpp cmd_bench.cpp bench/scaling.cpp arguments.cpp exit_status.cpp)
teamtask_target(teamtask_cli_lib)
target_link_libraries(teamtask_cli_lib PUBLIC teamtask_model CLI11::CLI11
  PRIVATE teamtask_io teamtask_instances teamtask_verify teamtask_scoring teamtask_timing teamtask_sga)
target_link_libraries(teamtask_cli_lib PRIVATE nlohmann_json::nlohmann_json Threads::Threads)

# Campaigns shard across MPI ranks when MPI is available (mpirun -np K teamtask campaign ...).
option(TEAMTASK_WITH_MPI "Build MPI support for campaigns" ON)
if(TEAMTASK_WITH_MPI)
  find_package(MPI COMPONENTS CXX)
endif()
if(TEAMTASK_WITH_MPI AND MPI_CXX_FOUND)
  target_sources(teamtask_cli_lib PRIVATE campaign/transport_mpi.cpp)
  target_link_libraries(teamtask_cli_lib PRIVATE MPI::MPI_CXX)
  set(TEAMTASK_MPIEXEC ${MPIEXEC_EXECUTABLE} CACHE INTERNAL "mpiexec for the tests")
else()
  target_sources(teamtask_cli_lib PRIVATE campaign/transport_local.cpp)
endif()

foreach(method cbba exact cnp)
  if(TARGET teamtask_${method})
    target_link_libraries(teamtask_cli_lib PRIVATE teamtask_${method})
    target_compile_definitions(teamtask_cli_lib PRIVATE TEAMTASK_HAVE_${method})
  endif()
endforeach()

# `teamtask report DIR` (report/ reads CSV files only).
target_sources(teamtask_cli_lib PRIVATE cmd_report.cpp)
target_link_libraries(teamtask_cli_lib PRIVATE teamtask_report)

add_executable(teamtask main.cpp)
teamtask_target(teamtask)
target_link_libraries(teamtask PRIVATE teamtask_cli_lib)
