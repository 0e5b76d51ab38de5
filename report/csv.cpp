// CSV parsing with errors that name the file, line and column.

#include "report/csv.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "model/error.hpp"

namespace teamtask::report {
namespace {

std::vector<std::string> split_fields(std::string_view line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    if (comma == std::string_view::npos) {
      fields.emplace_back(line.substr(start));
      return fields;
    }
    fields.emplace_back(line.substr(start, comma - start));
    start = comma + 1;
  }
}

std::string quoted_list(const std::vector<std::string_view>& values) {
  std::string out;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) out += i + 1 == values.size() ? " or " : ", ";
    out.append("'").append(values[i]).append("'");
  }
  return out;
}

}  // namespace

CsvTable parse_csv(const std::string& text, const std::string& origin,
                   const std::vector<std::string_view>& required) {
  CsvTable table{.origin = origin};
  std::size_t line_number = 0;
  std::size_t pos = 0;
  bool have_header = false;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    std::string_view line(text.data() + pos, end - pos);
    pos = end + 1;
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (!have_header) {
      if (line.empty()) {
        throw InputError(origin + ":" + std::to_string(line_number) +
                         ": expected the header line, got an empty line");
      }
      table.header = split_fields(line);
      for (std::size_t i = 0; i < table.header.size(); ++i) {
        if (std::find(table.header.begin(), table.header.begin() + static_cast<long>(i),
                      table.header[i]) != table.header.begin() + static_cast<long>(i)) {
          throw InputError(origin + ":1: column '" + table.header[i] + "' appears twice");
        }
      }
      for (const std::string_view column : required) {
        if (std::find(table.header.begin(), table.header.end(), column) == table.header.end()) {
          throw InputError(origin + ":1: expected a column '" + std::string(column) +
                           "' in the header");
        }
      }
      have_header = true;
      continue;
    }
    if (line.empty()) continue;
    std::vector<std::string> fields = split_fields(line);
    if (fields.size() != table.header.size()) {
      throw InputError(origin + ":" + std::to_string(line_number) + ": expected " +
                       std::to_string(table.header.size()) + " comma-separated fields, got " +
                       std::to_string(fields.size()));
    }
    table.cells.push_back(std::move(fields));
    table.lines.push_back(line_number);
  }
  if (!have_header) throw InputError(origin + ": empty file, expected a header line");
  return table;
}

void CsvRow::fail(std::string_view column, const std::string& what) const {
  throw InputError(table_->origin + ":" + std::to_string(line()) + ": column '" +
                   std::string(column) + "': " + what);
}

bool CsvRow::has(std::string_view column) const {
  const auto& header = table_->header;
  return std::find(header.begin(), header.end(), column) != header.end();
}

const std::string& CsvRow::text(std::string_view column) const {
  const auto& header = table_->header;
  const auto it = std::find(header.begin(), header.end(), column);
  if (it == header.end()) {
    throw InputError(table_->origin + ":1: expected a column '" + std::string(column) +
                     "' in the header");
  }
  return table_->cells[index_][static_cast<std::size_t>(it - header.begin())];
}

const std::string& CsvRow::required_text(std::string_view column) const {
  const std::string& value = text(column);
  if (value.empty()) fail(column, "expected a value, got an empty field");
  return value;
}

std::optional<double> CsvRow::number(std::string_view column) const {
  const std::string& value = text(column);
  if (value.empty()) return std::nullopt;
  double result = 0.0;
  const char* first = value.data();
  const char* last = value.data() + value.size();
  if (*first == '+') ++first;
  const auto [ptr, ec] = std::from_chars(first, last, result);
  if (ec != std::errc() || ptr != last || !std::isfinite(result)) {
    fail(column, "expected a finite number, got '" + value + "'");
  }
  return result;
}

double CsvRow::required_number(std::string_view column) const {
  const std::optional<double> value = number(column);
  if (!value) fail(column, "expected a number, got an empty field");
  return *value;
}

std::optional<long long> CsvRow::count(std::string_view column) const {
  const std::string& value = text(column);
  if (value.empty()) return std::nullopt;
  long long result = 0;
  const auto [ptr, ec] = std::from_chars(value.data(), value.data() + value.size(), result);
  if (ec != std::errc() || ptr != value.data() + value.size() || result < 0) {
    fail(column, "expected a non-negative integer, got '" + value + "'");
  }
  return result;
}

long long CsvRow::required_count(std::string_view column) const {
  const std::optional<long long> value = count(column);
  if (!value) fail(column, "expected a non-negative integer, got an empty field");
  return *value;
}

const std::string& CsvRow::one_of(std::string_view column,
                                  const std::vector<std::string_view>& allowed) const {
  const std::string& value = text(column);
  if (std::find(allowed.begin(), allowed.end(), value) == allowed.end()) {
    fail(column, "expected " + quoted_list(allowed) + ", got '" + value + "'");
  }
  return value;
}

}  // namespace teamtask::report
