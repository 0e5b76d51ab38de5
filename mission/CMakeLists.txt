# mission: the live mission of docs/scenario.md — exact sensing along legs
# the search pattern of idle UAVs, the simulator. On top of model/ and the
# method registry (its planners solve with registered methods).
add_library(teamtask_mission sensing.cpp search.cpp flight.cpp radio.cpp timeline.cpp planner.cpp planner_acbba.cpp
            simulator.cpp bound.cpp)
teamtask_target(teamtask_mission)
target_link_libraries(teamtask_mission PUBLIC teamtask_model PRIVATE teamtask_methods teamtask_acbba teamtask_net)
