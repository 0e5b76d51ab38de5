// `teamtask report DIR [--title T]`: report.md and a self-contained
// report.html from DIR/results.csv (and DIR/scaling.csv), plus a compact
// summary table on stdout.

#include <cstdio>
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "model/error.hpp"
#include "report/format.hpp"
#include "report/report.hpp"

namespace teamtask::cli {
namespace {

struct ReportArgs {
  std::string dir;
  std::string title;
};

void print_summary(const report::ReportFiles& files) {
  std::cout << "report: " << files.html << "\n        " << files.markdown << "\n";
  std::size_t width = 6;
  for (const report::MethodSummary& m : files.summary.methods) {
    width = std::max(width, m.key.label().size());
  }
  char line[512];
  std::snprintf(line, sizeof line, "%-*s %6s %10s %10s %13s\n", static_cast<int>(width),
                "method", "rows", "mean gap", "worst gap", "median time");
  std::cout << line;
  for (const report::MethodSummary& m : files.summary.methods) {
    std::snprintf(line, sizeof line, "%-*s %6zu %10s %10s %13s\n", static_cast<int>(width),
                  m.key.label().c_str(), m.rows, report::format_gap(m.mean_gap).c_str(),
                  report::format_gap(m.worst_gap).c_str(),
                  report::format_seconds(m.median_runtime).c_str());
    std::cout << line;
  }
}

void run_report(const ReportArgs& args) {
  try {
    print_summary(report::write_report({.dir = args.dir, .title = args.title}));
  } catch (const report::PlotError& e) {
    // The environment lacks a working gnuplot: a usage problem, exit 2.
    throw UnsupportedError(std::string("report: ") + e.what());
  }
}

}  // namespace

void add_report(CLI::App& app) {
  auto args = std::make_shared<ReportArgs>();
  CLI::App* cmd = app.add_subcommand(
      "report", "Write DIR/report.md and a self-contained DIR/report.html from DIR/results.csv");
  cmd->add_option("dir", args->dir, "Campaign folder holding results.csv (and scaling.csv)")
      ->required();
  cmd->add_option("--title", args->title, "Report title (default: 'teamtask report: <dir>')");
  cmd->callback([args] { run_report(*args); });
}

}  // namespace teamtask::cli
