// report.md: the tables as GitHub-flavoured Markdown, the plots as links to
// the standalone SVG files.

#include <sstream>

#include "report/format.hpp"
#include "report/report.hpp"

namespace teamtask::report {
namespace {

void write_table(std::ostringstream& out, const Table& table) {
  out << "### " << table.title << "\n\n";
  if (!table.note.empty()) out << table.note << "\n\n";
  out << "|";
  for (const std::string& h : table.header) out << ' ' << md_cell(h) << " |";
  out << "\n|";
  for (std::size_t c = 0; c < table.header.size(); ++c) {
    out << (table.numeric[c] ? " ---: |" : " --- |");
  }
  out << "\n";
  for (const auto& row : table.rows) {
    out << "|";
    for (const std::string& cell : row) out << ' ' << md_cell(cell) << " |";
    out << "\n";
  }
  out << "\n";
}

}  // namespace

std::string render_markdown(const ReportContent& content, const std::string& plot_dir) {
  std::ostringstream out;
  out << "# " << content.title << "\n\n" << content.source << "\n\n";
  for (const Section& section : content.sections) {
    out << "## " << section.title << "\n\n";
    if (!section.intro.empty()) out << section.intro << "\n\n";
    for (const Table& table : section.tables) write_table(out, table);
    for (const RenderedPlot& plot : section.plots) {
      out << "### " << plot.spec.title << "\n\n"
          << "![" << plot.spec.title << "](" << plot_dir << "/" << plot.spec.name << ".svg)\n\n"
          << plot.spec.caption << "\n\n";
    }
    for (const std::string& note : section.omitted) out << "- " << note << "\n";
    if (!section.omitted.empty()) out << "\n";
  }
  return out.str();
}

}  // namespace teamtask::report
