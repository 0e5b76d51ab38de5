// `teamtask gap INSTANCE SOLUTION... [--reference FILE] [--csv]`: optimality
// gaps (issue 4). Per solution: instance, method, objective, reference
// (optimum or upper bound), gap = (reference - objective) / reference, status.
//
// The reference is the --reference file's objective when its status is
// `optimal`, else its `bound`; without --reference, the objective of a given
// solution with status `optimal`, else the smallest `bound` among the given
// solutions. Objectives are re-checked with verify::check: an infeasible
// solution is listed as such with no gap. Exit 1 when a feasible solution
// exceeds a proved optimum or bound (a wrong bound, import or model), 2 on bad
// input or when no reference exists.

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "cli/commands.hpp"
#include "io/json_io.hpp"
#include "model/error.hpp"
#include "verify/check.hpp"

namespace teamtask::cli {
namespace {

struct GapArgs {
  std::string instance;
  std::vector<std::string> solutions;
  std::string reference;
  bool csv = false;
};

struct Reference {
  double value = 0.0;
  std::string kind;    ///< "optimum" or "bound"
  std::string origin;  ///< file it comes from
};

/// The reference a record offers: its objective when optimal, else its bound.
std::optional<Reference> reference_of(const SolutionRecord& r, const std::string& file) {
  if (r.status == Status::optimal) return Reference{r.objective, "optimum", file};
  if (r.bound) return Reference{*r.bound, "bound", file};
  return std::nullopt;
}

std::string number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

void run_gap(const GapArgs& args) {
  const Problem problem = io::read_problem(args.instance);
  std::vector<SolutionRecord> records;
  for (const std::string& file : args.solutions) records.push_back(io::read_solution(file));

  std::optional<Reference> ref;
  if (!args.reference.empty()) {
    ref = reference_of(io::read_solution(args.reference), args.reference);
    if (!ref) {
      throw InputError(args.reference + ": status: expected 'optimal' or a non-null bound for a "
                       "reference solution");
    }
  } else {
    for (std::size_t k = 0; k < records.size(); ++k) {
      const std::optional<Reference> r = reference_of(records[k], args.solutions[k]);
      if (!r) continue;
      if (!ref || (r->kind == "optimum" && ref->kind != "optimum") ||
          (r->kind == ref->kind && r->kind == "bound" && r->value < ref->value)) {
        ref = r;
      }
    }
    if (!ref) {
      throw InputError("gap: no reference: none of the solutions is optimal or has a bound; "
                       "pass --reference FILE");
    }
  }

  const char* sep = args.csv ? "," : "  ";
  if (args.csv) {
    std::cout << "instance,method,objective,reference,reference_kind,gap,status,file\n";
  } else {
    std::printf("%-28s %-12s %14s %14s %-8s %10s  %-13s\n", "instance", "method", "objective",
                "reference", "kind", "gap", "status");
  }
  bool exceeded = false;
  for (std::size_t k = 0; k < records.size(); ++k) {
    const SolutionRecord& r = records[k];
    const verify::CheckReport check = verify::check(problem, r);
    std::string gap = "-";
    std::string status = to_string(r.status);
    if (!check.ok()) {
      status = "INVALID";
      std::cerr << "teamtask gap: " << args.solutions[k] << ": "
                << verify::to_string(check.violation->kind) << ": " << check.violation->message
                << "\n";
    } else if (ref->value != 0.0) {
      gap = number((ref->value - check.objective) / ref->value);
    } else if (check.objective == 0.0) {
      gap = "0";
    }
    const double tol = verify::kObjectiveTolerance * std::max(1.0, std::abs(ref->value));
    if (check.ok() && check.objective > ref->value + tol) {
      exceeded = true;
      std::cerr << "teamtask gap: " << args.solutions[k] << ": objective "
                << number(check.objective) << " exceeds the " << ref->kind << " "
                << number(ref->value) << " of " << ref->origin << "\n";
    }
    const std::string objective = check.ok() ? number(check.objective) : number(r.objective);
    if (args.csv) {
      std::cout << problem.name() << sep << r.method << sep << objective << sep
                << number(ref->value) << sep << ref->kind << sep << gap << sep << status << sep
                << args.solutions[k] << "\n";
    } else {
      std::printf("%-28s %-12s %14s %14s %-8s %10s  %-13s\n", problem.name().c_str(),
                  r.method.c_str(), objective.c_str(), number(ref->value).c_str(),
                  ref->kind.c_str(), gap.c_str(), status.c_str());
    }
  }
  std::cout.flush();
  if (exceeded) throw VerificationFailed{};
}

}  // namespace

void add_gap(CLI::App& app) {
  auto args = std::make_shared<GapArgs>();
  CLI::App* cmd = app.add_subcommand(
      "gap",
      "Optimality gaps: per solution objective, reference (optimum or bound), "
      "gap = (reference - objective) / reference, status.\n"
      "Reference: --reference FILE (its objective if optimal, else its bound), else the "
      "optimal solution among those given, else their smallest bound. Exit 1 when a solution "
      "exceeds the reference.");
  cmd->add_option("instance", args->instance, "Instance file")->required();
  cmd->add_option("solutions", args->solutions, "Solution files")->required();
  cmd->add_option("--reference", args->reference,
                  "Solution file whose optimum (status optimal) or bound is the reference");
  cmd->add_flag("--csv", args->csv, "Comma-separated output with a header line");
  cmd->callback([args] { run_gap(*args); });
}

}  // namespace teamtask::cli
