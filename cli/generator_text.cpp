#include "cli/generator_text.hpp"

#include <charconv>
#include <cmath>

#include "cli/arguments.hpp"
#include "model/error.hpp"

namespace teamtask::cli {
namespace {

/// The whole of `text` as a finite decimal number, or nullopt.
std::optional<double> finite_number(const std::string& text) {
  double v = 0.0;
  const char* last = text.data() + text.size();
  const auto [end, ec] = std::from_chars(text.data(), last, v);
  if (text.empty() || ec != std::errc{} || end != last || !std::isfinite(v)) return std::nullopt;
  return v;
}

/// --moving and --target-speed (docs/instances.md, "Moving targets").
void apply_moving(const GeneratorText& text, instances::GeneratorOptions& o) {
  if (!text.moving.empty()) {
    const auto fraction = finite_number(text.moving);
    if (!fraction || *fraction < 0.0 || *fraction > 1.0) {
      throw InputError("--moving: expected the fraction of moving tasks, a number in [0, 1], got '" +
                       text.moving + "'");
    }
    o.moving = *fraction == 0.0 ? 0.0 : *fraction;  // "-0" is no moving target
  }
  if (!text.target_speed.empty()) {
    const std::size_t colon = text.target_speed.find(':');
    const auto lo = colon == std::string::npos ? std::nullopt
                                               : finite_number(text.target_speed.substr(0, colon));
    const auto hi = colon == std::string::npos ? std::nullopt
                                               : finite_number(text.target_speed.substr(colon + 1));
    if (!lo || !hi || *lo < 0.0 || *lo > *hi || *hi > limits::kVelocity) {
      throw InputError("--target-speed: expected LO:HI, target speeds in m/s with 0 <= LO <= HI <= 1e9, got '" +
                       text.target_speed + "'");
    }
    if (!(o.moving > 0.0)) throw InputError("--target-speed: only meaningful with --moving > 0");
    o.target_speed = instances::SpeedRange{.lo = *lo == 0.0 ? 0.0 : *lo, .hi = *hi == 0.0 ? 0.0 : *hi};
  }
  if (o.moving > 0.0 && o.distance.round != Rounding::none) {
    throw InputError("--moving: moving targets cannot be combined with --distance-round " +
                     text.distance_round + " (docs/spec.md §4: rounded legs are defined between fixed "
                     "points only); drop one of the two");
  }
}

}  // namespace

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
  apply_moving(text, o);
  if (const auto problems = o.validate(); !problems.empty()) throw InputError(problems.front());
}

}  // namespace teamtask::cli
