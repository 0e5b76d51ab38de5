# solvers: one library per method, each on top of model/ and scoring/.
# TEAMTASK_SOLVERS selects which are built (all by default).
set(TEAMTASK_SOLVERS "sga;cbba;exact;cnp;external" CACHE STRING "Solver folders to build")
foreach(method IN LISTS TEAMTASK_SOLVERS)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${method}/CMakeLists.txt)
    add_subdirectory(${method})
  endif()
endforeach()
