#include "cli/arguments.hpp"

#include <limits>
#include <optional>

#include "model/error.hpp"
#include "model/message_text.hpp"

namespace teamtask::cli {
namespace {

// `text` as a decimal integer: '-'? digits, nothing else; nullopt otherwise
// or when it does not fit. Negative values come back in `negative`.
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
  const char* first = text.data() + k;
  const char* last = text.data() + text.size();
  const auto [stop, ec] = std::from_chars(first, last, d.magnitude);
  if (ec != std::errc{} || stop != last) return std::nullopt;
  return d;
}

std::string range_message(const std::string& lo, const std::string& hi, const std::string& text) {
  return "expected an integer between " + lo + " and " + hi + ", got " + quoted_for_message(text);
}

}  // namespace

CLI::Validator integer_in(long long lo, long long hi) {
  const std::string name = "INT in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        const auto d = parse_decimal(text);
        bool ok = d.has_value();
        long long value = 0;
        if (ok && d->negative) {
          // -(2^63) is the one magnitude beyond the positive range.
          const auto limit = static_cast<std::uint64_t>(std::numeric_limits<long long>::max()) + 1;
          ok = d->magnitude <= limit;
          if (ok) value = d->magnitude == limit ? std::numeric_limits<long long>::min()
                                                : -static_cast<long long>(d->magnitude);
        } else if (ok) {
          ok = d->magnitude <= static_cast<std::uint64_t>(std::numeric_limits<long long>::max());
          if (ok) value = static_cast<long long>(d->magnitude);
        }
        if (!ok || value < lo || value > hi) {
          return range_message(std::to_string(lo), std::to_string(hi), text);
        }
        text = std::to_string(value);
        return {};
      },
      name);
}

CLI::Validator unsigned_in(std::uint64_t hi) {
  const std::string name = "UINT in [0, " + std::to_string(hi) + "]";
  return CLI::Validator(
      [hi](std::string& text) -> std::string {
        const auto d = parse_decimal(text);
        // "-0" is 0; any other negative value is refused, not wrapped.
        if (!d || (d->negative && d->magnitude != 0) || d->magnitude > hi) {
          return range_message("0", std::to_string(hi), text);
        }
        text = std::to_string(d->magnitude);
        return {};
      },
      name);
}

void parse_network(const std::string& text, instances::GeneratorOptions& options) {
  std::string shape = text;
  if (const auto colon = text.find(':'); colon != std::string::npos) {
    shape = text.substr(0, colon);
    try {
      std::size_t used = 0;
      const std::string number = text.substr(colon + 1);
      options.range = std::stod(number, &used);
      if (used != number.size()) throw std::invalid_argument(number);
    } catch (const std::exception&) {
      throw InputError("--network: expected range:R with a number R, got '" + text + "'");
    }
  }
  const auto parsed = instances::parse_network_shape(shape);
  if (!parsed || (*parsed == instances::NetworkShape::range) != (shape != text)) {
    throw InputError("--network: expected full, line, ring, star, tree or range:R, got '" + text +
                     "'");
  }
  options.network = *parsed;
}

}  // namespace teamtask::cli
