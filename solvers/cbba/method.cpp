// Registration of `cbba` (docs/methods.md).

#include <chrono>
#include <iostream>
#include <limits>

#include "solvers/cbba/cbba.hpp"
#include "solvers/method.hpp"

namespace teamtask::methods {
namespace {

struct CbbaOptions {
  int threads = 1;
  int max_rounds = 0;
  bool bid_warping = false;
  bool no_stale_release = false;
  bool record_insertions = false;
  bool progress = false;
  bool retime = false;
};

/// `--progress`: "cbba: round R, A of N agents changed, T s" on stderr, at
/// most once a second, and once more at the end.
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

}  // namespace

std::vector<Method> register_cbba() {
  auto set = std::make_shared<OptionSet<CbbaOptions>>();
  add_threads(*set);
  set->integer("max-rounds", &CbbaOptions::max_rounds, 0, std::numeric_limits<int>::max(),
               "Round limit (0: max(1000, 4 min(N_t, L_t N_a) D + 10), docs/cbba.md)");
  set->flag("bid-warping", &CbbaOptions::bid_warping,
            "Bid min(c_ij, previous bid) so that the 'path' fuel model converges");
  set->flag("no-stale-release", &CbbaOptions::no_stale_release,
            "The seed's release rule alone, without the release of stale choices (docs/cbba.md); "
            "CBBA may then settle below SGA under constant fuel");
  add_record_insertions(*set);
  set->flag("progress", &CbbaOptions::progress,
            "Report the round and the number of agents still changing on stderr, at most once a "
            "second (long runs)");
  add_retime(*set);
  Accepts accepts{.moving_targets = true, .needs_connected_network = true};
  return {make_method<CbbaOptions>(
      "cbba", "consensus-based bundle algorithm (decentralized, docs/spec.md §3)", accepts, set,
      [](const Problem& p, const CbbaOptions& o, const RunContext& context) {
        cbba::Options c{.threads = o.threads,
                        .max_rounds = o.max_rounds,
                        .bid_warping = o.bid_warping,
                        .release_stale = !o.no_stale_release,
                        .record_insertions = o.record_insertions,
                        .stop = context.stop};
        if (o.progress) c.on_round = round_progress(p.num_agents());
        return cbba::solve(p, c);
      })};
}

}  // namespace teamtask::methods
