// The headers nearly every test translation unit parses, precompiled once for
// the whole suite (tests/CMakeLists.txt, TEAMTASK_PCH). Only third-party and
// standard headers: a project header here would make every test depend on it.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
