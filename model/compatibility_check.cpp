#include "model/compatibility_check.hpp"

#include <algorithm>
#include <cctype>
#include <set>
#include <vector>

#include "model/message_text.hpp"

namespace teamtask {
namespace {
std::string lowered(const std::string& s) {
  std::string out = s;
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

}  // namespace

int edit_distance(const std::string& a_in, const std::string& b_in) {
  const std::string a = lowered(a_in);
  const std::string b = lowered(b_in);
  const std::size_t n = a.size();
  const std::size_t m = b.size();
  // d[i][j]: distance between a[0..i) and b[0..j); three rows suffice.
  std::vector<int> before(m + 1), previous(m + 1), current(m + 1);
  for (std::size_t j = 0; j <= m; ++j) previous[j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= n; ++i) {
    current[0] = static_cast<int>(i);
    for (std::size_t j = 1; j <= m; ++j) {
      const int substitution = previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      int best = std::min({previous[j] + 1, current[j - 1] + 1, substitution});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        best = std::min(best, before[j - 2] + 1);
      }
      current[j] = best;
    }
    std::swap(before, previous);
    std::swap(previous, current);
  }
  return previous[m];
}

bool looks_like_misspelling(const std::string& listed, const std::string& used) {
  const int longest = static_cast<int>(std::max(listed.size(), used.size()));
  const int distance = edit_distance(listed, used);
  const int allowed = longest <= 4 ? 1 : 2;
  return distance <= allowed && 2 * distance < longest;
}

std::vector<std::string> compatibility_warnings(const Problem& problem) {
  std::vector<std::string> warnings;
  const auto& table = problem.data().compatibility;
  if (!table) return warnings;
  std::set<std::string> used;
  for (const Task& t : problem.tasks()) used.insert(t.type);
  for (const auto& [agent_type, listed] : *table) {
    for (std::size_t k = 0; k < listed.size(); ++k) {
      if (used.contains(listed[k])) continue;
      const std::string* closest = nullptr;
      int closest_distance = 0;
      for (const std::string& u : used) {
        if (!looks_like_misspelling(listed[k], u)) continue;
        const int d = edit_distance(listed[k], u);
        if (closest == nullptr || d < closest_distance) {
          closest = &u;
          closest_distance = d;
        }
      }
      if (closest == nullptr) continue;
      warnings.push_back(member_path("compatibility", agent_type) + "[" + std::to_string(k) + "]: task type " +
                         quoted_for_message(listed[k]) + " is used by no task; did you mean " +
                         quoted_for_message(*closest) + "?");
    }
  }
  return warnings;
}

}  // namespace teamtask
