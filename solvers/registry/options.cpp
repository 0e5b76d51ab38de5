// Option values of the registered methods (solvers/method.hpp): strict
// parsing, one message form "--NAME: expected ..., got 'TEXT'".

#include <charconv>
#include <cmath>
#include <limits>
#include <optional>

#include "model/message_text.hpp"
#include "scoring/path_score.hpp"
#include "scoring/retime_plans.hpp"
#include "solvers/method.hpp"

namespace teamtask::methods {
namespace {

[[noreturn]] void bad(const std::string& name, const std::string& expected, const std::string& text) {
  throw InputError("--" + name + ": expected " + expected + ", got " + quoted_for_message(text));
}

/// `text` as '-'? digits (nothing else: no '+', spaces, base prefixes or fraction).
struct Decimal {
  bool negative = false;
  std::uint64_t magnitude = 0;
};
std::optional<Decimal> parse_decimal(const std::string& text) {
  Decimal d;
  std::size_t k = 0;
  if (k < text.size() && text[k] == '-') {
    d.negative = true;
    ++k;
  }
  if (k == text.size()) return std::nullopt;
  for (std::size_t i = k; i < text.size(); ++i) {
    if (text[i] < '0' || text[i] > '9') return std::nullopt;
  }
  const char* last = text.data() + text.size();
  const auto [stop, ec] = std::from_chars(text.data() + k, last, d.magnitude);
  if (ec != std::errc{} || stop != last) return std::nullopt;
  return d;
}

}  // namespace

namespace parse {

bool flag(const std::string& name, const std::string& text) {
  if (text == "true" || text == "1") return true;
  if (text == "false" || text == "0") return false;
  bad(name, "true or false (a flag)", text);
}

long long integer(const std::string& name, const std::string& text, long long lo, long long hi) {
  const auto d = parse_decimal(text);
  bool ok = d.has_value();
  long long value = 0;
  if (ok && d->negative) {
    const auto limit = static_cast<std::uint64_t>(std::numeric_limits<long long>::max()) + 1;
    ok = d->magnitude <= limit;
    if (ok) {
      value = d->magnitude == limit ? std::numeric_limits<long long>::min()
                                    : -static_cast<long long>(d->magnitude);
    }
  } else if (ok) {
    ok = d->magnitude <= static_cast<std::uint64_t>(std::numeric_limits<long long>::max());
    if (ok) value = static_cast<long long>(d->magnitude);
  }
  if (!ok || value < lo || value > hi) {
    bad(name, "an integer between " + std::to_string(lo) + " and " + std::to_string(hi), text);
  }
  return value;
}

std::uint64_t unsigned64(const std::string& name, const std::string& text) {
  const auto d = parse_decimal(text);
  // "-0" is 0; any other negative value is refused, not wrapped.
  if (!d || (d->negative && d->magnitude != 0)) {
    bad(name,
        "an integer between 0 and " + std::to_string(std::numeric_limits<std::uint64_t>::max()),
        text);
  }
  return d->magnitude;
}

double number(const std::string& name, const std::string& text, double lo, double hi, bool lo_open,
              bool hi_open) {
  double value = 0.0;
  const char* last = text.data() + text.size();
  const auto [stop, ec] = std::from_chars(text.data(), last, value);
  const bool parsed = !text.empty() && ec == std::errc{} && stop == last && std::isfinite(value);
  const bool above_lo = lo_open ? value > lo : value >= lo;
  const bool below_hi = hi_open ? value < hi : value <= hi;
  if (!parsed || !above_lo || !below_hi) {
    bad(name,
        "a number " + std::string(lo_open ? "> " : ">= ") + number_text(lo) + " and " +
            (hi_open ? "< " : "<= ") + number_text(hi),
        text);
  }
  return value;
}

std::vector<std::string> items(const std::string& name, const std::string& text) {
  std::vector<std::string> out;
  if (text.empty()) return out;
  std::size_t from = 0;
  while (true) {
    const std::size_t space = text.find_first_of(kListSeparators, from);
    std::string item = text.substr(from, space == std::string::npos ? std::string::npos : space - from);
    if (item.empty()) bad(name, "items separated by one ',' or space (an item is empty)", text);
    out.push_back(std::move(item));
    if (space == std::string::npos) break;
    from = space + 1;
  }
  return out;
}

std::string number_text(double value) {
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return ec == std::errc{} ? std::string(buffer, end) : std::string("nan");
}

}  // namespace parse

void apply_retime(const Problem& problem, Solution& solution) {
  solution.stats.extra["retime_gain"] = scoring::retime_plans(problem, solution.plans);
  solution.objective = scoring::objective(problem, solution.plans);
  solution.options["retime"] = "true";
}

void throw_if_stopped(const RunContext& context, const std::string& method) {
  if (context.stop != nullptr && context.stop->load()) {
    throw Interrupted("method '" + method + "': stopped by the caller before it finished");
  }
}

std::string Accepts::describe() const {
  return "fuel models: " + fuel_models + "; score kinds: " + score_kinds + "; moving targets: " +
         (moving_targets ? "yes" : "no") + "; network: " +
         (needs_connected_network ? "connected" : "any");
}

}  // namespace teamtask::methods
