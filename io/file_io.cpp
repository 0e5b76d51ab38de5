// Whole-file reading and atomic writing (docs/spec.md §1: "nothing is half-written").

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <cstdio>
#include <string>
#include <system_error>

#include "io/json_io.hpp"
#include "model/error.hpp"
#include "model/message_text.hpp"

namespace teamtask::io {
namespace {

std::string error_text(int err) { return std::generic_category().message(err); }

// errno after a failed call, never 0 (a short fwrite need not set it).
int last_error() { return errno != 0 ? errno : EIO; }

[[noreturn]] void fail_write(const std::string& file, int err) {
  throw InputError(file + ": cannot write: " + error_text(err));
}

// Best effort: make the rename itself durable. Failure here loses nothing.
void sync_directory_of(const std::string& file) {
  const auto slash = file.rfind('/');
  const std::string dir =
      slash == std::string::npos ? "." : (slash == 0 ? "/" : file.substr(0, slash));
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  (void)::fsync(fd);
  (void)::close(fd);
}

}  // namespace

void write_file_atomic(const std::string& file, const std::string& content) {
  const std::string tmp = file + ".tmp." + std::to_string(::getpid());
  std::FILE* out = std::fopen(tmp.c_str(), "wb");
  if (out == nullptr) fail_write(file, errno);
  int err = 0;
  errno = 0;
  if (std::fwrite(content.data(), 1, content.size(), out) != content.size()) err = last_error();
  if (err == 0 && std::fflush(out) != 0) err = last_error();
  if (err == 0 && ::fsync(::fileno(out)) != 0) err = last_error();
  if (std::fclose(out) != 0 && err == 0) err = last_error();
  if (err == 0 && std::rename(tmp.c_str(), file.c_str()) != 0) err = last_error();
  if (err != 0) {
    (void)std::remove(tmp.c_str());
    fail_write(file, err);
  }
  sync_directory_of(file);
}

std::size_t max_input_bytes() {
  const char* text = std::getenv("TEAMTASK_MAX_INPUT_BYTES");
  if (text == nullptr || *text == '\0') return kDefaultMaxInputBytes;
  std::size_t value = 0;
  const char* end = text + std::strlen(text);
  const auto [stop, ec] = std::from_chars(text, end, value);
  if (ec != std::errc{} || stop != end || value == 0) {
    throw InputError(std::string("TEAMTASK_MAX_INPUT_BYTES: expected a byte count >= 1, got ") +
                     quoted_for_message(text));
  }
  return value;
}

std::string read_file(const std::string& file) {
  const std::size_t limit = max_input_bytes();
  const auto too_large = [&] {
    return InputError(file + ": cannot read: expected at most " + std::to_string(limit) +
                      " bytes (TEAMTASK_MAX_INPUT_BYTES), got more");
  };
  std::FILE* in = std::fopen(file.c_str(), "rb");
  if (in == nullptr) throw InputError(file + ": cannot read: " + error_text(errno));
  // A regular file's size is known up front; pipes and devices (/dev/zero)
  // are read until the limit is passed.
  struct stat info {};
  if (::fstat(::fileno(in), &info) == 0 && S_ISREG(info.st_mode) &&
      static_cast<std::uintmax_t>(info.st_size) > limit) {
    std::fclose(in);
    throw too_large();
  }
  std::string content;
  char buffer[1 << 16];
  std::size_t n = 0;
  errno = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, in)) > 0) {
    if (n > limit - std::min(limit, content.size())) {
      std::fclose(in);
      throw too_large();
    }
    content.append(buffer, n);
  }
  const int err = std::ferror(in) != 0 ? last_error() : 0;
  std::fclose(in);
  if (err != 0) throw InputError(file + ": cannot read: " + error_text(err));
  return content;
}

}  // namespace teamtask::io
