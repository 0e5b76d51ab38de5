// libFuzzer target: a benchmark importer (OPTW/TOPTW when built with
// TEAMTASK_FUZZ_TOPTW, TOP otherwise). The importers read files, so each
// input is written to a private temporary file first. Any input gives a
// Problem or one InputError.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "instances/import.hpp"
#include "model/error.hpp"
#include "tests/fuzz/fuzz_check.hpp"

namespace {

// One file per process, rewritten for every input; named like a Solomon
// benchmark so the TOPTW importer picks its 1-decimal convention.
const std::string& scratch_file() {
  static const std::string file = [] {
    const char* dir = std::getenv("TMPDIR");
    return std::string(dir != nullptr && *dir != '\0' ? dir : "/tmp") + "/teamtask-fuzz-" +
           std::to_string(::getpid()) + "-c101.txt";
  }();
  static const bool cleanup = std::atexit([] { (void)std::remove(scratch_file().c_str()); }) == 0;
  (void)cleanup;
  return file;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& file = scratch_file();
  std::FILE* out = std::fopen(file.c_str(), "wb");
  if (out == nullptr) std::abort();
  if (size > 0 && std::fwrite(data, 1, size, out) != size) std::abort();
  if (std::fclose(out) != 0) std::abort();
  // A few vehicles from the command line; for TOP also 0, the file's own P.
#ifdef TEAMTASK_FUZZ_TOPTW
  const int vehicles = size > 0 ? 1 + data[0] % 3 : 1;
#else
  const int vehicles = size > 0 ? data[0] % 4 : 1;
#endif
  try {
#ifdef TEAMTASK_FUZZ_TOPTW
    (void)teamtask::instances::import_toptw(file, vehicles);
#else
    (void)teamtask::instances::import_top(file, vehicles);
#endif
  } catch (const teamtask::InputError& e) {
    check_message(e);
  }
  return 0;
}
