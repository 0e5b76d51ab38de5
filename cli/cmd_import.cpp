// `teamtask import --format toptw|top FILE --vehicles M --out F`

#include <iostream>
#include <limits>
#include <memory>

#include "cli/arguments.hpp"
#include "cli/commands.hpp"
#include "instances/import.hpp"
#include "io/json_io.hpp"
#include "model/error.hpp"

namespace teamtask::cli {
namespace {

struct ImportArgs {
  std::string format;
  std::string file;
  int vehicles = 0;  ///< 0: not given (TOP: the file's P; TOPTW: 1)
  std::string out;
};

void run_import(const ImportArgs& args) {
  // A TOP file states its number of paths; an OPTW/TOPTW file does not (the
  // literature runs m = 1..4 on each), so m = 1 unless given.
  const bool given = args.vehicles > 0;
  const Problem problem =
      args.format == "toptw"
          ? instances::import_toptw(args.file, given ? args.vehicles : 1)
          : instances::import_top(args.file, given ? args.vehicles : instances::kVehiclesFromFile);
  io::write_file_atomic(args.out, io::problem_to_json(problem));
  std::cout << args.out << ": " << problem.num_tasks() << " tasks, " << problem.num_agents()
            << " agents\n";
}

}  // namespace

void add_import(CLI::App& app) {
  auto args = std::make_shared<ImportArgs>();
  CLI::App* cmd = app.add_subcommand(
      "import", "Convert a public orienteering benchmark (OPTW/TOPTW or TOP) into an instance");
  cmd->add_option("--format", args->format, "Benchmark format: toptw or top")
      ->required()
      ->check(CLI::IsMember({"toptw", "top"}));
  cmd->add_option("file", args->file, "Benchmark file")->required();
  cmd->add_option("--vehicles,-m", args->vehicles,
                  "Number of vehicles (agents); default: the file's number of paths P for "
                  "top, 1 for toptw")
      ->transform(integer_in(1, std::numeric_limits<int>::max()));
  cmd->add_option("--out,-o", args->out, "Instance file to write")->required();
  cmd->callback([args] { run_import(*args); });
}

}  // namespace teamtask::cli
