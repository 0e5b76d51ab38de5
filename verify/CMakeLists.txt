# verify: the independent checker. Depends on the model only (never on
# scoring/ or solvers/).
add_library(teamtask_verify check.cpp structure.cpp schedule.cpp objective.cpp format.cpp)
teamtask_target(teamtask_verify)
target_link_libraries(teamtask_verify PUBLIC teamtask_model)
