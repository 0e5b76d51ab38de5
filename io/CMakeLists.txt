# io: JSON reading/writing of instances and solutions, atomic file output.
add_library(teamtask_io json_io.cpp)
teamtask_target(teamtask_io)
target_link_libraries(teamtask_io PUBLIC teamtask_model PRIVATE nlohmann_json::nlohmann_json)
