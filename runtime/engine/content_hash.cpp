#include "runtime/engine/content_hash.h"

#include <fmt/format.h>

#include <cstdint>

namespace csl::runtime {

std::string content_hash(std::string_view text) {
  std::uint64_t h = 14695981039346656037ULL;
  for (char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ULL;
  }
  return fmt::format("{:016x}", h);
}

}  // namespace csl::runtime
