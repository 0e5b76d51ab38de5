#pragma once
// Text taken from an input file, made safe to print in a one-line message
// (docs/formats.md, "Errors"): a key or string is escaped (quotes, backslash
// and control characters as in JSON) and truncated, so a key holding a
// newline cannot break the line and a 10 MB key is not echoed back whole.

#include <cstddef>
#include <string>
#include <string_view>

namespace teamtask {

/// Longest part of a file's string that a message repeats, in bytes (cut at a
/// UTF-8 character boundary and followed by "...").
inline constexpr std::size_t kMessageTextLimit = 64;

/// `text` as a double-quoted JSON string literal, escaped, at most
/// kMessageTextLimit bytes of it kept: "\"a\\nb\"", "\"xxxx...\"".
std::string quoted_for_message(std::string_view text);

/// The JSON path of member `key` of the value at `parent` ("$" or empty: the
/// document): "parent.key" when `key` is a plain name (letters, digits, '_',
/// '-', at most kMessageTextLimit bytes), otherwise parent["escaped key"].
std::string member_path(std::string_view parent, std::string_view key);

/// `v` with up to 6 significant digits and a compact exponent: "1e9",
/// "-2.5e-7", "1e25", "300", for limits and offending numbers in messages.
std::string number_for_message(double v);

}  // namespace teamtask
