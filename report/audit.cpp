// The audit of results.csv rows: unverified rows, and verified objectives
// above a proved optimum or bound of their instance.

#include "report/audit.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <optional>

namespace teamtask::report {
namespace {

/// Shortest round-trip form, as results.csv writes numbers.
std::string number(double v) {
  char buffer[64];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, v);
  return error == std::errc() ? std::string(buffer, end) : std::string("?");
}

bool exceeds(double value, double reference) {
  return value > reference + kObjectiveTolerance * std::max(1.0, std::abs(reference));
}

/// The smallest proved optimum and the smallest proved bound of an instance,
/// with the rows that prove them.
struct Claims {
  const ResultRow* optimum = nullptr;
  const ResultRow* bound = nullptr;
};

}  // namespace

const char* to_string(FindingKind kind) {
  switch (kind) {
    case FindingKind::unverified:
      return "unverified";
    case FindingKind::above_optimum:
      return "above_optimum";
    case FindingKind::above_bound:
      return "above_bound";
  }
  return "unverified";
}

bool Audit::counts(const ResultRow& row) const {
  return row.verified && !contradicted.contains(row.instance);
}

Audit audit_results(const std::vector<ResultRow>& rows) {
  // Only verified rows prove anything: their optimum claims and bounds.
  std::map<std::string, Claims> claims;
  for (const ResultRow& row : rows) {
    if (!row.verified) continue;
    Claims& c = claims[row.instance];
    if (row.status == "optimal" && row.objective &&
        (c.optimum == nullptr || *row.objective < *c.optimum->objective)) {
      c.optimum = &row;
    }
    if (row.bound && (c.bound == nullptr || *row.bound < *c.bound->bound)) c.bound = &row;
  }
  Audit audit;
  for (const ResultRow& row : rows) {
    const Finding base{.line = row.line, .instance = row.instance, .method = row.key.label()};
    const std::string where = row.instance + ": " + row.key.label() + " (line " +
                              std::to_string(row.line) + ")";
    if (!row.verified) {
      Finding f = base;
      f.kind = FindingKind::unverified;
      if (row.status == "error") {
        f.message = where + ": the job failed" + (row.reason.empty() ? "" : " (" + row.reason + ")") +
                    "; left out of every statistic";
      } else {
        f.message = where + ": solution not verified (objective " +
                    (row.objective ? number(*row.objective) : std::string("none")) + ")" +
                    (row.reason.empty() ? "" : ": " + row.reason) + "; left out of every statistic";
      }
      audit.findings.push_back(std::move(f));
      continue;
    }
    if (!row.objective) continue;
    const Claims& c = claims[row.instance];
    // A verified objective above what another row proved: both rows named.
    const auto contradict = [&](const ResultRow* proof, double proved, FindingKind kind,
                                const char* what) {
      if (proof == nullptr || !exceeds(*row.objective, proved)) return;
      Finding f = base;
      f.kind = kind;
      f.message = where + ": verified objective " + number(*row.objective) + " exceeds the " +
                  what + " " + number(proved) + " proved by " + proof->key.label() + " (line " +
                  std::to_string(proof->line) + ")";
      audit.findings.push_back(std::move(f));
      audit.contradicted.insert(row.instance);
    };
    if (c.optimum != nullptr) contradict(c.optimum, *c.optimum->objective, FindingKind::above_optimum, "optimum");
    if (c.bound != nullptr) contradict(c.bound, *c.bound->bound, FindingKind::above_bound, "bound");
  }
  return audit;
}

std::vector<ResultRow> counted_rows(const std::vector<ResultRow>& rows, const Audit& audit) {
  std::vector<ResultRow> out;
  std::copy_if(rows.begin(), rows.end(), std::back_inserter(out),
               [&](const ResultRow& row) { return audit.counts(row); });
  return out;
}

}  // namespace teamtask::report
