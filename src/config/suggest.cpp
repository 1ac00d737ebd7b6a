#include "config/suggest.h"

#include <fmt/format.h>

#include <algorithm>
#include <limits>

namespace xquad {
namespace {

// Levenshtein distance: insertions, deletions and substitutions of one character each cost 1.
size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diag = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string UnknownKeyMessage(const std::string& key, const std::vector<std::string>& known) {
  std::string best;
  size_t best_d = std::numeric_limits<size_t>::max();
  for (const std::string& k : known) {
    const size_t d = EditDistance(key, k);
    if (d < best_d) {
      best_d = d;
      best = k;
    }
  }
  if (best_d <= std::max<size_t>(2, key.size() / 3)) return fmt::format("unknown key (did you mean '{}'?)", best);
  return fmt::format("unknown key (known here: {})", fmt::join(known, ", "));
}

}  // namespace xquad
