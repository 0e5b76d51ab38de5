#include "cli/bench/scaling.hpp"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <map>
#include <vector>

#include "cli/arguments.hpp"
#include "solvers/registry.hpp"
#include "instances/generate.hpp"
#include "io/json_io.hpp"

namespace teamtask::cli::bench {
namespace {

struct Point {
  std::string method;
  int agents;
  int tasks;
  int max_bundle;
  int threads;
  double moving = 0.0;  ///< fraction of moving targets (0: the static instance)
};

struct Measured {
  double runtime_s = 0.0;
  long peak_rss_kb = 0;
  double objective = 0.0;
  std::string status;
  std::string rounds;
};

// The grid: a size diagonal for the heuristics, an L_t sweep, 1 vs 2 threads
// for CBBA, small sizes for the exact methods.
std::vector<Point> grid(bool quick) {
  std::vector<Point> points;
  const std::vector<std::pair<int, int>> diagonal =
      quick ? std::vector<std::pair<int, int>>{{5, 25}, {10, 50}, {20, 100}}
            : std::vector<std::pair<int, int>>{{10, 50}, {20, 100}, {40, 200}, {80, 400},
                                               {100, 1000}, {100, 2000}};
  for (const auto& [na, nt] : diagonal) {
    points.push_back({"sga", na, nt, 5, 1});
    points.push_back({"cbba", na, nt, 5, 1});
    points.push_back({"cbba", na, nt, 5, 2});
    if (nt <= 400) points.push_back({"cnp", na, nt, 5, 1});
    if (nt <= (quick ? 50 : 200)) points.push_back({"lp-bound", na, nt, 5, 1});
  }
  for (const int lt : quick ? std::vector<int>{1, 3} : std::vector<int>{1, 2, 5, 10}) {
    points.push_back({"sga", 40, 200, lt, 1});
    points.push_back({"cbba", 40, 200, lt, 1});
  }
  const std::vector<std::pair<int, int>> small =
      quick ? std::vector<std::pair<int, int>>{{2, 6}, {3, 9}}
            : std::vector<std::pair<int, int>>{{2, 8}, {3, 12}, {4, 16}, {6, 24}, {8, 32}};
  for (const auto& [na, nt] : small) points.push_back({"exact", na, nt, 3, 1});
  return points;
}

/// Each point followed by its twin with `moving` targets (none when 0).
std::vector<Point> with_moving_twins(const std::vector<Point>& points, double moving) {
  if (moving <= 0.0) return points;
  std::vector<Point> out;
  for (const Point& p : points) {
    out.push_back(p);
    Point twin = p;
    twin.moving = moving;
    out.push_back(twin);
  }
  return out;
}

// Solves in a child; the child reports "runtime objective status rounds" on a pipe.
std::optional<Measured> measure(const std::string& method, const Problem& problem,
                                const std::map<std::string, std::string>& options) {
  int fds[2];
  if (pipe(fds) != 0) return std::nullopt;
  const pid_t pid = fork();
  if (pid < 0) return std::nullopt;
  if (pid == 0) {
    close(fds[0]);
    int code = 0;
    try {
      const Solution s = methods::solve(problem, method, options);
      const std::string line = shortest_number(s.stats.runtime_s) + " " + shortest_number(s.objective) + " " +
                               to_string(s.status) + " " +
                               (s.stats.rounds ? std::to_string(*s.stats.rounds) : "-") + "\n";
      if (write(fds[1], line.data(), line.size()) < 0) code = 1;
    } catch (const std::exception& e) {
      std::cerr << "bench: " << method << " failed: " << e.what() << "\n";
      code = 1;
    }
    close(fds[1]);
    _exit(code);
  }
  close(fds[1]);
  std::string text;
  char buffer[256];
  for (ssize_t n; (n = read(fds[0], buffer, sizeof buffer)) > 0;) {
    text.append(buffer, static_cast<std::size_t>(n));
  }
  close(fds[0]);
  int status = 0;
  rusage usage{};
  if (wait4(pid, &status, 0, &usage) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    return std::nullopt;
  }
  Measured m;
  char status_text[32] = {0};
  char rounds[32] = {0};
  if (std::sscanf(text.c_str(), "%lf %lf %31s %31s", &m.runtime_s, &m.objective, status_text,
                  rounds) != 4) {
    return std::nullopt;
  }
  m.status = status_text;
  m.rounds = std::string(rounds) == "-" ? "" : rounds;
  m.peak_rss_kb = usage.ru_maxrss;  // kilobytes on Linux
  return m;
}

}  // namespace

int run_scaling(const ScalingOptions& options) {
  namespace fs = std::filesystem;
  fs::create_directories(options.out_dir);
  const std::string file = (fs::path(options.out_dir) / "scaling.csv").string();
  std::string csv =
      "method,options,agents,tasks,max_bundle,threads,seed,runtime_s,peak_rss_kb,objective,"
      "status,rounds\n";
  const std::vector<Point> points = with_moving_twins(grid(options.quick), options.moving);
  int failed = 0;
  std::size_t k = 0;
  for (const Point& point : points) {
    ++k;
    if (!methods::has(point.method)) continue;  // not in this build
    const std::uint64_t seed = 1;
    const Problem problem = instances::generate({.family = instances::Family::uniform,
                                                 .agents = point.agents,
                                                 .tasks = point.tasks,
                                                 .seed = seed,
                                                 .max_bundle = point.max_bundle,
                                                 .moving = point.moving});
    // --threads and --time-limit for the methods that take them.
    std::map<std::string, std::string> mo;
    for (const methods::MethodInfo& info : methods::list()) {
      if (info.name != point.method) continue;
      for (const methods::OptionInfo& o : info.options) {
        if (o.name == "threads") mo["threads"] = std::to_string(point.threads);
        if (o.name == "time-limit") mo["time-limit"] = shortest_number(options.time_limit_s);
      }
    }
    const auto m = measure(point.method, problem, mo);
    const std::string label = point.moving > 0.0 ? "moving=" + shortest_number(point.moving) : "";
    std::fprintf(stderr, "[%zu/%zu] %-9s Na=%-4d Nt=%-5d Lt=%-3d T=%d %s ", k, points.size(),
                 point.method.c_str(), point.agents, point.tasks, point.max_bundle, point.threads,
                 label.c_str());
    if (!m) {
      ++failed;
      std::fprintf(stderr, "FAILED\n");
      continue;
    }
    std::fprintf(stderr, "%10.4f s  %8ld KiB  %s\n", m->runtime_s, m->peak_rss_kb,
                 m->status.c_str());
    csv += point.method + "," + label + "," + std::to_string(point.agents) + "," + std::to_string(point.tasks) +
           "," + std::to_string(point.max_bundle) + "," + std::to_string(point.threads) + "," +
           std::to_string(seed) + "," + shortest_number(m->runtime_s) + "," +
           std::to_string(m->peak_rss_kb) + "," + shortest_number(m->objective) + "," + m->status + "," +
           m->rounds + "\n";
    io::write_file_atomic(file, csv);
  }
  io::write_file_atomic(file, csv);
  std::cout << "scaling: " << file << "\n";
  return failed;
}

}  // namespace teamtask::cli::bench
