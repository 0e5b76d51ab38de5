# The pytest suite of the Python module (python/tests, docs/python.md), one
# CTest test per file, against the built module (PYTHONPATH) and the built
# CLI (TEAMTASK_EXE), whose messages and files the tests compare with.
if(TARGET _teamtask)
  file(GLOB teamtask_python_tests CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/python/tests/test_*.py)
  foreach(test_file IN LISTS teamtask_python_tests)
    get_filename_component(test_name ${test_file} NAME_WE)
    string(REGEX REPLACE "^test_" "" test_name ${test_name})
    add_test(NAME python.${test_name}
      COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file}
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(python.${test_name} PROPERTIES TIMEOUT 600 ENVIRONMENT
      "PYTHONPATH=${TEAMTASK_PYTHON_DIR};TEAMTASK_EXE=$<TARGET_FILE:teamtask>;TEAMTASK_SOURCE_DIR=${PROJECT_SOURCE_DIR};MPLBACKEND=Agg")
  endforeach()
endif()
