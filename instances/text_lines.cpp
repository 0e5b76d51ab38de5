#include "instances/text_lines.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "io/json_io.hpp"
#include "model/error.hpp"

namespace teamtask::instances::detail {

std::vector<TextLine> read_lines(const std::string& file) {
  std::istringstream in(io::read_file(file));  // bounded by the input limit
  std::vector<TextLine> lines;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    std::istringstream fields(line);  // whitespace includes the CR of CRLF files
    TextLine out{.number = number, .tokens = {}};
    std::string token;
    while (fields >> token) out.tokens.push_back(token);
    if (!out.tokens.empty()) lines.push_back(std::move(out));
  }
  return lines;
}

double parse_number(const std::string& token, bool& ok) {
  // strtod under the "C" locale the program runs in (we never call setlocale).
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(token.c_str(), &end);
  ok = end != token.c_str() && *end == '\0' && errno != ERANGE && std::isfinite(v);
  return ok ? v : 0.0;
}

int parse_count(const std::string& token, bool& ok) {
  const double v = parse_number(token, ok);
  ok = ok && v >= 0.0 && v <= 2147483647.0 && v == std::floor(v);
  return ok ? static_cast<int>(v) : 0;
}

std::string file_stem(const std::string& file) {
  const std::size_t slash = file.find_last_of("/\\");
  std::string name = slash == std::string::npos ? file : file.substr(slash + 1);
  const std::size_t dot = name.find_last_of('.');
  if (dot != std::string::npos && dot > 0) name.erase(dot);
  return name;
}

std::string json_string(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out + "\"";
}

}  // namespace teamtask::instances::detail
