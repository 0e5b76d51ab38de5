# tests/ mirrors the source tree: one folder per module.
set(TEAMTASK_TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(TEAMTASK_BENCHMARKS_DIR ${PROJECT_SOURCE_DIR}/data/benchmarks CACHE PATH
    "Folder of the public benchmark instances (data/benchmarks)")

# teamtask_test_flags(TARGET): what every test target is compiled with.
function(teamtask_test_flags name)
  teamtask_target(${name})
  target_link_libraries(${name} PRIVATE GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE
    TEAMTASK_TEST_DATA="${TEAMTASK_TEST_DATA}"
    TEAMTASK_BENCHMARKS_DIR="${TEAMTASK_BENCHMARKS_DIR}")
  # Sanitizer builds (scripts/run-sanitizers.sh): the test code itself at -O0,
  # the libraries it checks at the build's -O1. Instrumenting gtest's and the
  # tests' templates at -O1 took most of the sanitizer jobs' compile time; the
  # code under test keeps the optimisation level at which its bugs show.
  if(TEAMTASK_SANITIZE)
    target_compile_options(${name} PRIVATE -O0)
  endif()
  # GCC 12 at -O3 reports std::string memcpy bounds ("exceeds maximum
  # object size", "pointer overflow") inside <bits/char_traits.h> in four
  # test files once the standard headers come from the precompiled header
  # (false positives of the family of GCC bug 105329); the library code
  # keeps both warnings.
  if(TEAMTASK_PCH)
    target_compile_options(${name} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-stringop-overflow>
                                           $<$<CXX_COMPILER_ID:GNU>:-Wno-array-bounds>)
  endif()
endfunction()

# The headers nearly every test translation unit parses (GoogleTest, gmock,
# nlohmann/json, the standard library), precompiled once and reused by every
# test target (docs/testing.md "Build time"). The target that builds it is an
# executable with the test targets' own flags, so that the precompiled
# header's options (-fPIE, -O0 under sanitizers) match its users'.
option(TEAMTASK_PCH "Precompile the test suite's common headers" ON)
if(TEAMTASK_PCH)
  add_executable(teamtask_test_pch pch/anchor.cpp)
  teamtask_test_flags(teamtask_test_pch)
  target_precompile_headers(teamtask_test_pch PRIVATE pch/common.hpp)
endif()

# teamtask_test(NAME SOURCES... LIBS libs...): one gtest executable, its tests
# registered with CTest; TEAMTASK_TEST_DATA and TEAMTASK_BENCHMARKS_DIR are
# passed as compile definitions.
function(teamtask_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  teamtask_test_flags(${name})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  if(TEAMTASK_PCH)
    target_precompile_headers(${name} REUSE_FROM teamtask_test_pch)
  endif()
endfunction()

foreach(module model net io timing scoring instances mission verify solvers cli report repo install api python)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
# The fuzz targets replaying their corpus (a libFuzzer build adds tests/fuzz
# from the top level instead).
if(NOT TEAMTASK_FUZZ)
  add_subdirectory(fuzz)
endif()
