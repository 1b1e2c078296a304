#include "ir/checker_messages.h"

#include <algorithm>

#include "ir/net.h"

namespace csl::ir {

std::string describe(const Location& location) {
  if (location.line == 0) return "an unknown position";
  if (location.column == 0) return "line " + std::to_string(location.line);
  return std::to_string(location.line) + ":" + std::to_string(location.column);
}

std::size_t edit_distance(std::string_view a, std::string_view b, std::size_t cap) {
  std::size_t diff = a.size() > b.size() ? a.size() - b.size() : b.size() - a.size();
  if (diff > cap) return cap + 1;
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t prev = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t cur = row[j];
      std::size_t sub = prev + (a[i - 1] == b[j - 1] ? 0 : 1);
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, sub});
      prev = cur;
    }
  }
  return std::min(row[b.size()], cap + 1);
}

std::string known_ids_hint(std::string_view what, std::string_view wrong,
                           const std::vector<std::string>& candidates, std::size_t limit) {
  std::string out;
  if (candidates.empty()) {
    out += "; there are no ";
    out += what;
    return out;
  }
  out += "; ";
  out += what;
  out += " here are: ";  // the wording: "missions here are: 1"
  // The first few in natural order, without sorting them all (controllers can be large).
  std::vector<const std::string*> first(std::min(limit, candidates.size()));
  std::vector<const std::string*> all;
  all.reserve(candidates.size());
  for (const std::string& c : candidates) all.push_back(&c);
  std::partial_sort_copy(all.begin(), all.end(), first.begin(), first.end(),
                         [](const std::string* a, const std::string* b) { return natural_less(*a, *b); });
  for (std::size_t i = 0; i < first.size(); ++i) {
    if (i > 0) out += ", ";
    out += *first[i];
  }
  if (candidates.size() > limit) out += ", ... (" + std::to_string(candidates.size()) + " in all)";
  std::size_t cap = std::max<std::size_t>(1, wrong.size() / 3);
  const std::string* best = nullptr;
  std::size_t best_distance = cap + 1;
  for (const std::string& c : candidates) {
    std::size_t d = edit_distance(wrong, c, cap);
    if (d < best_distance) {
      best_distance = d;
      best = &c;
    }
  }
  if (best != nullptr) out += "; did you mean '" + *best + "'?";
  return out;
}

}  // namespace csl::ir
