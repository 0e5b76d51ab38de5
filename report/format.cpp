// Formatting helpers.

#include "report/format.hpp"

#include <cstdio>

namespace teamtask::report {
namespace {

std::string printf_number(const char* format, int digits, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, digits, value);
  return buffer;
}

}  // namespace

std::string format_gap(std::optional<double> gap) {
  if (!gap) return kNoValue;
  return printf_number("%.*f", 2, *gap * 100.0) + "%";
}

std::string format_seconds(std::optional<double> seconds) {
  if (!seconds) return kNoValue;
  return printf_number("%.*g", 3, *seconds) + " s";
}

std::string format_number(std::optional<double> value, int digits) {
  if (!value) return kNoValue;
  return printf_number("%.*g", digits, *value);
}

std::string data_number(double value) { return printf_number("%.*g", 10, value); }

std::string html_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string md_cell(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

}  // namespace teamtask::report
