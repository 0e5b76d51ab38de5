#include "cli/methods.hpp"

#include <chrono>
#include <iostream>
#include <memory>

#include "scoring/path_score.hpp"
#include "scoring/retime_plans.hpp"
#include "solvers/sga/sga.hpp"
#ifdef TEAMTASK_HAVE_cbba
#include "solvers/cbba/cbba.hpp"
#endif
#ifdef TEAMTASK_HAVE_exact
#include "solvers/exact/exact.hpp"
#endif
#ifdef TEAMTASK_HAVE_external
#include "solvers/external/external.hpp"
#endif
#ifdef TEAMTASK_HAVE_cnp
#include <stdexcept>

#include "model/error.hpp"
#include "solvers/cnp/cnp.hpp"
#endif

namespace teamtask::cli {
namespace {
#ifdef TEAMTASK_HAVE_exact
exact::Options exact_options(const MethodOptions& o) {
  return {.time_limit_s = o.time_limit_s,
          .threads = o.threads,
          .max_labels = o.max_labels,
          .max_nodes = o.max_nodes,
          .max_columns = o.max_columns,
          .max_cg_rounds = o.max_cg_rounds};
}
#endif
scoring::InsertionTiming insertion_timing(const MethodOptions& o) {
  return o.timing == "earliest" ? scoring::InsertionTiming::earliest : scoring::InsertionTiming::optimal;
}
/// `--progress` for CBBA: "cbba: round R, A of N agents changed, T s" on
/// stderr, at most once a second, and once more at the end.
std::function<void(long long, int)> round_progress(int agents) {
  const auto started = std::chrono::steady_clock::now();
  auto last = std::make_shared<std::chrono::steady_clock::time_point>(started);
  return [=](long long round, int changed) {
    const auto now = std::chrono::steady_clock::now();
    if (changed != 0 && now - *last < std::chrono::seconds(1)) return;
    *last = now;
    std::cerr << "cbba: round " << round << ", " << changed << " of " << agents << " agents changed, "
              << std::chrono::duration<double>(now - started).count() << " s\n";
  };
}

/// `--retime`: the method's plans, re-timed to their best times afterwards.
auto with_retime(std::function<Solution(const Problem&, const MethodOptions&)> run) {
  return [run = std::move(run)](const Problem& p, const MethodOptions& o) {
    Solution s = run(p, o);
    if (o.retime) {
      s.stats.extra["retime_gain"] = scoring::retime_plans(p, s.plans);
      s.objective = scoring::objective(p, s.plans);
      s.options["retime"] = "true";
    }
    return s;
  };
}
}  // namespace

std::vector<std::string> MethodOptions::validate() const {
  std::vector<std::string> problems;
  // Bounded: a limit of 1e308 s overflowed the solvers' clock deadline
  // (a past deadline, so "feasible" at once instead of "optimal").
  if (!(time_limit_s > 0.0 && time_limit_s <= kMaxTimeLimit)) {
    problems.emplace_back("--time-limit must be > 0 and at most 1e9 s");
  }
  if (threads < 1) problems.emplace_back("--threads must be >= 1");
  if (max_rounds < 0) problems.emplace_back("--max-rounds must be >= 0");
  if (max_labels < 0) problems.emplace_back("--max-labels must be >= 0");
  if (max_nodes < 0) problems.emplace_back("--max-nodes must be >= 0");
  if (max_columns < 0) problems.emplace_back("--max-columns must be >= 0");
  if (max_cg_rounds < 0) problems.emplace_back("--max-cg-rounds must be >= 0");
  if (timing != "optimal" && timing != "earliest") {
    problems.emplace_back("--timing must be optimal or earliest, got '" + timing + "'");
  }
  if (!(message_loss >= 0.0 && message_loss < 1.0)) {
    problems.emplace_back("--message-loss must be in [0, 1)");
  }
  if (!(grace_s >= 0.0 && grace_s <= kMaxTimeLimit)) {
    problems.emplace_back("--grace must be >= 0 and at most 1e9 s");
  }
  for (const char* needed : {"{instance}", "{out}"}) {
    if (!command.empty() && command.find(needed) == std::string::npos) {
      problems.push_back(std::string("--command must contain ") + needed + " (docs/external.md), got '" +
                         command + "'");
    }
  }
  return problems;
}

const std::vector<MethodInfo>& methods() {
  static const std::vector<MethodInfo> registry = [] {
    std::vector<MethodInfo> m;
    m.push_back({.name = "sga",
                 .summary = "sequential greedy assignment (centralized reference, docs/spec.md §3)",
                 .run = [](const Problem& p, const MethodOptions& o) {
                   return sga::solve(p, {.timing = insertion_timing(o),
                                         .record_insertions = o.record_insertions});
                 }});
#ifdef TEAMTASK_HAVE_cbba
    m.push_back({.name = "cbba",
                 .summary = "consensus-based bundle algorithm (decentralized, docs/spec.md §3)",
                 .run = [](const Problem& p, const MethodOptions& o) {
                   cbba::Options c{.threads = o.threads,
                                   .max_rounds = o.max_rounds,
                                   .bid_warping = o.bid_warping,
                                   .release_stale = !o.no_stale_release,
                                   .record_insertions = o.record_insertions};
                   if (o.progress) c.on_round = round_progress(p.num_agents());
                   return cbba::solve(p, c);
                 }});
#endif
#ifdef TEAMTASK_HAVE_exact
    m.push_back({.name = "exact",
                 .summary = "proved optimum (column generation + CBC set packing); "
                            "'feasible' with a proved bound at a work limit (--max-labels, --max-nodes, "
                            "--max-columns, --max-cg-rounds) or --time-limit; score kinds: "
                            "non-increasing or piecewise linear per agent (docs/exact.md)",
                 .run = [](const Problem& p, const MethodOptions& o) {
                   return exact::solve(p, exact_options(o));
                 }});
    m.push_back({.name = "lp-bound",
                 .summary = "upper bound from the LP relaxation of the column formulation "
                            "(status bound_only) with a feasible solution",
                 .run = [](const Problem& p, const MethodOptions& o) {
                   return exact::lp_bound(p, exact_options(o));
                 }});
    m.push_back({.name = "assignment",
                 .summary = "optimal assignment for max_bundle = 1 by min-cost flow (LEMON)",
                 .run = [](const Problem& p, const MethodOptions& o) {
                   return exact::assignment(p, {.time_limit_s = o.time_limit_s, .threads = o.threads});
                 }});
#endif
#ifdef TEAMTASK_HAVE_cnp
    m.push_back({.name = "cnp",
                 .summary = "Contract Net Protocol (message-driven auctions; --subcontract, "
                            "--message-loss, --fail, --announce-order)",
                 .run = [](const Problem& p, const MethodOptions& o) {
                   cnp::Options c{.subcontract = o.subcontract,
                                  .message_loss = o.message_loss,
                                  .seed = o.seed,
                                  .max_rounds = o.max_rounds,
                                  .timing = insertion_timing(o),
                                  .record_insertions = o.record_insertions};
                   const auto order = cnp::parse_announce_order(o.announce_order);
                   if (!order) {
                     throw InputError("--announce-order: expected nearest, round-robin or "
                                      "lowest-id, got '" + o.announce_order + "'");
                   }
                   c.announce_order = *order;
                   for (const std::string& f : o.fail) {
                     try {
                       c.failures.push_back(cnp::parse_fail_spec(f));
                     } catch (const std::invalid_argument& e) {
                       throw InputError(e.what());
                     }
                   }
                   return cnp::solve(p, c);
                 }});
#endif
#ifdef TEAMTASK_HAVE_external
    m.push_back({.name = "external",
                 .summary = "your own program: --command 'prog {instance} {out} {time_limit} {seed}' "
                            "reads the instance, writes a solution; killed at --time-limit + --grace "
                            "(docs/external.md)",
                 .run = [](const Problem& p, const MethodOptions& o) {
                   return external::solve(p, {.command = o.command,
                                              .time_limit_s = o.time_limit_s,
                                              .grace_s = o.grace_s,
                                              .seed = o.seed,
                                              .work_dir = "",
                                              .instance_file = o.instance_file,
                                              .method_name = "external"});
                 }});
#endif
    for (MethodInfo& info : m) info.run = with_retime(std::move(info.run));
    return m;
  }();
  return registry;
}

const MethodInfo* find_method(const std::string& name) {
  for (const MethodInfo& m : methods()) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

std::string method_names() {
  std::string names;
  for (const MethodInfo& m : methods()) names += (names.empty() ? "" : ", ") + m.name;
  return names;
}

}  // namespace teamtask::cli
