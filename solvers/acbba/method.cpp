// Registration of `acbba` (docs/methods.md).

#include <cmath>
#include <limits>
#include <string>

#include "model/error.hpp"

#include "solvers/acbba/acbba.hpp"
#include "solvers/method.hpp"

namespace teamtask::methods {
namespace {

/// A finite number >= 0 (the whole text); throws InputError naming `option`.
double parse_finite_non_negative(const std::string& text, const std::string& option) {
  std::size_t used = 0;
  double value = -1.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || text.empty() || !std::isfinite(value) || value < 0.0) {
    throw InputError(option + ": expected auto or a finite number of seconds >= 0, got '" + text + "'");
  }
  return value;
}

struct AcbbaOptions {
  std::string latency = "1";
  double loss = 0.0;
  double bandwidth = 0.0;
  std::string link_flaps = "none";
  std::uint64_t seed = 1;
  double heartbeat = 0.0;
  double max_time = 0.0;
  long long max_messages = 0;
  std::string batch = "auto";
  std::string relay = "pruned";
  bool no_stale_release = false;
  bool idle_heartbeat = false;
  std::string heartbeat_mode = "full";
  std::string digest_settle = "auto";
  bool retime = false;
};

}  // namespace

std::vector<Method> register_acbba() {
  auto set = std::make_shared<OptionSet<AcbbaOptions>>();
  add_network_options(*set);
  set->number("heartbeat", &AcbbaOptions::heartbeat, 0.0, kMaxTimeLimit, false, false,
              "Heartbeat period in simulated s: every agent re-broadcasts its whole view, empty entries "
              "included, or its block digests with --heartbeat-mode digest (0: 10 x the mean latency, 1 s "
              "when that is 0; docs/acbba.md)");
  set->flag("idle-heartbeat", &AcbbaOptions::idle_heartbeat,
            "An agent that broadcast an update within the last heartbeat period, and has seen no loss, "
            "skips its heartbeat: fewer heartbeats while busy, slower repair of the first losses "
            "(docs/acbba.md \"Idle heartbeats\")");
  set->choice("heartbeat-mode", &AcbbaOptions::heartbeat_mode, {"full", "digest"},
              "full: a heartbeat carries the whole view; digest: one 64-bit hash per block of 64 tasks, "
              "and a neighbour whose block differs (and has settled) broadcasts the block's entries "
              "(anti-entropy; docs/acbba.md \"Digest heartbeats\")");
  set->text("digest-settle", &AcbbaOptions::digest_settle,
            [](const std::string& v) {
              if (v != "auto") (void)parse_finite_non_negative(v, "--digest-settle");
            },
            "auto, or simulated s: with --heartbeat-mode digest an agent answers a differing block only "
            "when its own block has not changed for that long (auto: the hold time, 3 x the mean latency, "
            "a tenth of the period when that mean is 0; docs/acbba.md \"Digest heartbeats\")");
  set->number("max-time", &AcbbaOptions::max_time, 0.0, kMaxTimeLimit, false, false,
              "Simulated-time budget in s (0: 1000 heartbeat periods); not_converged when reached");
  set->integer("max-messages", &AcbbaOptions::max_messages, 0, std::numeric_limits<long long>::max(),
               "Budget of hop transmissions (0: 10^8, a guard against memory exhaustion); not_converged when reached");
  set->text("batch", &AcbbaOptions::batch,
            [](const std::string& v) {
              if (v != "auto") (void)parse_finite_non_negative(v, "--batch");
            },
            "auto, or simulated s an agent waits after a delivery before it rebuilds and "
            "broadcasts, batching what arrives meanwhile (auto: the latency's spread, 0 for a fixed "
            "latency; docs/acbba.md \"Batching\")");
  set->choice("relay", &AcbbaOptions::relay, {"flood", "pruned"},
              "flood: every rebroadcast of the table goes out; pruned: an agent skips relaying an "
              "entry whose sender's broadcast reached all its neighbours (on a full network: every "
              "relay; RFC 3626 multipoint relays), flooding when links flap (docs/acbba.md \"Relay pruning\")");
  set->flag("no-stale-release", &AcbbaOptions::no_stale_release,
            "The seed's release rule alone, without the release of stale choices (docs/cbba.md)");
  add_retime(*set);
  Accepts accepts{.moving_targets = true, .needs_connected_network = true};
  return {make_method<AcbbaOptions>(
      "acbba", "asynchronous CBBA on the network model (event-driven, docs/acbba.md)", accepts, set,
      [](const Problem& p, const AcbbaOptions& o, const RunContext& context) {
        acbba::Options a{.network = network_config(o),
                         .heartbeat_s = o.heartbeat,
                         .idle_heartbeat = o.idle_heartbeat,
                         .heartbeat_mode = o.heartbeat_mode == "digest" ? acbba::HeartbeatMode::digest
                                                                        : acbba::HeartbeatMode::full,
                         .digest_settle_s = o.digest_settle == "auto"
                                                ? -1.0
                                                : parse_finite_non_negative(o.digest_settle, "--digest-settle"),
                         .max_time_s = o.max_time,
                         .max_messages = o.max_messages,
                         .batch_s = o.batch == "auto" ? -1.0 : parse_finite_non_negative(o.batch, "--batch"),
                         .relay = o.relay == "pruned" ? acbba::Relay::pruned : acbba::Relay::flood,
                         .release_stale = !o.no_stale_release,
                         .stop = context.stop};
        return acbba::solve(p, a);
      })};
}

}  // namespace teamtask::methods
