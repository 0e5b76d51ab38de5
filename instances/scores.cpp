#include "instances/scores.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "instances/rng.hpp"

namespace teamtask::instances {
namespace {

constexpr std::array<std::pair<ScoreMode, const char*>, 6> kModes{{
    {ScoreMode::exponential, "exponential"},
    {ScoreMode::linear, "linear"},
    {ScoreMode::revisit_gaussian, "revisit-gaussian"},
    {ScoreMode::revisit_triangular, "revisit-triangular"},
    {ScoreMode::piecewise, "piecewise"},
    {ScoreMode::mixed, "mixed"},
}};

/// Times and rewards are rounded like the generators' other fields (1 decimal
/// for times, 3 significant-ish for slopes) so instances print compactly.
double round_to(double v, int decimals) {
  const double scale = std::pow(10.0, decimals);
  return std::round(v * scale) / scale;
}

double between(Rng& rng, double lo, double hi) { return lo + (hi - lo) * rng.uniform01(); }

ScoreFunction linear(const Task& t, Rng& rng) {
  const double width = std::max(1.0, t.end - t.start);
  const bool rising = rng.uniform01() < 0.25;
  const double slope = t.value / (width * between(rng, 0.5, 2.0));
  return {.kind = ScoreFunction::Kind::linear, .slope = round_to(rising ? -0.25 * slope : slope, 6)};
}

ScorePeak peak_in(const Task& t, Rng& rng, double lo_frac, double hi_frac) {
  const double width = std::max(1.0, t.end - t.start);
  return {.time = round_to(between(rng, t.start, t.end), 1),
          .width = round_to(std::max(1.0, width * between(rng, lo_frac, hi_frac)), 1), .weight = 1.0};
}

ScoreFunction gaussian(const Task& t, Rng& rng) {
  return {.kind = ScoreFunction::Kind::revisit, .shape = ScoreFunction::Shape::gaussian,
          .peaks = {peak_in(t, rng, 0.05, 0.25)}};
}

ScoreFunction triangular(const Task& t, Rng& rng) {
  ScoreFunction f{.kind = ScoreFunction::Kind::revisit, .shape = ScoreFunction::Shape::triangular};
  const int peaks = rng.uniform01() < 0.5 ? 1 : 2;
  for (int k = 0; k < peaks; ++k) f.peaks.push_back(peak_in(t, rng, 0.1, 0.4));
  return f;
}

ScoreFunction piecewise(const Task& t, Rng& rng) {
  ScoreFunction f{.kind = ScoreFunction::Kind::piecewise};
  const int n = 3 + static_cast<int>(rng.uniform01() * 3.0);  // 3..5
  const double width = t.end - t.start;
  for (int k = 0; k < n; ++k) {
    const double at = t.start + width * k / (n - 1);
    const double r = round_to(t.value * between(rng, 0.2, 1.0), 2);
    if (f.points.empty() || at > f.points.back().t) f.points.push_back({round_to(at, 1), r});
  }
  // Rounding may merge close times: keep them strictly increasing.
  f.points.erase(std::unique(f.points.begin(), f.points.end(),
                             [](const ScorePoint& a, const ScorePoint& b) { return !(b.t > a.t); }),
                 f.points.end());
  return f;
}

}  // namespace

const char* to_string(ScoreMode mode) {
  for (const auto& [m, name] : kModes) {
    if (m == mode) return name;
  }
  return "?";
}

std::optional<ScoreMode> parse_score_mode(const std::string& name) {
  for (const auto& [m, text] : kModes) {
    if (name == text) return m;
  }
  return std::nullopt;
}

std::vector<std::string> score_mode_names() {
  std::vector<std::string> names;
  for (const auto& entry : kModes) names.emplace_back(entry.second);
  return names;
}

namespace detail {

void draw_scores(std::vector<Task>& tasks, ScoreMode mode, Rng& rng) {
  if (mode == ScoreMode::exponential) return;
  for (Task& t : tasks) {
    ScoreMode kind = mode;
    if (mode == ScoreMode::mixed) kind = kModes[1 + static_cast<std::size_t>(rng.uniform01() * 4.0)].first;
    switch (kind) {
      case ScoreMode::linear: t.score = linear(t, rng); break;
      case ScoreMode::revisit_gaussian: t.score = gaussian(t, rng); break;
      case ScoreMode::revisit_triangular: t.score = triangular(t, rng); break;
      case ScoreMode::piecewise: t.score = piecewise(t, rng); break;
      case ScoreMode::exponential:
      case ScoreMode::mixed: break;
    }
  }
}

}  // namespace detail
}  // namespace teamtask::instances
