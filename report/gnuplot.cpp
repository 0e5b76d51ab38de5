// Running gnuplot in a temporary folder (posix_spawnp, no shell).

#include "report/gnuplot.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>
#include <vector>

extern char** environ;

namespace teamtask::report {
namespace {

namespace fs = std::filesystem;

/// A mkdtemp folder removed with its contents on scope exit.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "teamtask-plot-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) {
      throw PlotError("gnuplot: cannot create a temporary folder in " +
                      fs::temp_directory_path().string() + ": " +
                      std::generic_category().message(errno));
    }
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;  ///< the folder
};

void write_text(const fs::path& file, const std::string& content) {
  std::ofstream out(file, std::ios::binary);
  out << content;
  out.close();
  if (!out) throw PlotError("gnuplot: cannot write the temporary file " + file.string());
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream content;
  content << in.rdbuf();
  return content.str();
}

/// The last `count` non-blank lines of gnuplot's stderr (its message comes
/// last, after the echoed command and a caret line), joined with " | ".
std::string last_lines(const std::string& text, std::size_t count) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \t^") != std::string::npos) lines.push_back(line);
  }
  std::string out;
  for (std::size_t i = lines.size() > count ? lines.size() - count : 0; i < lines.size(); ++i) {
    if (!out.empty()) out += " | ";
    out += lines[i];
  }
  return out;
}

}  // namespace

std::string gnuplot_quote(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string render_svg(const PlotSpec& plot) {
  const TempDir dir;
  for (const auto& [name, content] : plot.data) write_text(dir.path() / name, content);
  const fs::path script = dir.path() / "plot.gp";
  const fs::path output = dir.path() / "plot.svg";
  const fs::path errors = dir.path() / "stderr.txt";
  write_text(script, "cd " + gnuplot_quote(dir.path().string()) + "\n" + kSvgTerminal +
                         "\nset output 'plot.svg'\n" + plot.script + "\nunset output\n");

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, errors.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  std::string program = "gnuplot";
  std::string script_arg = script.string();
  char* argv[] = {program.data(), script_arg.data(), nullptr};
  pid_t pid = 0;
  const int spawn_error = posix_spawnp(&pid, "gnuplot", &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawn_error != 0) {
    throw PlotError("gnuplot: cannot run 'gnuplot' (" +
                    std::generic_category().message(spawn_error) +
                    "); install it (Debian: apt-get install gnuplot-nox) and make sure it is "
                    "on PATH");
  }
  int wait_status = 0;
  while (::waitpid(pid, &wait_status, 0) < 0) {
    if (errno != EINTR) throw PlotError("gnuplot: waitpid failed for plot '" + plot.name + "'");
  }
  const bool ok = WIFEXITED(wait_status) && WEXITSTATUS(wait_status) == 0;
  if (!ok) {
    const int code = WIFEXITED(wait_status) ? WEXITSTATUS(wait_status) : -1;
    if (code == 127) {
      throw PlotError(
          "gnuplot: cannot run 'gnuplot' (not found); install it (Debian: apt-get "
          "install gnuplot-nox)");
    }
    throw PlotError("gnuplot failed on plot '" + plot.name + "' (exit status " +
                    std::to_string(code) + "): " + last_lines(read_text(errors), 2));
  }
  std::string svg = read_text(output);
  if (svg.find("</svg>") == std::string::npos) {
    throw PlotError("gnuplot wrote no SVG for plot '" + plot.name +
                    "': " + last_lines(read_text(errors), 2));
  }
  return svg;
}

}  // namespace teamtask::report
