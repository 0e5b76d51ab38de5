// `teamtask generate --family F --agents N --tasks M --seed S ... --out PATH`

#include <cstdint>
#include <filesystem>
#include <limits>
#include <iostream>
#include <memory>

#include "cli/arguments.hpp"
#include "cli/commands.hpp"
#include "instances/generate.hpp"
#include "io/json_io.hpp"
#include "model/error.hpp"

namespace teamtask::cli {
namespace {

struct GenerateArgs {
  instances::GeneratorOptions options;
  std::string family = "uniform";
  std::string network = "full";
  std::string profile = "teamtask";
  std::string fuel_model = "constant";
  std::string score = "exponential";
  std::string distance_round = "none";
  int distance_decimals = 0;
  int max_bundle = 0;
  int count = 1;
  std::string out;
};

void run_generate(GenerateArgs& args) {
  instances::GeneratorOptions& o = args.options;
  const auto family = instances::parse_family(args.family);
  if (!family) throw InputError("--family: expected one of the families, got '" + args.family + "'");
  o.family = *family;
  parse_network(args.network, o);
  if (args.profile != "teamtask" && args.profile != "mit") {
    throw InputError("--profile: expected teamtask or mit, got '" + args.profile + "'");
  }
  o.profile = args.profile == "mit" ? instances::Profile::mit : instances::Profile::teamtask;
  if (args.fuel_model != "constant" && args.fuel_model != "path") {
    throw InputError("--fuel-model: expected constant or path, got '" + args.fuel_model + "'");
  }
  o.fuel_model = args.fuel_model == "path" ? FuelModel::path : FuelModel::constant;
  const auto score = instances::parse_score_mode(args.score);
  if (!score) throw InputError("--score: expected one of the score modes, got '" + args.score + "'");
  o.score = *score;
  if (args.distance_round == "none") {
    o.distance.round = Rounding::none;
  } else if (args.distance_round == "floor") {
    o.distance.round = Rounding::floor;
  } else if (args.distance_round == "nearest") {
    o.distance.round = Rounding::nearest;
  } else {
    throw InputError("--distance-round: expected none, floor or nearest, got '" + args.distance_round + "'");
  }
  if (args.distance_decimals < 0 || args.distance_decimals > 9) {
    throw InputError("--distance-decimals: expected 0..9 digits after the decimal point, got " +
                     std::to_string(args.distance_decimals));
  }
  if (args.distance_decimals != 0 && o.distance.round == Rounding::none) {
    throw InputError("--distance-decimals: only meaningful with --distance-round floor or nearest");
  }
  o.distance.decimals = args.distance_decimals;
  if (args.max_bundle != 0) o.max_bundle = args.max_bundle;
  if (args.count < 1) throw InputError("--count: expected a count >= 1");
  if (const auto problems = o.validate(); !problems.empty()) throw InputError(problems.front());

  // One instance: --out is the file. Several: --out is a folder of <name>.json,
  // seeds S, S+1, ..., S+K-1.
  const std::uint64_t first_seed = o.seed;
  if (args.count > 1) std::filesystem::create_directories(args.out);
  for (int k = 0; k < args.count; ++k) {
    o.seed = first_seed + static_cast<std::uint64_t>(k);
    const Problem problem = instances::generate(o);
    const std::string file =
        args.count > 1 ? (std::filesystem::path(args.out) / (problem.name() + ".json")).string()
                       : args.out;
    io::write_file_atomic(file, io::problem_to_json(problem));
    std::cout << file << "\n";
  }
}

}  // namespace

void add_generate(CLI::App& app) {
  auto args = std::make_shared<GenerateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "generate", "Generate seeded instances of a family (byte-identical for the same arguments)");
  std::string families;
  for (const auto& f : instances::family_names()) families += (families.empty() ? "" : ", ") + f;
  cmd->add_option("--family,-f", args->family, "Family: " + families)->default_val("uniform");
  constexpr long long kIntMax = std::numeric_limits<int>::max();
  cmd->add_option("--agents,-n", args->options.agents, "Number of agents N_a")
      ->required()
      ->transform(integer_in(1, kIntMax));
  cmd->add_option("--tasks,-t", args->options.tasks, "Number of tasks N_t")
      ->required()
      ->transform(integer_in(0, kIntMax));
  cmd->add_option("--seed,-s", args->options.seed, "Seed (first seed when --count > 1)")
      ->transform(unsigned_in(std::numeric_limits<std::uint64_t>::max()))
      ->default_val(1);
  cmd->add_option("--max-bundle,-L", args->max_bundle, "L_t (default: the family's)")
      ->transform(integer_in(1, kIntMax));
  cmd->add_option("--count,-k", args->count,
                  "Number of instances (seeds S..S+K-1); with K > 1, --out is a folder")
      ->transform(integer_in(1, kIntMax))
      ->default_val(1);
  cmd->add_option("--network", args->network,
                  "Communication graph: full, line, ring, star, tree (random), range:R")
      ->default_val("full");
  cmd->add_option("--profile", args->profile,
                  "Parameter ranges: teamtask (docs/instances.md) or mit (MIT CBBA defaults)")
      ->default_val("teamtask");
  cmd->add_option("--fuel-model", args->fuel_model, "Fuel model: constant or path")
      ->default_val("constant");
  std::string modes;
  for (const auto& m : instances::score_mode_names()) modes += (modes.empty() ? "" : ", ") + m;
  cmd->add_option("--score", args->score,
                  "Task score functions (docs/instances.md): " + modes + "; the agents and tasks "
                  "are those of the default, only the scores differ")
      ->default_val("exponential");
  cmd->add_option("--distance-round", args->distance_round,
                  "Leg rounding of the instance's distance convention: none, floor or nearest "
                  "(docs/instances.md)")
      ->default_val("none");
  cmd->add_option("--distance-decimals", args->distance_decimals,
                  "Digits kept after the decimal point by --distance-round (0..9)")
      ->default_val(0);
  cmd->add_option("--out,-o", args->out, "Output file (or folder when --count > 1)")->required();
  cmd->callback([args] { run_generate(*args); });
}

}  // namespace teamtask::cli
