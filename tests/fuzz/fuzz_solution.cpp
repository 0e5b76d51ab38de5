// libFuzzer target: the solution reader (io::parse_solution). Any input gives
// a SolutionRecord or one InputError; a record must survive a write/read
// round trip (written identically the second time).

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
    written = teamtask::io::solution_to_json(teamtask::io::parse_solution(text, "fuzz.json"));
  } catch (const teamtask::InputError& e) {
    check_message(e);
    return 0;
  }
  try {
    const std::string again =
        teamtask::io::solution_to_json(teamtask::io::parse_solution(written, "written.json"));
    if (again != written) std::abort();
  } catch (const teamtask::InputError&) {
    std::abort();
  }
  return 0;
}
