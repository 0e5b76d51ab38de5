#pragma once
// The gnuplot driver: a plot is a gnuplot script plus its data files; the
// driver writes them to a fresh temporary folder, runs `gnuplot` there with
// the SVG terminal and returns the SVG text.

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace teamtask::report {

/// gnuplot is missing or failed on a script. The message names gnuplot, the
/// plot and (on failure) the first lines gnuplot wrote to stderr.
class PlotError : public std::runtime_error {
 public:
  explicit PlotError(const std::string& what) : std::runtime_error(what) {}
};

/// One plot to render.
struct PlotSpec {
  std::string name;     ///< file-name-safe identifier, e.g. "gap_by_method"
  std::string title;    ///< caption shown in the report
  std::string caption;  ///< one or two sentences on what the plot shows
  /// gnuplot commands after the terminal and output lines; data files are
  /// referred to by their bare names (the script runs in their folder).
  std::string script;
  std::vector<std::pair<std::string, std::string>> data;  ///< (file name, content)
};

/// The terminal line every plot uses (800x500 SVG, white background).
inline constexpr const char* kSvgTerminal =
    "set terminal svg size 800,500 dynamic enhanced font 'sans,11' background rgb 'white'";

/// Renders `plot` with the `gnuplot` found on PATH and returns the SVG
/// document. Leaves no temporary file behind. Throws PlotError when gnuplot
/// cannot be started, exits non-zero or writes no SVG.
std::string render_svg(const PlotSpec& plot);

/// `text` as a double-quoted gnuplot string literal (backslash and quote
/// escaped); use with `noenhanced` so that '_' and '^' are shown as typed.
std::string gnuplot_quote(const std::string& text);

}  // namespace teamtask::report
