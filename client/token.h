#pragma once
// Where `cslc submit|state|watch|history` take the server's token from (docs/CLIENT.md):
// --token-file FILE (read without following a symbolic link), else --token (which every
// user of the machine sees in `ps`: a warning), else the CSL_TOKEN environment variable.
#include <cstddef>
#include <optional>
#include <string>

namespace csl::client {

// A token file holds one token (a line; surrounding blanks and the newline are dropped);
// larger files are refused. Fixed: the server's tokens are 64 hex digits.
inline constexpr std::size_t kMaxTokenFileBytes = 4096;

// The token of FILE, or nullopt with `error` (a missing file, a symbolic link, a
// directory, an empty file, more than kMaxTokenFileBytes, more than one line).
std::optional<std::string> read_token_file(const std::string& path, std::string& error);

}  // namespace csl::client
