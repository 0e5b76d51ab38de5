#include "cli/campaign/metadata.hpp"

#include <unistd.h>

#include <ctime>
#include <filesystem>

#include "cli/build_info.hpp"
#include "cli/campaign/results.hpp"
#include "io/json_io.hpp"
#include "model/error.hpp"

namespace teamtask::cli::campaign {

using nlohmann::json;

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

std::string host_name() {
  char name[256] = {};
  if (gethostname(name, sizeof name - 1) != 0 || name[0] == '\0') return "unknown";
  return name;
}

Metadata::Metadata(std::string file, const std::string& campaign, const std::string& preset,
                   const std::string& config_json, const RunInfo& run)
    : file_(std::move(file)) {
  json runs = json::array();
  if (std::filesystem::exists(file_)) {
    json old;
    try {
      old = json::parse(io::read_file(file_));
    } catch (const json::parse_error& e) {
      throw InputError(file_ + ": invalid JSON at byte " + std::to_string(e.byte) +
                       "; remove it or choose another --out");
    }
    if (!old.is_object() || !old.contains("runs") || !old.at("runs").is_array()) {
      throw InputError(file_ + ": runs: expected a list (is this a campaign.json?); remove it "
                       "or choose another --out");
    }
    runs = old.at("runs");
  }
  json config = json::parse(config_json, nullptr, false);
  if (config.is_discarded()) config = nullptr;
  doc_ = {{"format", kResultsFormat},
          {"campaign", campaign},
          {"preset", preset.empty() ? json(nullptr) : json(preset)},
          {"config", config}};
  runs.push_back({{"tool", "teamtask"},
                  {"version", kToolVersion},
                  {"commit", kGitCommit},
                  {"host", host_name()},
                  {"started", utc_now()},
                  {"ended", nullptr},
                  {"ranks", run.ranks},
                  {"threads", run.threads},
                  {"jobs", run.jobs},
                  {"pending", run.pending},
                  {"failed", nullptr},
                  {"findings", nullptr}});
  doc_["runs"] = std::move(runs);
}

void Metadata::set_pending(std::size_t pending) { doc_["runs"].back()["pending"] = pending; }

void Metadata::write() const { io::write_file_atomic(file_, doc_.dump(2) + "\n"); }

void Metadata::finish(std::size_t failed, std::size_t findings) {
  json& run = doc_["runs"].back();
  run["ended"] = utc_now();
  run["failed"] = failed;
  run["findings"] = findings;
  write();
}

}  // namespace teamtask::cli::campaign
