// Registration of `sga` (docs/methods.md).

#include "solvers/method.hpp"
#include "solvers/sga/sga.hpp"

namespace teamtask::methods {
namespace {

struct SgaOptions {
  std::string timing = "optimal";
  bool record_insertions = false;
  bool retime = false;
};

}  // namespace

std::vector<Method> register_sga() {
  auto set = std::make_shared<OptionSet<SgaOptions>>();
  set->choice("timing", &SgaOptions::timing, {"optimal", "earliest"},
              "Start time of an insertion: optimal (eq. 2.2, the best time in the window) or "
              "earliest (docs/spec.md §3's t = lo); equal when rewards never increase");
  add_record_insertions(*set);
  add_retime(*set);
  return {make_method<SgaOptions>(
      "sga", "sequential greedy assignment (centralized reference, docs/spec.md §3)",
      Accepts{.moving_targets = true}, set,
      [](const Problem& p, const SgaOptions& o, const RunContext&) {
        return sga::solve(p, {.timing = o.timing == "earliest" ? scoring::InsertionTiming::earliest
                                                                : scoring::InsertionTiming::optimal,
                              .record_insertions = o.record_insertions});
      })};
}

}  // namespace teamtask::methods
