#pragma once
// A content hash for journal records: 64-bit FNV-1a as 16 hex digits. It identifies a
// file's text (was the same 3.xml seen again?), it is not a cryptographic checksum.
#include <string>
#include <string_view>

namespace csl::runtime {

std::string content_hash(std::string_view text);

}  // namespace csl::runtime
