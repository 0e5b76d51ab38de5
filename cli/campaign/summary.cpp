#include "cli/campaign/summary.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <sstream>
#include <vector>

namespace teamtask::cli::campaign {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

struct Group {
  std::vector<double> gaps;
  std::vector<double> runtimes;
  int rows = 0;
  int verified = 0;
  int against_optimum = 0;
};

}  // namespace

std::string summary_table(const std::string& results_csv) {
  std::istringstream in(results_csv);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split(line);
  auto column = [&](const char* name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  const std::size_t c_method = column("method"), c_options = column("options"),
                    c_gap = column("gap"), c_time = column("runtime_s"),
                    c_verified = column("verified"), c_kind = column("reference_kind");
  std::map<std::string, Group> groups;
  std::vector<std::string> order;
  while (std::getline(in, line)) {
    const std::vector<std::string> f = split(line);
    if (f.size() < header.size()) continue;
    const std::string label = f[c_method] + (f[c_options].empty() ? "" : "[" + f[c_options] + "]");
    if (!groups.contains(label)) order.push_back(label);
    Group& g = groups[label];
    ++g.rows;
    g.verified += f[c_verified] == "yes" ? 1 : 0;
    if (!f[c_gap].empty()) {
      g.gaps.push_back(std::stod(f[c_gap]));
      g.against_optimum += f[c_kind] == "optimum" ? 1 : 0;
    }
    g.runtimes.push_back(std::stod(f[c_time]));
  }
  std::string out;
  char row[256];
  std::snprintf(row, sizeof row, "%-34s %5s %10s %10s %8s %13s %9s\n", "method", "rows",
                "mean gap", "worst gap", "vs opt", "median time", "verified");
  out += row;
  for (const std::string& label : order) {
    Group& g = groups[label];
    std::sort(g.runtimes.begin(), g.runtimes.end());
    const double median = g.runtimes.empty() ? 0.0 : g.runtimes[g.runtimes.size() / 2];
    double mean = 0.0, worst = 0.0;
    for (const double gap : g.gaps) {
      mean += gap;
      worst = std::max(worst, gap);
    }
    if (!g.gaps.empty()) mean /= static_cast<double>(g.gaps.size());
    char mean_text[32] = "-", worst_text[32] = "-";
    if (!g.gaps.empty()) {
      std::snprintf(mean_text, sizeof mean_text, "%.2f%%", 100 * mean);
      std::snprintf(worst_text, sizeof worst_text, "%.2f%%", 100 * worst);
    }
    char vs[32], time[32], ver[32];
    std::snprintf(vs, sizeof vs, "%d/%zu", g.against_optimum, g.gaps.size());
    std::snprintf(time, sizeof time, "%.3g s", median);
    std::snprintf(ver, sizeof ver, "%d/%d", g.verified, g.rows);
    std::snprintf(row, sizeof row, "%-34s %5d %10s %10s %8s %13s %9s\n", label.c_str(), g.rows,
                  mean_text, worst_text, vs, time, ver);
    out += row;
  }
  return out;
}

}  // namespace teamtask::cli::campaign
