#pragma once
// The ids of the event stream (docs/SERVER.md, "Events"): "EPOCH-N", where N counts the
// process's events (1, 2, ...) and EPOCH is drawn at random when the server starts. The
// epoch is what tells a Last-Event-ID of this process from one of a process before a
// restart, whose numbers start at 1 again and would otherwise be taken as this one's.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace csl::server {

// A fresh epoch: 8 hex digits from the system's randomness ("" if there is none).
std::string new_event_epoch();

std::string format_event_id(std::string_view epoch, std::int64_t number);

// N of "EPOCH-N" when EPOCH is `epoch` and N a number >= 0; nullopt for any other text
// (an id of another process, or not an id): the stream then answers `resync`.
std::optional<std::int64_t> parse_event_id(std::string_view epoch, std::string_view text);

}  // namespace csl::server
