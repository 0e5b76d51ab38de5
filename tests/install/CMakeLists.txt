# The installed package (docs/api.md, "Installing"): `cmake --install` into a
# temporary prefix, then examples/cpp configured with find_package(teamtask),
# built and run against it, the same source built with pkg-config, and the
# Python module imported from the prefix. Needs the whole build (it installs
# every target); not in sanitizer builds, whose libraries need the
# sanitizer's run-time at link time.
if(NOT TEAMTASK_SANITIZE AND NOT TEAMTASK_FUZZ)
  set(teamtask_python_site "")
  if(TEAMTASK_PYTHON)
    set(teamtask_python_site ${TEAMTASK_PYTHON_INSTALL_DIR})
  endif()
  add_test(NAME install.example_cpp
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/example_cpp_test.sh ${PROJECT_BINARY_DIR}
      ${PROJECT_SOURCE_DIR} ${CMAKE_CXX_COMPILER} "${Python3_EXECUTABLE}" "${teamtask_python_site}")
  set_tests_properties(install.example_cpp PROPERTIES TIMEOUT 600)
endif()
