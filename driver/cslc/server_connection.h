#pragma once
// The options every client subcommand of cslc shares (submit, state, watch, history;
// docs/CLIENT.md): which server, which token, the timeouts; and the connection they give.
#include <optional>
#include <string>

#include "client/connection.h"

namespace CLI {
class App;
}

namespace csl::driver {

struct Session;

struct ServerConnectionOptions {
  std::string server;      // --server URL, else CSL_SERVER
  std::string token_file;  // --token-file FILE
  std::string token;       // --token TOKEN (warned: it shows in ps)
  int connect_timeout = 5;
  int read_timeout = 30;
};

void add_server_connection_options(CLI::App& app, ServerConnectionOptions& options);

// The connection, or nullopt with the reason in session.diagnostics and `code` set:
// kExitUsage without a server URL or with a malformed one, kExitErrors for an unreadable
// token file.
std::optional<client::Connection> open_connection(Session& session, const ServerConnectionOptions& options,
                                                  int& code);

// An answer that is not the one wanted, as one error naming the server: "the server at
// URL refused the token: ... (HTTP 401)".
void report_refusal(Session& session, const client::Connection& connection, const client::Reply& reply);

}  // namespace csl::driver
