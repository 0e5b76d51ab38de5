// `teamtask verify INSTANCE SOLUTION [--timing]`: exit 0 when the solution is
// feasible and its objective is right, 1 naming the first violation otherwise.
// --timing adds the eq. 2.2 audit of recorded insertions (verify/timing.hpp)
// and compares every path's times with its re-timed optimum (timing/retime.hpp).

#include <cmath>
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "io/json_io.hpp"
#include "scoring/path_score.hpp"
#include "timing/retime.hpp"
#include "verify/check.hpp"
#include "verify/timing.hpp"

namespace teamtask::cli {
namespace {

struct VerifyArgs {
  std::string instance;
  std::string solution;
  bool timing = false;
  verify::TimingAuditOptions audit;
};

/// Path audit: each agent's reward at its times vs the re-timed optimum of the
/// same order. Returns false when some times beat a proved optimum (a bug
/// either in the solver's scoring or in the re-timing).
bool report_paths(const Problem& problem, const SolutionRecord& record) {
  double given = 0.0;
  double best = 0.0;
  int paths = 0;
  int proved = 0;
  bool ok = true;
  for (const AgentRecord& a : record.agents) {
    if (a.path.empty()) continue;
    const AgentIndex i = problem.agent_index(a.id);
    std::vector<TaskIndex> order;
    for (const int id : a.path) order.push_back(problem.task_index(id));
    const double here = scoring::evaluate_path(problem, i, order, a.times).reward;
    const auto r = timing::retime_path(problem, i, order, timing::RetimeMethod::automatic, a.times);
    if (!r) continue;  // cannot happen after check(): the order is feasible
    ++paths;
    given += here;
    best += std::max(here, r->reward);
    if (r->proved) {
      ++proved;
      if (here > r->reward + 1e-6 * std::max(1.0, std::fabs(r->reward))) {
        std::cout << "FAIL agent " << a.id << ": reward " << here << " at the given times exceeds the proved "
                  << "optimum " << r->reward << " of its order (" << timing::to_string(r->method) << ")\n";
        ok = false;
      }
    }
  }
  const double gain = best - given;
  std::cout << "timing: " << paths << " paths re-timed (" << proved << " proved optimal): reward " << given
            << " at the given times, " << best << " at the best times (+" << gain << ", "
            << (given > 0.0 ? 100.0 * gain / given : 0.0) << "%)\n";
  return ok;
}

bool report_insertions(const Problem& problem, const SolutionRecord& record,
                       const verify::TimingAuditOptions& options) {
  if (record.insertions.empty()) {
    std::cout << "timing: no recorded insertions (solve with --record-insertions to audit eq. 2.2)\n";
    return true;
  }
  const verify::InsertionAudit audit = verify::audit_insertions(problem, record, options);
  std::cout << "timing: " << audit.checked << " insertions re-solved (dense sampling + golden section + AGS), "
            << "worst shortfall " << audit.worst_shortfall;
  if (audit.worst) std::cout << " (insertion " << *audit.worst << ")";
  std::cout << "\n";
  if (audit.violation) {
    std::cout << "FAIL " << verify::to_string(audit.violation->kind) << ": " << audit.violation->message << "\n";
  }
  return audit.ok();
}

void run_verify(const VerifyArgs& args) {
  const Problem problem = io::read_problem(args.instance);
  const SolutionRecord record = io::read_solution(args.solution);
  const verify::CheckReport report = verify::check(problem, record);
  if (!report.ok()) {
    std::cout << "FAIL " << args.solution << ": " << verify::to_string(report.violation->kind)
              << ": " << report.violation->message << "\n";
    throw VerificationFailed{};
  }
  std::cout << "OK " << args.solution << ": feasible, objective " << report.objective << "\n";
  if (!args.timing) return;
  const bool insertions_ok = report_insertions(problem, record, args.audit);
  const bool paths_ok = report_paths(problem, record);
  if (!insertions_ok || !paths_ok) throw VerificationFailed{};
}

}  // namespace

void add_verify(CLI::App& app) {
  auto args = std::make_shared<VerifyArgs>();
  CLI::App* cmd = app.add_subcommand(
      "verify", "Independently re-check a solution's feasibility and objective (exit 0/1/2)");
  cmd->add_option("instance", args->instance, "Instance file")->required();
  cmd->add_option("solution", args->solution, "Solution file")->required();
  cmd->add_flag("--timing", args->timing,
                "Also audit eq. 2.2: re-solve every recorded insertion (x-insertions) independently "
                "and compare every path's times with its re-timed optimum (docs/timing.md)");
  cmd->add_option("--timing-tolerance", args->audit.tolerance,
                  "Largest allowed shortfall of a recorded insertion, relative to max(1, best reward)")
      ->default_val(1e-6)
      ->check(CLI::PositiveNumber);
  cmd->add_option("--timing-samples", args->audit.samples, "Samples per window of the independent re-solve")
      ->default_val(2000)
      ->check(CLI::Range(2, 10'000'000));
  cmd->callback([args] { run_verify(*args); });
}

}  // namespace teamtask::cli
