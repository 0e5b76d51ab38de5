#pragma once
// The registry of solution methods behind `teamtask solve --method M`.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "model/problem.hpp"
#include "model/solution.hpp"

namespace teamtask::cli {

/// Largest --time-limit (s, about 31 years): longer limits overflow a clock deadline.
inline constexpr double kMaxTimeLimit = 1e9;

/// Options shared by the methods; each method reads those that apply to it.
struct MethodOptions {
  double time_limit_s = 60.0;  ///< wall-clock limit of exact methods (s)
  int threads = 1;             ///< worker threads (results never depend on it)
  int max_rounds = 0;          ///< CBBA/CNP round limit; 0 = the method's default
  /// exact/lp-bound deterministic work limits (docs/exact.md "Work limits"; 0: none).
  long long max_labels = 0;
  int max_nodes = 0;
  long long max_columns = 0;
  int max_cg_rounds = 0;
  bool bid_warping = false;    ///< CBBA bid warping (docs/spec.md §3)
  bool no_stale_release = false;  ///< CBBA: the seed's release rule alone (--no-stale-release)
  std::uint64_t seed = 1;      ///< random seed of stochastic methods (message loss...)
  bool subcontract = false;    ///< CNP: sub-contracting passes (--subcontract)
  double message_loss = 0.0;   ///< CNP: per-hop loss probability (--message-loss P)
  std::vector<std::string> fail;  ///< CNP: crash specs "ID" or "ID@T" (--fail, repeatable)
  std::string announce_order = "nearest";  ///< CNP recognition rule (--announce-order)
  std::string timing = "optimal";  ///< SGA/CNP insertion timing: optimal (eq. 2.2) or earliest (--timing)
  bool record_insertions = false;  ///< SGA/CBBA/CNP: keep every insertion for verify --timing
  bool retime = false;             ///< re-time every final path optimally (timing/retime.hpp)
  bool progress = false;           ///< CBBA: a progress line on stderr at most once a second
  std::string command;             ///< external: the program's command template (--command)
  double grace_s = 5.0;            ///< external: killed at --time-limit + --grace (s)
  /// external: the file the problem was read from (`solve`), given to the
  /// program as {instance}; empty (campaigns): a temporary copy is written.
  std::string instance_file;
  /// Problems with the options (empty: valid).
  std::vector<std::string> validate() const;
};

struct MethodInfo {
  std::string name;     ///< --method value
  std::string summary;  ///< one line for --help
  std::function<Solution(const Problem&, const MethodOptions&)> run;
};

/// Every method built into this executable.
const std::vector<MethodInfo>& methods();
/// The method called `name`, or nullptr.
const MethodInfo* find_method(const std::string& name);
/// "sga, cbba, ..." for messages.
std::string method_names();

}  // namespace teamtask::cli
