#include "top_oracle.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <stdexcept>

namespace teamtask::testing {
namespace {

struct Top {
  int m = 0;
  double tmax = 0.0;
  std::vector<double> x, y;
  std::vector<int> score;
};

Top read_top(const std::string& file) {
  std::ifstream in(file);
  Top t;
  std::string key;
  int n = 0;
  if (!(in >> key >> n >> key >> t.m >> key >> t.tmax) || n < 2)
    throw std::invalid_argument(file + ": not a TOP file");
  t.x.resize(static_cast<std::size_t>(n));
  t.y.resize(static_cast<std::size_t>(n));
  t.score.resize(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    double s = 0.0;
    if (!(in >> t.x[static_cast<std::size_t>(k)] >> t.y[static_cast<std::size_t>(k)] >> s))
      throw std::invalid_argument(file + ": short");
    t.score[static_cast<std::size_t>(k)] = static_cast<int>(std::lround(s));
  }
  return t;
}

struct Set {
  std::uint32_t members;
  int score;
};

/// Best total of at most `left` pairwise disjoint sets from sets[from..],
/// none meeting `used` (sets sorted by score, decreasing).
void pack(const std::vector<Set>& sets, std::size_t from, std::uint32_t used, int left, int total,
          std::vector<std::size_t>& chosen, int& best, std::vector<std::size_t>& best_chosen) {
  if (total > best) {
    best = total;
    best_chosen = chosen;
  }
  if (left == 0) return;
  for (std::size_t k = from; k < sets.size(); ++k) {
    if (total + left * sets[k].score <= best) return;  // the rest score no more
    if ((sets[k].members & used) != 0) continue;
    chosen.push_back(k);
    pack(sets, k + 1, used | sets[k].members, left - 1, total + sets[k].score, chosen, best, best_chosen);
    chosen.pop_back();
  }
}

}  // namespace

TopOptimum top_optimum(const std::string& file) {
  const Top all = read_top(file);
  const int points = static_cast<int>(all.x.size());
  const auto raw = [&](int a, int b) {
    return std::hypot(all.x[static_cast<std::size_t>(a)] - all.x[static_cast<std::size_t>(b)],
                      all.y[static_cast<std::size_t>(a)] - all.y[static_cast<std::size_t>(b)]);
  };
  // Customers no path can visit: any path through j is at least as long as
  // start -> j -> end (triangle inequality; 1e-9 of slack for rounding).
  Top t{.m = all.m, .tmax = all.tmax, .x = {all.x.front()}, .y = {all.y.front()}, .score = {0}};
  std::vector<int> row{0};  // the file row of each kept point
  for (int j = 1; j + 1 < points; ++j) {
    if (raw(0, j) + raw(j, points - 1) > all.tmax + 1e-9) continue;
    t.x.push_back(all.x[static_cast<std::size_t>(j)]);
    t.y.push_back(all.y[static_cast<std::size_t>(j)]);
    t.score.push_back(all.score[static_cast<std::size_t>(j)]);
    row.push_back(j);
  }
  t.x.push_back(all.x.back());
  t.y.push_back(all.y.back());
  t.score.push_back(0);
  const int n = static_cast<int>(t.x.size()) - 2;  // kept customers 1..n; 0 start, n + 1 end
  if (n > 22) throw std::invalid_argument(file + ": too many reachable customers for the oracle");
  const auto dist = [&](int a, int b) {
    return std::hypot(t.x[static_cast<std::size_t>(a)] - t.x[static_cast<std::size_t>(b)],
                      t.y[static_cast<std::size_t>(a)] - t.y[static_cast<std::size_t>(b)]);
  };
  // len[S * n + j]: the shortest path from the start through every customer
  // of S, ending at customer j + 1 (in S). Held–Karp, in increasing S.
  const std::uint32_t full = 1u << n;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> len(static_cast<std::size_t>(full) * static_cast<std::size_t>(n), kInf);
  for (int j = 0; j < n; ++j) len[(std::size_t{1} << j) * n + j] = dist(0, j + 1);
  TopOptimum out;
  std::vector<Set> sets;
  for (std::uint32_t s = 1; s < full; ++s) {
    double shortest = kInf;
    for (int j = 0; j < n; ++j) {
      const double here = len[static_cast<std::size_t>(s) * n + j];
      if (!(here <= t.tmax)) continue;
      shortest = std::min(shortest, here + dist(j + 1, n + 1));
      for (int k = 0; k < n; ++k) {
        if ((s >> k) & 1u) continue;
        const std::uint32_t next = s | (1u << k);
        double& slot = len[static_cast<std::size_t>(next) * n + k];
        slot = std::min(slot, here + dist(j + 1, k + 1));
      }
    }
    if (shortest <= t.tmax) {
      int score = 0;
      for (int j = 0; j < n; ++j) score += ((s >> j) & 1u) ? t.score[static_cast<std::size_t>(j + 1)] : 0;
      sets.push_back({s, score});
    }
  }
  out.feasible_sets = static_cast<long long>(sets.size());
  std::stable_sort(sets.begin(), sets.end(), [](const Set& a, const Set& b) { return a.score > b.score; });
  std::vector<std::size_t> chosen, best_chosen;
  int best = 0;
  pack(sets, 0, 0, t.m, 0, chosen, best, best_chosen);
  out.score = best;
  for (const std::size_t k : best_chosen) {
    std::vector<int> path;
    for (int j = 0; j < n; ++j) {
      if ((sets[k].members >> j) & 1u) path.push_back(row[static_cast<std::size_t>(j + 1)]);
    }
    out.paths.push_back(path);
  }
  return out;
}

}  // namespace teamtask::testing
