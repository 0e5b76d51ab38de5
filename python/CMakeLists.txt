# python: the `teamtask` Python module (pybind11; docs/python.md), built
# against Debian's /usr/bin/python3 by default (Python3_EXECUTABLE overrides
# it) and installed into that Python's site-packages under the install
# prefix. On by default when Python's development files and pybind11 are
# found; off in sanitizer and fuzz builds (an instrumented module cannot be
# loaded into an uninstrumented interpreter).
set(teamtask_python_default OFF)
if(NOT TEAMTASK_SANITIZE AND NOT TEAMTASK_FUZZ)
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python of the teamtask module")
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
  if(Python3_FOUND)
    find_package(pybind11 2.6 CONFIG QUIET)
  endif()
  if(Python3_FOUND AND pybind11_FOUND)
    set(teamtask_python_default ON)
  endif()
endif()
option(TEAMTASK_PYTHON "Build the teamtask Python module (pybind11)" ${teamtask_python_default})
if(NOT TEAMTASK_PYTHON)
  return()
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module REQUIRED)
find_package(pybind11 2.6 CONFIG REQUIRED)

# The package folder in the build tree: build/python/teamtask/{__init__.py, _teamtask*.so}.
set(TEAMTASK_PYTHON_DIR ${CMAKE_CURRENT_BINARY_DIR} CACHE INTERNAL "PYTHONPATH of the built module")
pybind11_add_module(_teamtask MODULE NO_EXTRAS module.cpp)
teamtask_target(_teamtask)
target_link_libraries(_teamtask PRIVATE teamtask_api Threads::Threads)
set_target_properties(_teamtask PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/teamtask)
set(teamtask_python_files teamtask/__init__.py teamtask/_results.py)
foreach(f IN LISTS teamtask_python_files)
  configure_file(${f} ${CMAKE_CURRENT_BINARY_DIR}/${f} COPYONLY)
endforeach()

# Debian's Python reads <prefix>/lib/python3.X/dist-packages (/usr/local
# for the default prefix); other Pythons site-packages.
if(Python3_SITEARCH MATCHES "dist-packages")
  set(teamtask_site dist-packages)
else()
  set(teamtask_site site-packages)
endif()
set(TEAMTASK_PYTHON_INSTALL_DIR
  "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/${teamtask_site}"
  CACHE STRING "Where cmake --install puts the teamtask package (relative: under the prefix)")
install(TARGETS _teamtask LIBRARY DESTINATION ${TEAMTASK_PYTHON_INSTALL_DIR}/teamtask)
install(FILES ${teamtask_python_files} DESTINATION ${TEAMTASK_PYTHON_INSTALL_DIR}/teamtask)
# The pytest suite (python/tests) is registered with CTest by tests/python/.
