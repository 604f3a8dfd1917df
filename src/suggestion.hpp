#pragma once
// "Did you mean" for misspelt names: shared by the mission loader (keys) and the parameter
// resolver (key paths). Internal to src/.

#include <algorithm>
#include <string>
#include <vector>

namespace mslv::detail {

/// Levenshtein distance between two strings.
inline std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

/// The option closest to `word`, or "" when none is within max(2, |word|/3) edits.
inline std::string closest(const std::string& word, const std::vector<std::string>& options) {
  std::string best;
  std::size_t best_d = std::string::npos;
  for (const auto& o : options) {
    const std::size_t d = edit_distance(word, o);
    if (d < best_d) { best_d = d; best = o; }
  }
  if (best.empty() || best_d == 0 || best_d > std::max<std::size_t>(2, word.size() / 3)) return "";
  return best;
}

/// "; did you mean 'x'?" for the option closest to `word`, or "".
inline std::string suggest(const std::string& word, const std::vector<std::string>& options) {
  const std::string best = closest(word, options);
  return best.empty() ? "" : "; did you mean '" + best + "'?";
}

}  // namespace mslv::detail
