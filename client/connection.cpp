#include "client/connection.h"

#include <fmt/format.h>
#include <httplib.h>
#include <nlohmann/json.hpp>

#include <regex>

namespace csl::client {
namespace {

std::string describe(httplib::Error error) {
  switch (error) {
    case httplib::Error::Connection: return "cannot connect (is the engine running with --serve?)";
    case httplib::Error::ConnectionTimeout: return "the connection timed out";
    case httplib::Error::Read: return "the connection broke or timed out while reading the answer";
    case httplib::Error::Write: return "the connection broke while sending the request";
    case httplib::Error::Canceled: return "the request was cancelled";
    case httplib::Error::SSLConnection:
    case httplib::Error::SSLServerVerification: return "the TLS connection failed";
    default: return httplib::to_string(error);
  }
}

}  // namespace

struct Connection::Impl {
  ConnectionOptions options;
  httplib::Client http;
  explicit Impl(ConnectionOptions o) : options(std::move(o)), http(options.url) {
    http.set_connection_timeout(options.connect_timeout_seconds, 0);
    http.set_read_timeout(options.read_timeout_seconds, 0);
    http.set_write_timeout(options.read_timeout_seconds, 0);
    if (!options.token.empty()) http.set_bearer_token_auth(options.token);
  }
  std::string failure(httplib::Error error) const {
    return fmt::format("cannot reach the server at {}: {}", options.url, describe(error));
  }
};

std::optional<Connection> Connection::open(ConnectionOptions options, std::string& error) {
  while (!options.url.empty() && options.url.back() == '/') options.url.pop_back();
  static const std::regex kUrl(R"(https?://(\[[0-9A-Fa-f:.]+\]|[A-Za-z0-9.\-]+)(:[0-9]{1,5})?)");
  if (!std::regex_match(options.url, kUrl)) {
    error = fmt::format("'{}' is not a server URL: expected http://HOST:PORT", options.url);
    return std::nullopt;
  }
  return Connection(std::make_unique<Impl>(std::move(options)));
}

Connection::Connection(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Connection::~Connection() = default;
Connection::Connection(Connection&&) noexcept = default;
Connection& Connection::operator=(Connection&&) noexcept = default;

const std::string& Connection::url() const { return impl_->options.url; }

std::optional<Reply> Connection::get(const std::string& path, std::string& error) {
  httplib::Result result = impl_->http.Get(path);
  if (!result) {
    error = impl_->failure(result.error());
    return std::nullopt;
  }
  return Reply{result->status, result->body};
}

std::optional<Reply> Connection::post(const std::string& path, const std::string& body,
                                      const std::string& content_type, std::string& error) {
  httplib::Result result = impl_->http.Post(path, body, content_type);
  if (!result) {
    error = impl_->failure(result.error());
    return std::nullopt;
  }
  return Reply{result->status, result->body};
}

int Connection::stream(const std::string& path, const std::string& last_event_id,
                       const std::function<void()>& on_open,
                       const std::function<bool(std::string_view)>& on_data, std::string& error) {
  httplib::Headers headers;
  if (!last_event_id.empty()) headers.emplace("Last-Event-ID", last_event_id);
  int status = 0;
  std::string error_body;
  httplib::Result result = impl_->http.Get(
      path, headers,
      [&](const httplib::Response& response) {
        status = response.status;
        if (status == 200) on_open();
        return true;
      },
      [&](const char* data, std::size_t length) {
        if (status != 200) {  // an error answer: keep its (small) body for the message
          if (error_body.size() < 65536) error_body.append(data, length);
          return true;
        }
        return on_data(std::string_view(data, length));
      });
  if (status != 0 && status != 200) {
    error = error_message(Reply{status, error_body});
    return status;
  }
  if (status == 0) {
    error = impl_->failure(result ? httplib::Error::Read : result.error());
    return 0;
  }
  // The stream was open and has ended: on_data ended it (Canceled), or it broke or closed.
  if (!result && result.error() != httplib::Error::Canceled) {
    error = fmt::format("the event stream from {} was cut: {}", url(), describe(result.error()));
  } else if (result) {
    error = fmt::format("the server at {} closed the event stream", url());
  }
  return 200;
}

void Connection::stop() { impl_->http.stop(); }

std::string error_message(const Reply& reply) {
  const nlohmann::json j = nlohmann::json::parse(reply.body, nullptr, false);
  if (j.is_object() && j.contains("error") && j["error"].is_string()) {
    return fmt::format("{} (HTTP {})", j["error"].get<std::string>(), reply.status);
  }
  return fmt::format("HTTP {}", reply.status);
}

std::string query_value(const std::string& value) {
  return httplib::detail::encode_query_param(value);
}

}  // namespace csl::client
