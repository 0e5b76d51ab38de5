# scoring: the one scoring engine (docs/spec.md §2-§3) every solver and the CLI use.
add_library(teamtask_scoring path_score.cpp insertion.cpp repair.cpp retime_plans.cpp)
teamtask_target(teamtask_scoring)
target_link_libraries(teamtask_scoring PUBLIC teamtask_model teamtask_timing)
