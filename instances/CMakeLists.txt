# instances: seeded generators of instance families and benchmark importers.
add_library(teamtask_instances generate.cpp import.cpp)
teamtask_target(teamtask_instances)
target_link_libraries(teamtask_instances PUBLIC teamtask_model)
