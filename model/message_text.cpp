#include "model/message_text.hpp"

#include <algorithm>
#include <cstdio>

namespace teamtask {
namespace {

bool plain_name(std::string_view key) {
  if (key.empty() || key.size() > kMessageTextLimit) return false;
  return std::all_of(key.begin(), key.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-';
  });
}

// Appends `c` as it appears inside a JSON string literal.
void append_escaped(std::string& out, char c) {
  switch (c) {
    case '"': out += "\\\""; return;
    case '\\': out += "\\\\"; return;
    case '\n': out += "\\n"; return;
    case '\r': out += "\\r"; return;
    case '\t': out += "\\t"; return;
    default: break;
  }
  const auto byte = static_cast<unsigned char>(c);
  if (byte < 0x20 || byte == 0x7f) {
    char code[8];
    std::snprintf(code, sizeof code, "\\u%04x", static_cast<unsigned>(byte));
    out += code;
    return;
  }
  out += c;
}

}  // namespace

std::string quoted_for_message(std::string_view text) {
  std::size_t keep = std::min(text.size(), kMessageTextLimit);
  // Never cut a UTF-8 sequence: back up to the start of the character.
  if (keep < text.size()) {
    while (keep > 0 && (static_cast<unsigned char>(text[keep]) & 0xC0) == 0x80) --keep;
  }
  std::string out = "\"";
  for (std::size_t k = 0; k < keep; ++k) append_escaped(out, text[k]);
  if (keep < text.size()) out += "...";
  out += '"';
  return out;
}

std::string member_path(std::string_view parent, std::string_view key) {
  const bool root = parent.empty() || parent == "$";
  if (plain_name(key)) return root ? std::string(key) : std::string(parent) + "." + std::string(key);
  return (root ? std::string("$") : std::string(parent)) + "[" + quoted_for_message(key) + "]";
}

std::string number_for_message(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  std::string text = buffer;
  // "1e+09" -> "1e9", "1e-07" -> "1e-7".
  if (const auto e = text.find('e'); e != std::string::npos) {
    std::size_t digits = e + 1;
    std::string sign;
    if (digits < text.size() && (text[digits] == '+' || text[digits] == '-')) {
      if (text[digits] == '-') sign = "-";
      ++digits;
    }
    while (digits + 1 < text.size() && text[digits] == '0') ++digits;
    text = text.substr(0, e + 1) + sign + text.substr(digits);
  }
  return text;
}

}  // namespace teamtask
