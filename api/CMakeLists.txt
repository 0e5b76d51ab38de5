# api: the library's entry points (docs/api.md) and the umbrella header
# <teamtask/teamtask.hpp> (include/). teamtask::teamtask in the installed
# CMake package. On top of cli/ (campaigns) and the method registry.
# Until the method registry (teamtask_methods) is merged: its entry points over
# cli::find_method (registry_shim.cpp, TEMPORARY).
if(TEAMTASK_METHODS_TARGET STREQUAL "teamtask_registry_shim")
  add_library(teamtask_registry_shim registry_shim.cpp)
  teamtask_target(teamtask_registry_shim)
  target_link_libraries(teamtask_registry_shim PUBLIC teamtask_model PRIVATE teamtask_cli_lib)
endif()

add_library(teamtask_api api.cpp)
teamtask_target(teamtask_api)
target_include_directories(teamtask_api PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(teamtask_api
  PUBLIC teamtask_model teamtask_io teamtask_instances teamtask_verify ${TEAMTASK_METHODS_TARGET}
  PRIVATE teamtask_cli_lib teamtask_report)
set_target_properties(teamtask_api PROPERTIES EXPORT_NAME teamtask)
add_library(teamtask::teamtask ALIAS teamtask_api)
