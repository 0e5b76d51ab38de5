// libFuzzer target: the instance reader (io::parse_problem). Any input gives
// a Problem or one InputError; a Problem must survive a write/read round
// trip unchanged (docs/formats.md, "How teamtask writes instances").

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "io/json_io.hpp"
#include "model/error.hpp"
#include "tests/fuzz/fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::string written;
  try {
    const teamtask::Problem problem = teamtask::io::parse_problem(text, "fuzz.json");
    written = teamtask::io::problem_to_json(problem);
  } catch (const teamtask::InputError& e) {
    check_message(e);
    return 0;
  }
  // What teamtask wrote it must read back, and write identically again.
  try {
    const teamtask::Problem again = teamtask::io::parse_problem(written, "written.json");
    if (teamtask::io::problem_to_json(again) != written) std::abort();
  } catch (const teamtask::InputError&) {
    std::abort();
  }
  return 0;
}
