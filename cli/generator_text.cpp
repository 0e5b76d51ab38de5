#include "cli/generator_text.hpp"

#include "cli/arguments.hpp"
#include "model/error.hpp"

namespace teamtask::cli {

void apply_generator_text(const GeneratorText& text, instances::GeneratorOptions& o) {
  const auto family = instances::parse_family(text.family);
  if (!family) throw InputError("--family: expected one of the families, got '" + text.family + "'");
  o.family = *family;
  parse_network(text.network, o);
  if (text.profile != "teamtask" && text.profile != "mit") {
    throw InputError("--profile: expected teamtask or mit, got '" + text.profile + "'");
  }
  o.profile = text.profile == "mit" ? instances::Profile::mit : instances::Profile::teamtask;
  if (text.fuel_model != "constant" && text.fuel_model != "path") {
    throw InputError("--fuel-model: expected constant or path, got '" + text.fuel_model + "'");
  }
  o.fuel_model = text.fuel_model == "path" ? FuelModel::path : FuelModel::constant;
  const auto score = instances::parse_score_mode(text.score);
  if (!score) throw InputError("--score: expected one of the score modes, got '" + text.score + "'");
  o.score = *score;
  if (text.distance_round == "none") {
    o.distance.round = Rounding::none;
  } else if (text.distance_round == "floor") {
    o.distance.round = Rounding::floor;
  } else if (text.distance_round == "nearest") {
    o.distance.round = Rounding::nearest;
  } else {
    throw InputError("--distance-round: expected none, floor or nearest, got '" + text.distance_round + "'");
  }
  if (text.distance_decimals < 0 || text.distance_decimals > 9) {
    throw InputError("--distance-decimals: expected 0..9 digits after the decimal point, got " +
                     std::to_string(text.distance_decimals));
  }
  if (text.distance_decimals != 0 && o.distance.round == Rounding::none) {
    throw InputError("--distance-decimals: only meaningful with --distance-round floor or nearest");
  }
  o.distance.decimals = text.distance_decimals;
  if (text.max_bundle != 0) o.max_bundle = text.max_bundle;
  if (const auto problems = o.validate(); !problems.empty()) throw InputError(problems.front());
}

}  // namespace teamtask::cli
