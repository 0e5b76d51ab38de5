// Loads an instance (or generates one), solves it with SGA and CBBA, checks
// each solution with the independent checker and prints the objectives.
//   solve_example [instance.json]
// Exit status: 0 when every solution is verified, 1 otherwise, 2 on bad input.

#include <teamtask/teamtask.hpp>

#include <exception>
#include <iostream>

int main(int argc, char** argv) {
  try {
    const std::string file = argc > 1 ? argv[1] : "";
    const teamtask::Problem problem =
        file.empty() ? teamtask::api::generate("uniform", 4, 12, 7) : teamtask::io::read_problem(file);
    std::cout << "teamtask " << teamtask::api::version() << ": " << problem.name() << ", "
              << problem.num_agents() << " agents, " << problem.num_tasks() << " tasks\n";
    bool all_ok = true;
    for (const char* method : {"sga", "cbba"}) {
      const teamtask::Solution solution = teamtask::methods::solve(problem, method, {}, {.instance_file = file});
      const teamtask::verify::CheckReport report = teamtask::api::verify(problem, solution, file);
      std::cout << method << ": status " << teamtask::to_string(solution.status) << ", objective "
                << solution.objective << ", verified " << (report.ok() ? "yes" : "no");
      if (!report.ok()) std::cout << " (" << report.violation->message << ")";
      std::cout << "\n";
      all_ok = all_ok && report.ok();
    }
    return all_ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "solve_example: " << e.what() << "\n";
    return 2;
  }
}
