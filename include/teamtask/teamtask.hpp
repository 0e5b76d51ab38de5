#pragma once
// teamtask's public C++ API (docs/api.md), one include:
//
//   #include <teamtask/teamtask.hpp>
//
//   teamtask::Problem p = teamtask::io::read_problem("inst.json");
//   teamtask::Solution s = teamtask::methods::solve(p, "cbba", {{"max-rounds", "100"}});
//   teamtask::verify::CheckReport r = teamtask::api::verify(p, s, "inst.json");
//
// Link teamtask::teamtask (find_package(teamtask CONFIG REQUIRED)) or use
// `pkg-config --cflags --libs teamtask`.

#include "teamtask/version.hpp"

#include "model/error.hpp"
#include "model/problem.hpp"
#include "model/solution.hpp"

#include "io/json_io.hpp"
#include "instances/generate.hpp"
#include "instances/import.hpp"
#include "solvers/registry.hpp"
#include "verify/check.hpp"

#include "api/api.hpp"
