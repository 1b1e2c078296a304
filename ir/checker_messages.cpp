#include "ir/checker_messages.h"

#include <algorithm>
#include <cctype>

#include "ir/net.h"

namespace csl::ir {

std::string Words::element(ElementKind kind) const {
  std::string word(to_string(kind));
  if (text_) {
    for (char& c : word) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return word;
}

std::string Words::point(std::size_t index) const {
  return either("POINT ", "point ") + std::to_string(index + 1);
}

std::string describe(const Location& location) {
  if (location.line == 0) return "an unknown position";
  if (location.column == 0) return "line " + std::to_string(location.line);
  return std::to_string(location.line) + ":" + std::to_string(location.column);
}

std::size_t edit_distance(std::string_view a, std::string_view b, std::size_t cap) {
  std::size_t diff = a.size() > b.size() ? a.size() - b.size() : b.size() - a.size();
  if (diff > cap) return cap + 1;
  // Three rows of the dynamic programme: i-2, i-1, i (the transposition looks two back).
  std::vector<std::size_t> before(b.size() + 1), previous(b.size() + 1), row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) previous[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      row[j] = std::min({previous[j] + 1, row[j - 1] + 1, previous[j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        row[j] = std::min(row[j], before[j - 2] + 1);
      }
    }
    std::swap(before, previous);
    std::swap(previous, row);
  }
  return std::min(previous[b.size()], cap + 1);
}

const std::string* closest_name(std::string_view wrong, const std::vector<std::string>& candidates) {
  const std::size_t cap = wrong.size() / 3;
  if (cap == 0) return nullptr;
  const std::string* best = nullptr;
  std::size_t best_distance = cap + 1;
  for (const std::string& c : candidates) {
    std::size_t d = edit_distance(wrong, c, cap);
    if (d < best_distance || (d == best_distance && best != nullptr && natural_less(c, *best))) {
      best_distance = d;
      best = &c;
    }
  }
  return best_distance <= cap ? best : nullptr;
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
  if (const std::string* best = closest_name(wrong, candidates)) out += "; did you mean '" + *best + "'?";
  return out;
}

}  // namespace csl::ir
