# solvers: one library per method, each on top of model/ and scoring/.
foreach(method sga cbba exact cnp)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${method}/CMakeLists.txt)
    add_subdirectory(${method})
  endif()
endforeach()
