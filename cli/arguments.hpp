#pragma once
// Small helpers shared by the subcommands: the --network argument and
// number formatting for CSV files.

#include <charconv>
#include <string>

#include "instances/generate.hpp"

namespace teamtask::cli {

/// Applies "--network" text (full | line | ring | star | tree | range:R) to
/// `options`. Throws InputError on anything else.
void parse_network(const std::string& text, instances::GeneratorOptions& options);

/// Shortest text that reads back as exactly `v` (CSV cells).
inline std::string shortest_number(double v) {
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  return ec == std::errc{} ? std::string(buffer, end) : std::string("nan");
}

}  // namespace teamtask::cli
