foreach(m IN LISTS TEAMTASK_SOLVERS)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${m}/CMakeLists.txt)
    add_subdirectory(${m})
  endif()
endforeach()
# Cross-solver properties under general score functions.
if("cbba" IN_LIST TEAMTASK_SOLVERS AND "cnp" IN_LIST TEAMTASK_SOLVERS)
  add_subdirectory(scores)
endif()
# Moving targets across every method.
if("sga" IN_LIST TEAMTASK_SOLVERS AND "cbba" IN_LIST TEAMTASK_SOLVERS AND "cnp" IN_LIST TEAMTASK_SOLVERS
   AND "exact" IN_LIST TEAMTASK_SOLVERS)
  add_subdirectory(moving)
endif()
# The method registry over every registered method.
add_subdirectory(registry)
