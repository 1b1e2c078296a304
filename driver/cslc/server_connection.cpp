#include "driver/cslc/server_connection.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cstdlib>

#include "client/token.h"
#include "driver/cslc/session.h"

namespace csl::driver {

void add_server_connection_options(CLI::App& app, ServerConnectionOptions& options) {
  app.add_option("--server", options.server,
                 "The engine's operator server, http://HOST:PORT (default: $CSL_SERVER)");
  CLI::Option* file = app.add_option("--token-file", options.token_file,
                                     "A file holding the token (a symbolic link is refused; default: "
                                     "$CSL_TOKEN)");
  app.add_option("--token", options.token,
                 "The token itself (every user of the machine sees it in ps: prefer --token-file)")
      ->excludes(file);
  app.add_option("--connect-timeout", options.connect_timeout, "Seconds to wait for the connection")
      ->check(CLI::Range(1, 600))
      ->capture_default_str();
  app.add_option("--read-timeout", options.read_timeout,
                 "Seconds to wait for an answer (watch: for the stream's next bytes)")
      ->check(CLI::Range(1, 3600))
      ->capture_default_str();
}

std::optional<client::Connection> open_connection(Session& session, const ServerConnectionOptions& options,
                                                  int& code) {
  client::ConnectionOptions connection;
  connection.url = options.server;
  if (connection.url.empty()) {
    if (const char* env = std::getenv("CSL_SERVER")) connection.url = env;
  }
  if (connection.url.empty()) {
    session.diagnostics.error(Location{}, "no server: give --server http://HOST:PORT or set CSL_SERVER");
    code = kExitUsage;
    return std::nullopt;
  }
  if (!options.token_file.empty()) {
    std::string error;
    std::optional<std::string> token = client::read_token_file(options.token_file, error);
    if (!token) {
      session.diagnostics.error(Location{}, error);
      code = kExitErrors;
      return std::nullopt;
    }
    connection.token = std::move(*token);
  } else if (!options.token.empty()) {
    session.diagnostics.warning(Location{}, "--token shows the token to every user of this machine (ps); "
                                            "use --token-file FILE or CSL_TOKEN");
    connection.token = options.token;
  } else if (const char* env = std::getenv("CSL_TOKEN")) {
    connection.token = env;
  }
  connection.connect_timeout_seconds = options.connect_timeout;
  connection.read_timeout_seconds = options.read_timeout;
  std::string error;
  std::optional<client::Connection> opened = client::Connection::open(std::move(connection), error);
  if (!opened) {
    session.diagnostics.error(Location{}, "--server: " + error);
    code = kExitUsage;
  }
  return opened;
}

void report_refusal(Session& session, const client::Connection& connection, const client::Reply& reply) {
  const std::string why = client::error_message(reply);
  const char* what = reply.status == 401   ? "refused the token"
                     : reply.status == 403 ? "refused the request"
                                           : "answered";
  session.diagnostics.error(Location{}, fmt::format("the server at {} {}: {}", connection.url(), what, why));
}

}  // namespace csl::driver
