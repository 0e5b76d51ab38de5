# sga: the centralized sequential greedy assignment (docs/spec.md §3), CBBA's reference.
add_library(teamtask_sga sga.cpp)
teamtask_target(teamtask_sga)
target_link_libraries(teamtask_sga PUBLIC teamtask_model teamtask_scoring)

teamtask_method(sga LIBS teamtask_sga)
