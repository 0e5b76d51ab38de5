#pragma once
// Small helpers shared by the subcommands: the --network argument and
// number formatting for CSV files.

#include <CLI/CLI.hpp>
#include <charconv>
#include <cstdint>
#include <string>

#include "instances/generate.hpp"
#include "model/error.hpp"

namespace teamtask::cli {

/// Applies "--network" text (full | line | ring | star | tree | range:R) to
/// `options`. Throws InputError on anything else.
void parse_network(const std::string& text, instances::GeneratorOptions& options);

/// A CLI11 transform (add with ->transform(), not ->check(), which may not
/// rewrite the text) for an integer option: the value must be a decimal integer
/// (digits, a leading '-' only for negative values, no '+', spaces, base
/// prefixes or fraction) within [lo, hi]; otherwise the option fails with
/// "expected an integer between lo and hi, got 'text'" (exit 2). The text is
/// rewritten without leading zeros, so CLI11 never reads "010" as octal.
/// CLI11's own conversion accepts "-1" for an unsigned option and clamps
/// 2^64 + 1: every integer option of the CLI goes through this check.
CLI::Validator integer_in(long long lo, long long hi);
/// The same for unsigned 64-bit options (seeds): 0 .. hi.
CLI::Validator unsigned_in(std::uint64_t hi);
/// Most worker threads (--threads) and concurrent jobs (campaign --jobs).
inline constexpr int kMaxThreads = 256;

/// A method's or the checker's refusal of an instance as a reading error of
/// `file`: "<file>: <JSON path>: <reason>" (docs/formats.md, exit 2).
inline InputError refusal(const std::string& file, const UnsupportedError& e) {
  return InputError(file + ": " + (e.path().empty() ? "" : e.path() + ": ") + e.what());
}

/// Shortest text that reads back as exactly `v` (CSV cells).
inline std::string shortest_number(double v) {
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  return ec == std::errc{} ? std::string(buffer, end) : std::string("nan");
}

}  // namespace teamtask::cli
