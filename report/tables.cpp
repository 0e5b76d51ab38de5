// Table cells from the summaries (format.hpp does every number).

#include "report/tables.hpp"

#include "report/format.hpp"

namespace teamtask::report {
namespace {

std::string count(std::size_t n) { return std::to_string(n); }

std::string exponent(const std::optional<PowerFit>& fit) {
  return fit ? format_number(fit->b) : std::string(kNoValue);
}

std::string statuses(const MethodSummary& m) {
  std::string out;
  for (const auto& [status, n] : m.statuses) {
    if (!out.empty()) out += ", ";
    out += status + " " + count(n);
  }
  return out;
}

}  // namespace

Table method_table(const ResultsSummary& summary) {
  Table t{.title = "Summary per method",
          .note =
              "Gaps are (reference - objective) / reference as written in results.csv; "
              "the mean and worst are over the rows that have a gap, whichever the "
              "reference (see the next table for the split). Every statistic leaves out "
              "the rows counted under 'Left out' (unverified, or an instance whose "
              "references are contradicted; see 'Rows left out').",
          .header = {"Method", "Rows", "Mean gap", "Worst gap", "Gaps vs optimum / bound",
                     "Median runtime", "Runtime exponent b", "Verified", "Left out", "Statuses"},
          .numeric = {false, true, true, true, true, true, true, true, true, false}};
  for (const MethodSummary& m : summary.methods) {
    t.rows.push_back({m.key.label(), count(m.rows), format_gap(m.mean_gap), format_gap(m.worst_gap),
                      count(m.gaps_vs_optimum) + " / " + count(m.gaps_vs_bound),
                      format_seconds(m.median_runtime), exponent(m.runtime_fit),
                      count(m.verified) + " / " + count(m.rows), count(m.left_out), statuses(m)});
  }
  return t;
}

Table reference_gap_table(const ResultsSummary& summary) {
  Table t{.title = "Gap by reference",
          .note =
              "A gap against a proved optimum is the true optimality gap; a gap against "
              "an upper bound (lp-bound or the best bound of exact) over-states it.",
          .header = {"Method", "Gaps vs proved optimum", "Mean gap vs optimum", "Gaps vs bound",
                     "Mean gap vs bound"},
          .numeric = {false, true, true, true, true}};
  for (const MethodSummary& m : summary.methods) {
    t.rows.push_back({m.key.label(), count(m.gaps_vs_optimum), format_gap(m.mean_gap_vs_optimum),
                      count(m.gaps_vs_bound), format_gap(m.mean_gap_vs_bound)});
  }
  return t;
}

Table family_table(const ResultsSummary& summary) {
  Table t{.title = "Mean gap per family and method",
          .note = "Mean over the instances of the family that have a gap for the method.",
          .header = {"Family"},
          .numeric = {false}};
  for (const MethodSummary& m : summary.methods) {
    t.header.push_back(m.key.label());
    t.numeric.push_back(true);
  }
  for (std::size_t f = 0; f < summary.families.size(); ++f) {
    std::vector<std::string> row = {summary.families[f]};
    for (const FamilyCell& cell : summary.family_gaps[f]) row.push_back(format_gap(cell.mean_gap));
    t.rows.push_back(std::move(row));
  }
  return t;
}

Table reference_table(const ResultsSummary& summary) {
  Table t{.title = "References per family",
          .note =
              "Which instances have a proved optimum (reference_kind = optimum) and which "
              "only a bound; the gaps of an instance are measured against its reference.",
          .header = {"Family", "Instances", "Proved optimum", "Bound only", "No reference",
                     "Contradicted"},
          .numeric = {false, true, true, true, true, true}};
  for (const FamilyReferences& r : summary.references) {
    t.rows.push_back({r.family, count(r.instances), count(r.with_optimum), count(r.with_bound),
                      count(r.without), count(r.contradicted)});
  }
  return t;
}

std::optional<Table> findings_table(const ResultsSummary& summary) {
  if (summary.audit.findings.empty()) return std::nullopt;
  Table t{.title = "Rows left out",
          .note =
              "Unverified rows, and verified objectives above a proved optimum or bound of "
              "their instance (tolerance 1e-6 max(1, |z|)): an error of a method, a bound "
              "or the model. Every row of a contradicted instance is left out of the "
              "statistics.",
          .header = {"Line", "Instance", "Method", "Finding", "Details"},
          .numeric = {true, false, false, false, false}};
  for (const Finding& f : summary.audit.findings) {
    t.rows.push_back({count(f.line), f.instance, f.method, to_string(f.kind), f.message});
  }
  return t;
}

Table rounds_table(const ResultsSummary& summary) {
  Table t{.title = "CBBA rounds against the bound",
          .note =
              "Bound min(N_t, L_t N_a) D with D the network diameter (Choi, Brunet and How "
              "2009); rows without rounds or diameter are left out.",
          .header = {"Method", "Runs", "Runs above the bound", "Largest rounds / bound"},
          .numeric = {false, true, true, true}};
  for (const RoundsCheck& r : summary.cbba_rounds) {
    t.rows.push_back(
        {r.key.label(), count(r.rows), count(r.above_bound), format_number(r.max_ratio)});
  }
  return t;
}

Table scaling_table(const std::vector<ScalingSummary>& summary) {
  Table t{
      .title = "Scaling summary",
      .note =
          "Exponents b of runtime ~ (N_a N_t)^b and peak RSS ~ (N_a N_t)^b by least "
          "squares in log-log space over the runs at the method's most frequent L_t; speed-up = "
          "median of (1-thread runtime) / "
          "(runtime with this many threads) over the same instance and seed.",
      .header = {"Method", "Threads", "Runs", "Largest N_a N_t", "L_t of the fit",
                 "Runtime exponent b", "Memory exponent b", "Peak RSS (MiB)", "Median speed-up"},
      .numeric = {false, true, true, true, true, true, true, true, true}};
  for (const ScalingSummary& s : summary) {
    std::optional<double> mib;
    if (s.max_peak_rss_kb) mib = *s.max_peak_rss_kb / 1024.0;
    t.rows.push_back(
        {s.key.label(), std::to_string(s.threads), count(s.runs), std::to_string(s.largest_size),
         std::to_string(s.size_bundle), exponent(s.runtime_fit), exponent(s.memory_fit),
         format_number(mib),
         s.median_speedup ? format_number(s.median_speedup) + "x" : std::string(kNoValue)});
  }
  return t;
}

}  // namespace teamtask::report
