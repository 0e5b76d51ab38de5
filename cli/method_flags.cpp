#include "cli/method_flags.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include "cli/arguments.hpp"
#include "model/error.hpp"

namespace teamtask::cli {

void add_method_flags(CLI::App& cmd, MethodOptions& options) {
  cmd.add_option("--time-limit", options.time_limit_s,
                 "Wall-clock limit of exact methods and of the external program ({time_limit}) in "
                 "seconds")
      ->default_val(60.0);
  cmd.add_option("--threads", options.threads,
                 "Worker threads (1..256); results are identical for any value")
      ->transform(integer_in(1, kMaxThreads))
      ->default_val(1);
  cmd.add_option("--max-rounds", options.max_rounds,
                 "Round limit of CBBA/CNP (0: the method's default)")
      ->transform(integer_in(0, std::numeric_limits<int>::max()))
      ->default_val(0);
  cmd.add_option("--max-labels", options.max_labels,
                 "exact/lp-bound: labels of all labeling phases together, a deterministic work "
                 "limit (0: none; docs/exact.md)")
      ->transform(integer_in(0, std::numeric_limits<long long>::max()))
      ->default_val(0);
  cmd.add_option("--max-nodes", options.max_nodes,
                 "exact/lp-bound: CBC branch-and-bound nodes per master MIP (0: none)")
      ->transform(integer_in(0, std::numeric_limits<int>::max()))
      ->default_val(0);
  cmd.add_option("--max-columns", options.max_columns,
                 "exact/lp-bound: columns of the restricted master LP and of each master MIP "
                 "(0: none)")
      ->transform(integer_in(0, std::numeric_limits<long long>::max()))
      ->default_val(0);
  cmd.add_option("--max-cg-rounds", options.max_cg_rounds,
                 "exact/lp-bound: column-generation rounds (0: none)")
      ->transform(integer_in(0, std::numeric_limits<int>::max()))
      ->default_val(0);
  cmd.add_flag("--bid-warping", options.bid_warping,
               "CBBA: bid min(c_ij, previous bid) so that the 'path' fuel model converges");
  cmd.add_flag("--no-stale-release", options.no_stale_release,
               "CBBA: the seed's release rule alone, without the release of stale choices "
               "(docs/cbba.md); CBBA may then settle below SGA under constant fuel");
  cmd.add_option("--seed", options.seed, "Random seed of stochastic methods (0..2^64-1)")
      ->transform(unsigned_in(std::numeric_limits<std::uint64_t>::max()))
      ->default_val(1);
  cmd.add_flag("--subcontract", options.subcontract,
               "CNP: holders re-announce tasks another agent would do better, until no "
               "re-award improves the objective");
  cmd.add_option("--message-loss", options.message_loss,
                 "CNP: probability in [0, 1) that one hop transmission is lost (seeded by --seed)")
      ->default_val(0.0);
  cmd.add_option("--fail", options.fail,
                 "CNP: agent ID crashes after the initial allocation, or at protocol time T "
                 "(ID@T); repeatable")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd.add_option("--announce-order", options.announce_order,
                 "CNP recognition rule: nearest (default), round-robin, lowest-id")
      ->default_val("nearest");
  cmd.add_option("--timing", options.timing,
                 "SGA/CNP: start time of an insertion: optimal (eq. 2.2, the best time in the "
                 "window) or earliest (docs/spec.md §3's t = lo); equal when rewards never increase")
      ->default_val("optimal");
  cmd.add_flag("--record-insertions", options.record_insertions,
               "SGA/CBBA/CNP: write every insertion (window, time, reward) to the solution as "
               "x-insertions, for verify --timing");
  cmd.add_flag("--progress", options.progress,
               "CBBA: report the round and the number of agents still changing on stderr, "
               "at most once a second (long runs)");
  cmd.add_option("--command", options.command,
                 "external: the program to run under /bin/sh, with {instance}, {out}, {time_limit} "
                 "and {seed} replaced by shell-quoted values (docs/external.md)");
  cmd.add_option("--grace", options.grace_s,
                 "external: seconds after --time-limit before the program is killed")
      ->default_val(5.0);
  cmd.add_flag("--retime", options.retime,
               "Re-time every final path to its best times for the same order "
               "(docs/timing.md); the solution keeps the better times");
}

MethodOptions parse_method_options(const std::map<std::string, std::string>& flags,
                                   const std::string& context) {
  MethodOptions options;
  CLI::App parser{"method options"};
  add_method_flags(parser, options);
  std::vector<std::string> args;
  for (const auto& [key, value] : flags) {
    const CLI::Option* opt = parser.get_option_no_throw("--" + key);
    if (opt == nullptr) throw InputError(context + ": unknown method option '" + key + "'");
    args.push_back("--" + key);
    if (opt->get_expected_min() > 0) {
      args.push_back(value);
    } else if (value != "true" && value != "1") {
      if (value == "false" || value == "0") {
        args.pop_back();
      } else {
        throw InputError(context + ": option '" + key + "' is a flag: expected true or false");
      }
    }
  }
  std::reverse(args.begin(), args.end());  // CLI11 parses a reversed vector
  try {
    parser.parse(args);
  } catch (const CLI::ParseError& e) {
    throw InputError(context + ": " + e.what());
  }
  if (const auto problems = options.validate(); !problems.empty()) {
    throw InputError(context + ": " + problems.front());
  }
  return options;
}

}  // namespace teamtask::cli
