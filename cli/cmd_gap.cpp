// `teamtask gap INSTANCE SOLUTION... [--reference FILE] [--csv]`: optimality
// gaps (docs/report.md, "teamtask gap"). Per solution: instance, method,
// objective, reference (optimum or upper bound), gap = (reference -
// objective) / reference, status.
//
// Every solution is re-checked with verify::check, and only a verified
// solution can be a reference: the --reference file's objective when its
// status is `optimal`, else its `bound`; without --reference, the smallest
// optimum among the verified solutions with status `optimal`, else their
// smallest `bound`. An infeasible solution is listed as INVALID with no gap.
// A verified objective above the reference, or above any verified solution's
// proved optimum or bound, by more than 1e-6 max(1, |z|), is a contradiction
// (a false optimum, a wrong bound, import or model): its row shows
// `above_optimum` or `above_bound` instead of a (negative) gap, a message
// names both numbers and both files, and the exit status is 1. Exit 2 on bad
// input or when no reference exists.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/arguments.hpp"
#include "cli/commands.hpp"
#include "cli/instance_file.hpp"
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

/// The reference a record offers: its objective (as verified: `objective`)
/// when optimal, else its bound.
std::optional<Reference> reference_of(const SolutionRecord& r, double objective,
                                      const std::string& file) {
  if (r.status == Status::optimal) return Reference{objective, "optimum", file};
  if (r.bound) return Reference{*r.bound, "bound", file};
  return std::nullopt;
}

std::string number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

/// The record of `file` when verify::check accepts it; a message otherwise.
struct Checked {
  SolutionRecord record;
  verify::CheckReport check;
  std::string file;
};

Checked check_file(const Problem& problem, const std::string& file) {
  SolutionRecord record = io::read_solution(file);
  verify::CheckReport check = verify::check(problem, record);
  return {std::move(record), std::move(check), file};
}

std::string violation_text(const Checked& c) {
  return std::string(verify::to_string(c.check.violation->kind)) + ": " + c.check.violation->message;
}

/// Does `value` exceed `limit` beyond the objective tolerance?
bool exceeds(double value, double limit) {
  return value > limit + verify::kObjectiveTolerance * std::max(1.0, std::abs(limit));
}

void run_gap(const GapArgs& args) {
  const Problem problem = read_instance(args.instance);
  std::vector<Checked> solutions;
  for (const std::string& file : args.solutions) solutions.push_back(check_file(problem, file));

  // Every proved claim of a verified solution: the smallest optimum and bound.
  std::optional<Reference> optimum, bound;
  auto claim = [&](const Checked& c) {
    if (!c.check.ok()) return;
    if (c.record.status == Status::optimal && (!optimum || c.check.objective < optimum->value)) {
      optimum = Reference{c.check.objective, "optimum", c.file};
    }
    if (c.record.bound && (!bound || *c.record.bound < bound->value)) {
      bound = Reference{*c.record.bound, "bound", c.file};
    }
  };
  for (const Checked& c : solutions) claim(c);

  std::optional<Reference> ref;
  if (!args.reference.empty()) {
    const Checked given = check_file(problem, args.reference);
    if (!given.check.ok()) {
      std::cerr << "teamtask gap: " << args.reference << ": the reference is not verified: "
                << violation_text(given) << "\n";
      throw VerificationFailed{};
    }
    ref = reference_of(given.record, given.check.objective, args.reference);
    if (!ref) {
      throw InputError(args.reference + ": status: expected 'optimal' or a non-null bound for a "
                       "reference solution");
    }
    claim(given);
  } else {
    ref = optimum ? optimum : bound;
    if (!ref) {
      std::string unverified;
      for (const Checked& c : solutions) {
        if (!c.check.ok() && reference_of(c.record, c.record.objective, c.file)) unverified += " " + c.file;
      }
      throw InputError("gap: no reference: none of the verified solutions is optimal or has a "
                       "bound" +
                       (unverified.empty() ? std::string()
                                           : " (not verified, so no reference:" + unverified + ")") +
                       "; pass --reference FILE");
    }
  }

  const char* sep = args.csv ? "," : "  ";
  if (args.csv) {
    std::cout << "instance,method,objective,reference,reference_kind,gap,status,file\n";
  } else {
    std::printf("%-28s %-12s %14s %14s %-8s %10s  %-13s\n", "instance", "method", "objective",
                "reference", "kind", "gap", "status");
  }
  bool contradicted = false;
  for (const Checked& c : solutions) {
    const SolutionRecord& r = c.record;
    std::string gap = "-";
    std::string status = to_string(r.status);
    if (!c.check.ok()) {
      status = "INVALID";
      std::cerr << "teamtask gap: " << c.file << ": " << violation_text(c) << "\n";
    } else {
      // Above a proved optimum or bound: a contradiction, never a negative gap.
      std::optional<Reference> broken;
      for (const std::optional<Reference>& limit : {ref, optimum, bound}) {
        if (limit && !broken && exceeds(c.check.objective, limit->value)) broken = limit;
      }
      if (broken) {
        contradicted = true;
        status = "above_" + broken->kind;
        std::cerr << "teamtask gap: " << c.file << ": verified objective "
                  << shortest_number(c.check.objective) << " exceeds the " << broken->kind << " "
                  << shortest_number(broken->value) << " of " << broken->origin << "\n";
      } else if (ref->value != 0.0) {
        gap = number((ref->value - c.check.objective) / ref->value);
      } else if (c.check.objective == 0.0) {
        gap = "0";
      }
    }
    const std::string objective = c.check.ok() ? number(c.check.objective) : number(r.objective);
    if (args.csv) {
      std::cout << problem.name() << sep << r.method << sep << objective << sep
                << number(ref->value) << sep << ref->kind << sep << (gap == "-" ? "" : gap) << sep
                << status << sep << c.file << "\n";
    } else {
      std::printf("%-28s %-12s %14s %14s %-8s %10s  %-13s\n", problem.name().c_str(),
                  r.method.c_str(), objective.c_str(), number(ref->value).c_str(),
                  ref->kind.c_str(), gap.c_str(), status.c_str());
    }
  }
  std::cout.flush();
  if (contradicted) throw VerificationFailed{};
}

}  // namespace

void add_gap(CLI::App& app) {
  auto args = std::make_shared<GapArgs>();
  CLI::App* cmd = app.add_subcommand(
      "gap",
      "Optimality gaps: per solution objective, reference (optimum or bound), "
      "gap = (reference - objective) / reference, status.\n"
      "Reference: --reference FILE (its objective if optimal, else its bound), else the "
      "smallest optimum among the verified solutions given, else their smallest bound; only a "
      "verified solution is a reference. Exit 1 when a verified objective exceeds a proved "
      "optimum or bound (the row says above_optimum or above_bound instead of a gap).");
  cmd->add_option("instance", args->instance, "Instance file")->required();
  cmd->add_option("solutions", args->solutions, "Solution files")->required();
  cmd->add_option("--reference", args->reference,
                  "Solution file whose optimum (status optimal) or bound is the reference");
  cmd->add_flag("--csv", args->csv, "Comma-separated output with a header line");
  cmd->callback([args] { run_gap(*args); });
}

}  // namespace teamtask::cli
