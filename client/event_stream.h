#pragma once
// The operator server's event stream (docs/SERVER.md "Events", text/event-stream): a
// parser that cuts the bytes as they arrive into events, and the lines `cslc watch`
// prints for them: one per change, "TIME  WHAT  WHO".
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace csl::client {

struct StreamEvent {
  std::string id;     // empty when the event had none
  std::string type;   // "message" when it had no `event:` line
  std::string data;   // its data lines, joined by '\n'
};

// One event may be at most this large (the server's are a few KiB; a vehicles event of a
// large fleet is the largest). Fixed, like the server's own bounds.
inline constexpr std::size_t kMaxStreamEventBytes = std::size_t{16} << 20;

class EventStreamParser {
 public:
  // Adds bytes; returns the events they completed. Comment lines (": keep-alive") are
  // skipped. After an event larger than kMaxStreamEventBytes, failed() is true.
  std::vector<StreamEvent> feed(std::string_view bytes);
  [[nodiscard]] bool failed() const { return failed_; }

 private:
  std::string pending_;
  StreamEvent event_;
  bool has_field_ = false;
  bool failed_ = false;
};

// The lines of one event: a `cycle` gives a line per patch outcome, firing and task
// change; `resync` one line saying events were missed; the others (hello, vehicles)
// none. An event whose data is not the server's JSON gives one line saying so.
std::vector<std::string> event_lines(const StreamEvent& event);

// GET /api/v1/history's answer as the same lines, in time order (patches, then firings,
// then task changes within one cycle); nullopt with `error` when it is not that JSON.
std::optional<std::string> history_text(std::string_view body, std::string& error);

}  // namespace csl::client
