#include "cli/instance_file.hpp"

#include <iostream>

#include "io/json_io.hpp"
#include "model/compatibility_check.hpp"

namespace teamtask::cli {

Problem read_instance(const std::string& file) {
  Problem problem = io::read_problem(file);
  for (const std::string& w : compatibility_warnings(problem)) {
    std::cerr << file << ": warning: " << w << "\n";
  }
  return problem;
}

}  // namespace teamtask::cli
