#include "client/token.h"

#include <fmt/format.h>

#include "support/file_reader.h"

namespace csl::client {

std::optional<std::string> read_token_file(const std::string& path, std::string& error) {
  FileReadOptions options;
  options.max_bytes = kMaxTokenFileBytes;
  options.follow_symlinks = false;  // a link planted in a shared folder cannot redirect it
  FileContents file = read_file(path, options);
  if (file.error) {
    error = "--token-file: " + *file.error;
    return std::nullopt;
  }
  std::string token = std::move(file.text);
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  while (!token.empty() && blank(token.back())) token.pop_back();
  std::size_t first = 0;
  while (first < token.size() && blank(token[first])) ++first;
  token.erase(0, first);
  if (token.empty()) {
    error = fmt::format("--token-file: '{}' is empty", path);
    return std::nullopt;
  }
  if (token.find_first_of("\r\n") != std::string::npos) {
    error = fmt::format("--token-file: '{}' has more than one line; it holds one token", path);
    return std::nullopt;
  }
  return token;
}

}  // namespace csl::client
