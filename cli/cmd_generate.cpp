// `teamtask generate --family F --agents N --tasks M --seed S ... --out PATH`

#include <cstdint>
#include <filesystem>
#include <limits>
#include <iostream>
#include <memory>

#include "cli/arguments.hpp"
#include "cli/commands.hpp"
#include "cli/generator_text.hpp"
#include "instances/generate.hpp"
#include "io/json_io.hpp"
#include "model/error.hpp"

namespace teamtask::cli {
namespace {

struct GenerateArgs {
  instances::GeneratorOptions options;
  GeneratorText text;
  int count = 1;
  std::string out;
};

void run_generate(GenerateArgs& args) {
  instances::GeneratorOptions& o = args.options;
  apply_generator_text(args.text, o);
  if (args.count < 1) throw InputError("--count: expected a count >= 1");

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
  cmd->add_option("--family,-f", args->text.family, "Family: " + families)->default_val("uniform");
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
  cmd->add_option("--max-bundle,-L", args->text.max_bundle, "L_t (default: the family's)")
      ->transform(integer_in(1, kIntMax));
  cmd->add_option("--count,-k", args->count,
                  "Number of instances (seeds S..S+K-1); with K > 1, --out is a folder")
      ->transform(integer_in(1, kIntMax))
      ->default_val(1);
  cmd->add_option("--network", args->text.network,
                  "Communication graph: full, line, ring, star, tree (random), range:R")
      ->default_val("full");
  cmd->add_option("--profile", args->text.profile,
                  "Parameter ranges: teamtask (docs/instances.md) or mit (MIT CBBA defaults)")
      ->default_val("teamtask");
  cmd->add_option("--fuel-model", args->text.fuel_model, "Fuel model: constant or path")
      ->default_val("constant");
  std::string modes;
  for (const auto& m : instances::score_mode_names()) modes += (modes.empty() ? "" : ", ") + m;
  cmd->add_option("--score", args->text.score,
                  "Task score functions (docs/instances.md): " + modes + "; the agents and tasks "
                  "are those of the default, only the scores differ")
      ->default_val("exponential");
  cmd->add_option("--distance-round", args->text.distance_round,
                  "Leg rounding of the instance's distance convention: none, floor or nearest "
                  "(docs/instances.md)")
      ->default_val("none");
  cmd->add_option("--distance-decimals", args->text.distance_decimals,
                  "Digits kept after the decimal point by --distance-round (0..9)")
      ->default_val(0);
  cmd->add_option("--moving", args->text.moving,
                  "Fraction of the tasks that move, in [0, 1] (docs/instances.md, \"Moving targets\"); "
                  "the rest of the instance is that of --moving 0")
      ->default_val("0");
  cmd->add_option("--target-speed", args->text.target_speed,
                  "Speed range LO:HI (m/s) of the moving tasks (default: the family's, below its "
                  "agent speeds)");
  cmd->add_option("--out,-o", args->out, "Output file (or folder when --count > 1)")->required();
  cmd->callback([args] { run_generate(*args); });
}

}  // namespace teamtask::cli
