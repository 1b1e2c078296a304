#pragma once
// A connection to a running engine's operator server (docs/SERVER.md, docs/CLIENT.md):
// cpp-httplib's client behind a small interface, the token sent as a bearer token, with
// timeouts. A server that cannot be reached is one sentence naming the URL, never an
// exception or a library's message stack.
#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace csl::client {

struct ConnectionOptions {
  std::string url;                  // http://HOST:PORT (https too), no path
  std::string token;                // sent as "Authorization: Bearer TOKEN"; may be empty
  int connect_timeout_seconds = 5;  // --connect-timeout
  int read_timeout_seconds = 30;    // --read-timeout: an answer (or a stream's next bytes)
};

struct Reply {
  int status = 0;
  std::string body;
};

class Connection {
 public:
  // A connection to `options.url`, or nullopt with `error` for a URL that is not
  // http(s)://HOST[:PORT][/]. Nothing is sent yet.
  static std::optional<Connection> open(ConnectionOptions options, std::string& error);
  ~Connection();
  Connection(Connection&&) noexcept;
  Connection& operator=(Connection&&) noexcept;

  [[nodiscard]] const std::string& url() const;

  // One request. nullopt with `error` ("cannot reach the server at URL: ...") when no
  // answer came; any HTTP status is a Reply.
  std::optional<Reply> get(const std::string& path, std::string& error);
  std::optional<Reply> post(const std::string& path, const std::string& body,
                            const std::string& content_type, std::string& error);

  // A streamed GET (the event stream): `on_open` is called when its 200 header came,
  // `on_data` gets the body as it arrives and returns false to end it. `last_event_id`
  // (when not empty) is sent as Last-Event-ID. Returns
  // 0 when no answer came, 200 when the stream was open and has ended (`error` says why
  // when it broke or the server closed it), or the error status (with `error`).
  int stream(const std::string& path, const std::string& last_event_id, const std::function<void()>& on_open,
             const std::function<bool(std::string_view)>& on_data, std::string& error);

  // Closes the socket of a request in flight (from another thread): it ends at once.
  void stop();

 private:
  struct Impl;
  explicit Connection(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// The sentence of an error answer: its JSON "error" field, else "HTTP STATUS".
std::string error_message(const Reply& reply);

// A value percent-encoded for a query string (?name=VALUE).
std::string query_value(const std::string& value);

}  // namespace csl::client
