#pragma once
// Number and text formatting shared by the Markdown and HTML writers, so that
// both show exactly the same digits.

#include <optional>
#include <string>

namespace teamtask::report {

/// The dash shown for "no value".
inline constexpr const char* kNoValue = "–";

/// A gap (a fraction) as a percentage with two decimals, "1.23%"; kNoValue
/// for nullopt.
std::string format_gap(std::optional<double> gap);
/// Seconds with three significant digits, "0.00123 s"; kNoValue for nullopt.
std::string format_seconds(std::optional<double> seconds);
/// A plain number with `digits` significant digits ("%.*g"); kNoValue for nullopt.
std::string format_number(std::optional<double> value, int digits = 3);
/// "%.10g", for gnuplot data files.
std::string data_number(double value);
/// `text` with &, <, >, " and ' replaced by entities.
std::string html_escape(const std::string& text);
/// `text` with '|' escaped for a Markdown table cell.
std::string md_cell(const std::string& text);

}  // namespace teamtask::report
