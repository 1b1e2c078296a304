#pragma once
// Deterministic random edits of a document, for the tests that compare two readers on
// inputs near a valid one. An LCG rather than <random>: the same numbers on every
// standard library, so a failing case is the same everywhere.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace csl::testing {

class TestRandom {
 public:
  explicit TestRandom(std::uint64_t seed) : state_(seed) {}
  // A number in [0, n).
  std::size_t below(std::size_t n) {
    state_ = state_ * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<std::size_t>((state_ >> 33) % n);
  }

 private:
  std::uint64_t state_;
};

// `seed` with one or two edits: a fragment inserted, up to 12 bytes erased, or up to 40
// bytes of the document copied elsewhere.
inline std::string random_markup_edit(const std::string& seed,
                                      const std::vector<std::string>& fragments,
                                      TestRandom& random) {
  std::string text = seed;
  for (int edits = 1 + static_cast<int>(random.below(2)); edits > 0; --edits) {
    std::size_t at = random.below(text.size());
    switch (random.below(3)) {
      case 0: text.insert(at, fragments[random.below(fragments.size())]); break;
      case 1: text.erase(at, 1 + random.below(12)); break;
      default: text.insert(at, text.substr(random.below(text.size()), random.below(40))); break;
    }
  }
  return text;
}

}  // namespace csl::testing
