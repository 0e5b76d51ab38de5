# acbba: asynchronous CBBA (Johnson, Ponda, Choi & How 2011), event-driven
# agents on the discrete-event network model (net/network.hpp), reusing the
# CBBA agent state and bundle building. See docs/acbba.md.
add_library(teamtask_acbba
  agent.cpp
  relay.cpp
  runner.cpp)
teamtask_target(teamtask_acbba)
target_link_libraries(teamtask_acbba PUBLIC teamtask_model teamtask_net
  PRIVATE teamtask_cbba teamtask_scoring)

teamtask_method(acbba LIBS teamtask_acbba)
