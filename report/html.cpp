// report.html: one self-contained page (inline CSS, inline SVG, system
// fonts), so it opens offline and can be mailed as one file.

#include <sstream>

#include "report/format.hpp"
#include "report/report.hpp"

namespace teamtask::report {
namespace {

constexpr const char* kStyle = R"(
body { font-family: system-ui, -apple-system, "Segoe UI", Roboto, sans-serif; margin: 0;
       background: #f6f7f9; color: #1d2330; }
main { max-width: 1100px; margin: 0 auto; padding: 24px 32px 64px; background: #fff; }
h1 { font-size: 1.7em; margin: 0.2em 0 0.4em; }
h2 { font-size: 1.35em; margin-top: 2em; border-bottom: 2px solid #e3e6eb; padding-bottom: 4px; }
h3 { font-size: 1.08em; margin: 1.6em 0 0.3em; }
p.note, p.source { color: #4a5263; margin: 0.2em 0 0.6em; }
table { border-collapse: collapse; margin: 0.4em 0 1em; font-size: 0.92em; }
th, td { border: 1px solid #d8dce3; padding: 4px 9px; }
th { background: #eef1f5; text-align: left; }
td.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
tbody tr:nth-child(even) { background: #fafbfc; }
figure { margin: 0.6em 0 1.4em; }
figure svg { display: block; width: 100%; max-width: 900px; height: auto;
             border: 1px solid #e3e6eb; }
figcaption { color: #4a5263; font-size: 0.92em; margin-top: 4px; max-width: 900px; }
ul.omitted { color: #6b7384; }
)";

/// The <svg> element of a gnuplot document, ready to inline: XML prologue
/// dropped, the xlink namespace declaration dropped (HTML knows xlink:href),
/// every id prefixed with `prefix` so that the plots on a page do not share ids.
std::string inline_svg(const std::string& svg, const std::string& prefix,
                       const std::string& title) {
  const std::size_t start = svg.find("<svg");
  std::string out = svg.substr(start == std::string::npos ? 0 : start);
  const auto replace_all = [&out](const std::string& from, const std::string& to) {
    for (std::size_t pos = 0; (pos = out.find(from, pos)) != std::string::npos; pos += to.size()) {
      out.replace(pos, from.size(), to);
    }
  };
  replace_all(" xmlns:xlink=\"http://www.w3.org/1999/xlink\"", "");
  replace_all("\n xmlns:xlink=\"http://www.w3.org/1999/xlink\"", "");
  replace_all("id='", "id='" + prefix);
  replace_all("id=\"", "id=\"" + prefix);
  replace_all("href='#", "href='#" + prefix);
  replace_all("href=\"#", "href=\"#" + prefix);
  replace_all("url(#", "url(#" + prefix);
  replace_all("<title>Gnuplot</title>", "<title>" + html_escape(title) + "</title>");
  replace_all("<svg", "<svg role=\"img\" aria-label=\"" + html_escape(title) + "\"");
  return out;
}

void write_table(std::ostringstream& out, const Table& table) {
  out << "<h3>" << html_escape(table.title) << "</h3>\n";
  if (!table.note.empty()) out << "<p class=\"note\">" << html_escape(table.note) << "</p>\n";
  out << "<table>\n<thead><tr>";
  for (const std::string& h : table.header) out << "<th>" << html_escape(h) << "</th>";
  out << "</tr></thead>\n<tbody>\n";
  for (const auto& row : table.rows) {
    out << "<tr>";
    for (std::size_t c = 0; c < row.size(); ++c) {
      out << (table.numeric[c] ? "<td class=\"num\">" : "<td>") << html_escape(row[c]) << "</td>";
    }
    out << "</tr>\n";
  }
  out << "</tbody>\n</table>\n";
}

}  // namespace

std::string render_html(const ReportContent& content) {
  std::ostringstream out;
  out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
      << "<title>" << html_escape(content.title) << "</title>\n<style>" << kStyle
      << "</style>\n</head>\n<body>\n<main>\n<h1>" << html_escape(content.title) << "</h1>\n"
      << "<p class=\"source\">" << html_escape(content.source) << "</p>\n";
  std::size_t index = 0;
  for (const Section& section : content.sections) {
    out << "<section>\n<h2>" << html_escape(section.title) << "</h2>\n";
    if (!section.intro.empty()) out << "<p>" << html_escape(section.intro) << "</p>\n";
    for (const Table& table : section.tables) write_table(out, table);
    for (const RenderedPlot& plot : section.plots) {
      out << "<figure id=\"" << html_escape(plot.spec.name) << "\">\n<h3>"
          << html_escape(plot.spec.title) << "</h3>\n"
          << inline_svg(plot.svg, std::string("p").append(std::to_string(index++)).append("_"),
                        plot.spec.title)
          << "\n<figcaption>" << html_escape(plot.spec.caption) << "</figcaption>\n</figure>\n";
    }
    if (!section.omitted.empty()) {
      out << "<ul class=\"omitted\">\n";
      for (const std::string& note : section.omitted) {
        out << "<li>" << html_escape(note) << "</li>\n";
      }
      out << "</ul>\n";
    }
    out << "</section>\n";
  }
  out << "</main>\n</body>\n</html>\n";
  return out.str();
}

}  // namespace teamtask::report
