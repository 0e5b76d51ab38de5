# external: a user's own program as a method (docs/external.md). It writes the
# instance, runs the command under /bin/sh with a time limit, and reads the
# solution file back; model/ and io/ only.
add_library(teamtask_external external.cpp command.cpp subprocess.cpp)
teamtask_target(teamtask_external)
target_link_libraries(teamtask_external PUBLIC teamtask_model PRIVATE teamtask_io)
teamtask_method(external LIBS teamtask_external)
