// Report generation on a synthetic campaign folder written by the test: one
// <svg> per plot, nothing external in the HTML, and the Markdown tables show
// the mean gaps computed independently here.

#include "report/report.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "model/error.hpp"
#include "report/gnuplot.hpp"

namespace teamtask::report {
namespace {

// The method registry's order, as the CLI passes it (report/ does not depend on solvers/).
const MethodOrder kOrder = {"exact", "lp-bound", "assignment", "sga", "cbba", "cnp"};

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

bool have_gnuplot() { return std::system("gnuplot --version > /dev/null 2>&1") == 0; }

std::string slurp(const fs::path& file) {
  std::ifstream in(file);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t pos = 0; (pos = text.find(what, pos)) != std::string::npos; pos += what.size()) {
    ++n;
  }
  return n;
}

/// "12.34%" the way a reader would compute it: printf, not the report's code.
std::string percent(double gap) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f%%", gap * 100.0);
  return buffer;
}

/// A campaign folder with a synthetic results.csv (and scaling.csv), and the
/// mean gaps per method and per (family, method) computed while writing it.
class ReportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!have_gnuplot()) GTEST_SKIP() << "gnuplot not on PATH";
    std::string pattern = (fs::temp_directory_path() / "teamtask-report-test-XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }

  void write_results() {
    std::ofstream out(dir_ / "results.csv");
    out << "instance,family,agents,tasks,max_bundle,seed,fuel_model,network,diameter,method,"
           "options,status,objective,bound,reference,reference_kind,gap,runtime_s,rounds,"
           "messages,bytes,verified\n";
    const std::vector<std::pair<std::string, std::string>> methods = {{"sga", ""},
                                                                      {"cbba", ""},
                                                                      {"cbba", "bid_warping=1"},
                                                                      {"cnp", "subcontract=1"},
                                                                      {"exact", ""}};
    int k = 0;
    for (const std::string family : {"uniform", "clustered"}) {
      for (const int tasks : {5, 10, 20, 40}) {
        for (const int seed : {1, 2}) {
          const int agents = tasks / 5 + 1;
          const bool proved = tasks <= 10;  // exact proves optima on the small sizes
          const std::string instance =
              family + "-" + std::to_string(tasks) + "-" + std::to_string(seed);
          const double reference = 100.0 + tasks;
          for (std::size_t m = 0; m < methods.size(); ++m) {
            const auto& [method, options] = methods[m];
            const bool is_exact = method == "exact";
            if (is_exact && !proved) continue;
            const double gap = is_exact ? 0.0 : 0.01 * static_cast<double>((k++ % 7) + m);
            const double objective = reference * (1.0 - gap);
            const double runtime = 1e-4 * std::pow(tasks, 1.0 + 0.5 * static_cast<double>(m));
            const std::string label = options.empty() ? method : method + "[" + options + "]";
            gaps_[label].push_back(gap);
            family_gaps_[family + "/" + label].push_back(gap);
            char line[512];
            std::snprintf(line, sizeof line,
                          "%s,%s,%d,%d,3,%d,linear,line,%d,%s,%s,%s,%.12g,%s,%.12g,%s,%.12g,%.6g,"
                          "%s,%s,%s,yes\n",
                          instance.c_str(), family.c_str(), agents, tasks, seed,
                          std::max(1, agents - 1), method.c_str(), options.c_str(),
                          is_exact ? "optimal" : "converged", objective,
                          is_exact ? std::to_string(reference).c_str() : "", reference,
                          proved ? "optimum" : "bound", gap, runtime,
                          is_exact ? "" : std::to_string(2 + tasks / 5).c_str(),
                          is_exact ? "" : std::to_string(tasks * (3 + m)).c_str(),
                          is_exact ? "" : std::to_string(tasks * 100).c_str());
            out << line;
          }
        }
      }
    }
  }

  void write_scaling() {
    std::ofstream out(dir_ / "scaling.csv");
    out << "method,options,agents,tasks,max_bundle,threads,seed,runtime_s,peak_rss_kb,objective,"
           "status,rounds\n";
    for (const std::string method : {"sga", "cbba"}) {
      for (const int tasks : {10, 20, 40, 80}) {
        for (const int threads : {1, 2}) {
          const double t = 1e-5 * tasks * tasks / (threads == 1 ? 1.0 : 1.6);
          out << method << ",," << tasks / 5 << ',' << tasks << ",3," << threads << ",1," << t
              << ',' << 4000 + tasks * 10 << ",50,converged,7\n";
        }
      }
      // An L_t sweep at one size, far off the size trend: it must not bend the size fit.
      for (const int bundle : {1, 2, 5, 10}) {
        out << method << ",,8,40," << bundle << ",1,1," << 0.5 * bundle << ",9000,50,converged,\n";
      }
    }
  }

  double mean_of(const std::vector<double>& v) {
    double sum = 0.0;
    for (const double x : v) sum += x;
    return sum / static_cast<double>(v.size());
  }

  fs::path dir_;
  std::map<std::string, std::vector<double>> gaps_;         // method label -> gaps
  std::map<std::string, std::vector<double>> family_gaps_;  // "family/label" -> gaps
};

