#pragma once
// The LSP base protocol: messages framed by a `Content-Length: N` header, then N bytes
// of JSON (UTF-8). Over any stream, so tests can drive the server in-process.
#include <cstddef>
#include <iosfwd>
#include <optional>
#include <string>

namespace csl::editor {

// The next message's body; nothing at the end of the stream or on a broken header.
// Bodies larger than max_bytes are refused (skipped) and reported as nothing.
std::optional<std::string> read_message(std::istream& in, std::size_t max_bytes = std::size_t{64} << 20);
void write_message(std::ostream& out, const std::string& body);

}  // namespace csl::editor
