#include <array>
#include <charconv>

#include "verify/detail.hpp"

namespace teamtask::verify::detail {

std::string num(double v) {
  std::array<char, 64> buf{};
  const auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  if (ec != std::errc{}) return "?";  // unreachable: 64 chars hold any double
  return {buf.data(), end};
}

std::string subject(int agent_id) { return "agent " + std::to_string(agent_id); }

std::string subject(int agent_id, int task_id, std::size_t position) {
  return subject(agent_id) + ", task " + std::to_string(task_id) + " (position " +
         std::to_string(position) + ")";
}

std::string time_tolerance() { return " (tolerance " + num(kTimeTolerance) + ")"; }

}  // namespace teamtask::verify::detail