TEST_F(ReportTest, HtmlHasOneSvgPerPlotAndNothingExternal) {
  write_results();
  write_scaling();
  const ReportFiles files = write_report({.dir = dir_.string(), .title = "Synthetic", .method_order = kOrder});
  EXPECT_EQ(files.plots, 8u);  // 5 results plots + 3 scaling plots
  const std::string html = slurp(files.html);
  EXPECT_EQ(occurrences(html, "<svg"), files.plots);
  EXPECT_EQ(occurrences(html, "</svg>"), files.plots);
  EXPECT_EQ(files.svgs.size(), files.plots);
  for (const std::string& svg : files.svgs) EXPECT_TRUE(fs::is_regular_file(svg)) << svg;

  // The only URL allowed is the SVG namespace name (not fetched by browsers).
  std::string stripped = html;
  for (std::size_t pos;
       (pos = stripped.find("xmlns=\"http://www.w3.org/2000/svg\"")) != std::string::npos;) {
    stripped.erase(pos, 34);
  }
  EXPECT_EQ(stripped.find("http"), std::string::npos);
  EXPECT_EQ(stripped.find("<script"), std::string::npos);
  EXPECT_EQ(stripped.find("<link"), std::string::npos);
  EXPECT_EQ(stripped.find("@import"), std::string::npos);
  EXPECT_FALSE(std::regex_search(stripped, std::regex(R"(\ssrc\s*=)")));
  EXPECT_FALSE(std::regex_search(stripped, std::regex(R"(href\s*=\s*["'][^#])")));
  EXPECT_THAT(html, HasSubstr("<title>Synthetic</title>"));
  // No temporary file is left next to the outputs.
  for (const auto& entry : fs::directory_iterator(dir_)) {
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos);
  }
}

TEST_F(ReportTest, MarkdownShowsTheMeanGapsComputedFromTheRows) {
  write_results();
  const ReportFiles files = write_report({.dir = dir_.string(), .title = "", .method_order = kOrder});
  EXPECT_EQ(files.plots, 5u);
  const std::string md = slurp(files.markdown);
  for (const auto& [label, gaps] : gaps_) {
    double worst = gaps.front();
    for (const double g : gaps) worst = std::max(worst, g);
    // The summary row: "| label | rows | mean | worst |".
    const std::string row = "| " + label + " | " + std::to_string(gaps.size()) + " | " +
                            percent(mean_of(gaps)) + " | " + percent(worst) + " |";
    EXPECT_THAT(md, HasSubstr(row)) << label;
  }
  // The family table: "| family | cell | cell | ... |" in method display order.
  for (const std::string family : {"clustered", "uniform"}) {
    std::string row = "| " + family + " |";
    for (const std::string label :
         {"exact", "sga", "cbba", "cbba[bid_warping=1]", "cnp[subcontract=1]"}) {
      row += " " + percent(mean_of(family_gaps_[family + "/" + label])) + " |";
    }
    EXPECT_THAT(md, HasSubstr(row)) << family;
  }
  EXPECT_THAT(md, HasSubstr("![Gap per method and family](report_plots/gap_distribution.svg)"));
  EXPECT_THAT(md, HasSubstr("proved optimum"));
}

TEST_F(ReportTest, TablesStateWhichGapsAreAgainstOptimaAndWhichAgainstBounds) {
  write_results();
  const ReportFiles files = write_report({.dir = dir_.string(), .title = "", .method_order = kOrder});
  const std::string md = slurp(files.markdown);
  // Per family: sizes 5 and 10 (2 seeds each) have optima, 20 and 40 bounds.
  EXPECT_THAT(md, HasSubstr("| uniform | 8 | 4 | 4 | 0 |"));
  // sga: 8 of its 16 gaps are against optima, 8 against bounds.
  EXPECT_THAT(md, HasSubstr("| sga | 16 | "));
  EXPECT_THAT(md, HasSubstr(" | 8 / 8 | "));
}

TEST_F(ReportTest, ScalingOnlyFolderGivesTheScalingSectionAndItsPlots) {
  // The folder `teamtask bench scaling --out DIR` writes: scaling.csv alone.
  write_scaling();
  const ReportFiles files = write_report({.dir = dir_.string(), .title = ""});
  EXPECT_FALSE(files.has_results);
  EXPECT_EQ(files.plots, 3u);
  const std::string html = slurp(files.html);
  EXPECT_EQ(occurrences(html, "<svg"), 3u);
  const std::string md = slurp(files.markdown);
  EXPECT_THAT(md, HasSubstr("## Scaling"));
  EXPECT_THAT(md, Not(HasSubstr("## Results")));
  EXPECT_THAT(md, HasSubstr((dir_ / "scaling.csv").string()));
}

TEST_F(ReportTest, MissingResultsAndScalingIsAnInputErrorNamingBothFiles) {
  try {
    write_report({.dir = dir_.string(), .title = "", .method_order = kOrder});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr((dir_ / "results.csv").string()));
    EXPECT_THAT(e.what(), HasSubstr((dir_ / "scaling.csv").string()));
    EXPECT_THAT(e.what(), HasSubstr("not found"));
  }
  EXPECT_FALSE(fs::exists(dir_ / "report.html"));
}

TEST_F(ReportTest, MalformedResultsWritesNothing) {
  std::ofstream(dir_ / "results.csv") << "instance,family\nx,y\n";
  EXPECT_THROW(write_report({.dir = dir_.string(), .title = "", .method_order = kOrder}), InputError);
  EXPECT_FALSE(fs::exists(dir_ / "report.html"));
  EXPECT_FALSE(fs::exists(dir_ / "report.md"));
}

TEST(Scaling, SizeFitUsesTheModalBundleAndSpeedUpPairsRuns) {
  std::vector<ScalingRow> rows;
  for (const long long tasks : {10, 20, 40, 80}) {
    for (const long long threads : {1, 2}) {
      const double t = 1e-6 * static_cast<double>(tasks * tasks) / static_cast<double>(threads);
      rows.push_back({.key = {.method = "cbba"},
                      .agents = tasks,
                      .tasks = tasks,
                      .max_bundle = 4,
                      .threads = threads,
                      .seed = "1",
                      .runtime_s = t,
                      .peak_rss_kb = 1000.0 * static_cast<double>(tasks)});
    }
  }
  for (const long long bundle : {1, 8}) {  // L_t sweep at N_a = N_t = 40: off the trend
    rows.push_back({.key = {.method = "cbba"},
                    .agents = 40,
                    .tasks = 40,
                    .max_bundle = bundle,
                    .threads = 1,
                    .seed = "1",
                    .runtime_s = 100.0});
  }
  EXPECT_EQ(size_bundle(rows, {.method = "cbba"}), 4);
  const std::vector<ScalingSummary> summary = summarise_scaling(rows, {});
  ASSERT_EQ(summary.size(), 2u);
  EXPECT_EQ(summary[0].threads, 1);
  EXPECT_EQ(summary[0].runs, 6u);
  EXPECT_NEAR(summary[0].runtime_fit->b, 1.0, 1e-9);  // t ~ N_t^2 = (N_a N_t)^1
  EXPECT_NEAR(summary[0].memory_fit->b, 0.5, 1e-9);
  EXPECT_FALSE(summary[0].median_speedup.has_value());
  EXPECT_NEAR(*summary[1].median_speedup, 2.0, 1e-9);
  EXPECT_EQ(summary[1].speedup_pairs, 4u);
}

TEST(Gnuplot, MissingGnuplotIsAPlotErrorNamingIt) {
  const char* old = std::getenv("PATH");
  const std::string saved = old != nullptr ? old : "";
  ::setenv("PATH", "/nonexistent", 1);
  try {
    render_svg({.name = "p", .script = "plot x\n"});
    ::setenv("PATH", saved.c_str(), 1);
    FAIL() << "no error";
  } catch (const PlotError& e) {
    ::setenv("PATH", saved.c_str(), 1);
    EXPECT_THAT(e.what(), HasSubstr("gnuplot"));
    EXPECT_THAT(e.what(), HasSubstr("install"));
  }
}

TEST(Gnuplot, BrokenScriptIsAPlotErrorWithGnuplotsMessage) {
  if (!have_gnuplot()) GTEST_SKIP() << "gnuplot not on PATH";
  try {
    render_svg({.name = "broken", .script = "plot 'missing.dat' using 1:2\n"});
    FAIL() << "no error";
  } catch (const PlotError& e) {
    EXPECT_THAT(e.what(), HasSubstr("gnuplot failed on plot 'broken'"));
    EXPECT_THAT(e.what(), HasSubstr("missing.dat"));
  }
}

TEST(Gnuplot, RendersAnSvgDocument) {
  if (!have_gnuplot()) GTEST_SKIP() << "gnuplot not on PATH";
  const std::string svg = render_svg({.name = "line",
                                      .script = "plot 'd.dat' using 1:2 with lines title " +
                                                gnuplot_quote("a_b \"q\"") + " noenhanced\n",
                                      .data = {{"d.dat", "1 1\n2 4\n"}}});
  EXPECT_THAT(svg, HasSubstr("<svg"));
  EXPECT_THAT(svg, HasSubstr("<text>a_b \"q\"</text>"));  // noenhanced: '_' as typed
}

}  // namespace
}  // namespace teamtask::report
