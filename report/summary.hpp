#pragma once
// The numbers of the report, computed from results.csv rows only.

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "report/audit.hpp"
#include "report/results.hpp"
#include "report/stats.hpp"

namespace teamtask::report {

/// Per (method, options): the summary table row.
struct MethodSummary {
  MethodKey key;
  std::size_t rows = 0;                                       ///< rows (instances solved)
  std::size_t left_out = 0;                                   ///< rows the statistics do not use (audit.hpp)
  std::size_t gaps = 0;                                       ///< rows with a gap
  std::size_t gaps_vs_optimum = 0;                            ///< of which against a proved optimum
  std::size_t gaps_vs_bound = 0;                              ///< of which against a bound
  std::optional<double> mean_gap;                             ///< over every row with a gap
  std::optional<double> worst_gap;                            ///< largest gap
  std::optional<double> mean_gap_vs_optimum;                  ///< over gaps against proved optima
  std::optional<double> mean_gap_vs_bound;                    ///< over gaps against bounds
  std::optional<double> median_runtime;                       ///< seconds, over rows with a runtime
  std::size_t verified = 0;                                   ///< rows with verified = yes
  std::vector<std::pair<std::string, std::size_t>> statuses;  ///< status -> rows, kStatuses order
  std::optional<PowerFit> runtime_fit;                        ///< runtime_s ~ N_t^b
  std::optional<double> mean_messages_per_task;               ///< mean of messages / N_t
};

/// Mean gap of one (family, method) cell.
struct FamilyCell {
  std::optional<double> mean_gap;  ///< nullopt when no row of the cell has a gap
  std::size_t gaps = 0;            ///< rows with a gap
};

/// How the instances of a family are referenced.
struct FamilyReferences {
  std::string family;
  std::size_t instances = 0;     ///< distinct instance names
  std::size_t with_optimum = 0;  ///< some row gives a proved optimum
  std::size_t with_bound = 0;    ///< only a bound is known
  std::size_t without = 0;       ///< no reference
  std::size_t contradicted = 0;  ///< a verified objective above a proved optimum or bound
};

/// CBBA rounds against min(N_t, L_t N_a) D, per CBBA variant.
struct RoundsCheck {
  MethodKey key;
  std::size_t rows = 0;             ///< rows with rounds and a diameter
  std::size_t above_bound = 0;      ///< rows whose rounds exceed the bound
  std::optional<double> max_ratio;  ///< largest rounds / bound
};

struct ResultsSummary {
  std::size_t rows = 0;                              ///< lines of results.csv
  std::size_t instances = 0;                         ///< distinct instance names
  std::vector<MethodSummary> methods;                ///< in display order
  std::vector<std::string> families;                 ///< sorted
  std::vector<std::vector<FamilyCell>> family_gaps;  ///< [family][method]
  std::vector<FamilyReferences> references;          ///< per family
  std::vector<RoundsCheck> cbba_rounds;              ///< per CBBA variant
  Audit audit;                                       ///< rows left out, and why
};

/// The display order of methods: the method registry's order, passed in by
/// the caller (report/ does not depend on solvers/; the CLI passes
/// methods::list()'s names, docs/methods.md).
using MethodOrder = std::vector<std::string>;

/// Methods in display order: those of `order` in its order, then any other
/// alphabetically; within a method, options alphabetically with the plain
/// method first.
std::vector<MethodKey> ordered_methods(const std::vector<ResultRow>& rows, const MethodOrder& order);

/// The CBBA convergence bound min(N_t, L_t N_a) * D (Choi, Brunet & How
/// 2009, Thm. 1) of a row; nullopt without a diameter.
std::optional<double> cbba_round_bound(const ResultRow& row);

/// Everything the tables show. Every statistic (gaps, runtimes, fits,
/// messages, family means, references, CBBA rounds) is over the rows that
/// Audit::counts admits; `rows`, `verified` and the status counts are over
/// all rows. Never throws.
ResultsSummary summarise(const std::vector<ResultRow>& rows, const MethodOrder& order);

}  // namespace teamtask::report
