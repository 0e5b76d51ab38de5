// The translation unit of teamtask_test_pch, the target that builds the test
// suite's precompiled header (tests/CMakeLists.txt); it holds no test.
#include "tests/pch/common.hpp"
