#include "cli/arguments.hpp"

#include "model/error.hpp"

namespace teamtask::cli {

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
