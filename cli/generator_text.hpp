#pragma once
// The generator's options as text, as `teamtask generate` takes them
// (--family, --network, ...), shared with the library API's generate()
// (api/api.hpp) so that both give the same instance and the same messages.

#include <string>

#include "instances/generate.hpp"

namespace teamtask::cli {

struct GeneratorText {
  std::string family = "uniform";
  std::string network = "full";       ///< full | line | ring | star | tree | range:R
  std::string profile = "teamtask";   ///< teamtask | mit
  std::string fuel_model = "constant";
  std::string score = "exponential";
  std::string distance_round = "none";
  int distance_decimals = 0;
  int max_bundle = 0;                 ///< 0: the family's default
  std::string moving;                 ///< fraction of moving tasks in [0, 1]; empty: none
  std::string target_speed;           ///< "LO:HI" (m/s); empty: the family's default
};

/// Sets the fields of `options` that `text` names and validates the whole
/// (GeneratorOptions::validate). Throws InputError naming the flag, e.g.
/// "--family: expected one of the families, got 'x'".
void apply_generator_text(const GeneratorText& text, instances::GeneratorOptions& options);

}  // namespace teamtask::cli
