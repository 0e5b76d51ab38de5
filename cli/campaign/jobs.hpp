#pragma once
// A campaign expanded into instances and (instance, method) jobs, and the
// results.csv row of a finished job (cli/campaign/results.hpp).

#include <optional>
#include <string>
#include <vector>

#include "cli/campaign/config.hpp"
#include "cli/campaign/results.hpp"
#include "model/problem.hpp"
#include "model/solution.hpp"

namespace teamtask::cli::campaign {

struct InstanceEntry {
  Problem problem;         ///< generated and renamed to `name`
  std::string name;        ///< unique in the campaign: generator name + L, fuel, network
  std::string family;
  std::string score;       ///< score mode (generate --score)
  std::uint64_t seed = 0;
  std::string fuel_model;
  std::string network;
  int diameter = 0;        ///< hops; -1 when disconnected
  int moving_tasks = 0;    ///< tasks with a non-zero velocity (Problem::moves)
  std::string file;        ///< DIR/instances/<name>.json
};

/// A method of the config that this build's registry has (its options checked).
struct MethodEntry {
  MethodSpec spec;
};

struct Job {
  std::size_t instance = 0;  ///< index into the instance list
  std::size_t method = 0;    ///< index into the method list
  std::string solution_file;  ///< DIR/solutions/<instance>.<label>.json
};

/// Every instance of `config` (generated, deterministic).
std::vector<InstanceEntry> expand_instances(const Config& config, const std::string& out_dir);

/// The methods of `config` found in this build. Unknown methods are an
/// InputError unless `skip_unknown`, when they are left out and named in `skipped`.
std::vector<MethodEntry> resolve_methods(const Config& config, bool skip_unknown,
                                         std::vector<std::string>& skipped);

/// Every (instance, method) pair whose filter admits the instance.
std::vector<Job> expand_jobs(const std::vector<InstanceEntry>& instances,
                             const std::vector<MethodEntry>& methods, const std::string& out_dir);

/// The row of a finished job from its solution record (verified here with
/// the independent checker).
Row make_row(const Job& job, std::size_t index, const InstanceEntry& instance,
             const MethodEntry& method, const SolutionRecord& record);

/// The row of a job that failed (threw): status `error`, not verified, the
/// failure's message as its reason.
Row make_failure_row(std::size_t index, const InstanceEntry& instance, const MethodEntry& method,
                     const std::string& reason, double runtime_s);

/// The results.csv `method` and `options` of a method entry: its name and no
/// options when the config names it, else the method and its options.
std::pair<std::string, std::string> method_columns(const MethodSpec& spec);

}  // namespace teamtask::cli::campaign
