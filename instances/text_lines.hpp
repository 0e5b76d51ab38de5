#pragma once
// Internal: a whitespace-separated text file as numbered, tokenised lines,
// for the benchmark importers. Not part of the public API.

#include <string>
#include <vector>

namespace teamtask::instances::detail {

/// One non-blank line of a text file.
struct TextLine {
  int number = 0;                   ///< 1-based physical line number
  std::vector<std::string> tokens;  ///< whitespace-separated fields
};

/// The non-blank lines of `file` (LF or CRLF). Throws InputError
/// "<file>: cannot read: <reason>" when it cannot be read or is larger than
/// the input limit (io::max_input_bytes()).
std::vector<TextLine> read_lines(const std::string& file);

/// `token` as a finite number; nullopt-like failure reported by `ok = false`.
double parse_number(const std::string& token, bool& ok);

/// `token` as a non-negative integer that fits in int; `ok = false` otherwise.
int parse_count(const std::string& token, bool& ok);

/// The file name without folders and without its last extension ("c101").
std::string file_stem(const std::string& file);

/// `text` as a JSON string literal (quotes and backslashes escaped).
std::string json_string(const std::string& text);

}  // namespace teamtask::instances::detail
