#pragma once
// Plain comma-separated tables (no quoting: the campaign never writes a field
// with a comma). Lines are counted from 1, the header being line 1.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace teamtask::report {

/// A parsed table: the header names and the data lines (blank lines skipped).
struct CsvTable {
  std::string origin;                           ///< file name used in messages
  std::vector<std::string> header;              ///< column names, in file order
  std::vector<std::vector<std::string>> cells;  ///< per data line, one field per column
  std::vector<std::size_t> lines;               ///< per data line, its 1-based line number
};

/// Parses CSV text. Every column of `required` must be in the header, and
/// every data line must have as many fields as the header. Throws InputError
/// "<origin>:<line>: <what>" otherwise, also for a text without a header.
CsvTable parse_csv(const std::string& text, const std::string& origin,
                   const std::vector<std::string_view>& required);

/// Typed access to one data line of a table; every error names the file, the
/// line and the column. The table must outlive the view.
class CsvRow {
 public:
  CsvRow(const CsvTable& table, std::size_t index) : table_(&table), index_(index) {}

  std::size_t line() const { return table_->lines[index_]; }
  /// Does the table have this column (for optional columns)?
  bool has(std::string_view column) const;
  /// The raw text of `column` (possibly empty). Throws InputError when the
  /// table has no such column.
  const std::string& text(std::string_view column) const;
  /// A field that must not be empty. Throws InputError.
  const std::string& required_text(std::string_view column) const;
  /// The finite number in `column` (plain decimal or scientific), nullopt when
  /// the field is empty. Throws InputError for anything else.
  std::optional<double> number(std::string_view column) const;
  /// A number that must be present. Throws InputError.
  double required_number(std::string_view column) const;
  /// A non-negative integer, nullopt when empty. Throws InputError otherwise.
  std::optional<long long> count(std::string_view column) const;
  /// A non-negative integer that must be present. Throws InputError.
  long long required_count(std::string_view column) const;
  /// `text(column)` when it is one of `allowed`. Throws InputError listing them.
  const std::string& one_of(std::string_view column,
                            const std::vector<std::string_view>& allowed) const;
  /// Throws InputError "<file>:<line>: column '<column>': <what>".
  [[noreturn]] void fail(std::string_view column, const std::string& what) const;

 private:
  const CsvTable* table_;  ///< the table the line belongs to
  std::size_t index_;      ///< index into table_->cells
};

}  // namespace teamtask::report
