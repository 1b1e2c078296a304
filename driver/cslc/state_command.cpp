// cslc state [--format text|json|xml] [--tasks] [--vehicles] [--controller] and
// cslc history [--from S] [--to S] [--format text|json]: a running engine's live state
// and its journaled changes, from its operator server (docs/CLIENT.md).
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <limits>
#include <memory>
#include <ostream>

#include "client/event_stream.h"
#include "client/state_text.h"
#include "driver/cslc/commands.h"
#include "driver/cslc/server_connection.h"
#include "driver/cslc/session.h"

namespace csl::driver {
namespace {

struct StateOptions {
  ServerConnectionOptions server;
  std::string format = "text";
  bool tasks = false;
  bool vehicles = false;
  bool controller = false;
};

// GET path, 200 expected; nullopt with the reason in the session's diagnostics.
std::optional<std::string> fetch(Session& session, client::Connection& connection, const std::string& path) {
  std::string error;
  std::optional<client::Reply> reply = connection.get(path, error);
  if (!reply) {
    session.diagnostics.error(Location{}, error);
    return std::nullopt;
  }
  if (reply->status != 200) {
    report_refusal(session, connection, *reply);
    return std::nullopt;
  }
  return std::move(reply->body);
}

int run_state(Session& session, const StateOptions& options) {
  const int chosen = int{options.tasks} + int{options.vehicles} + int{options.controller};
  if (options.format == "xml" && chosen > 1) {
    session.diagnostics.error(Location{}, "--format xml prints one document: choose one of --tasks, --vehicles, "
                                          "--controller");
    session.finish();
    return kExitUsage;
  }
  int code = kExitOk;
  std::optional<client::Connection> connection = open_connection(session, options.server, code);
  if (!connection) {
    session.finish();
    return code;
  }
  if (options.format == "xml") {
    // The paper's documents as the engine writes them; the controller (with its TOKEN and
    // TASK elements) when no part is chosen.
    const char* document = options.tasks ? "tasks" : options.vehicles ? "resources" : "controller";
    if (auto xml = fetch(session, *connection, fmt::format("/api/v1/documents/{}.xml", document))) {
      session.out << *xml;
      if (!xml->empty() && xml->back() != '\n') session.out << '\n';
    }
    return session.finish();
  }
  std::optional<std::string> state = fetch(session, *connection, "/api/v1/state");
  if (!state) return session.finish();
  const bool all = chosen == 0;
  client::StateParts parts{all || options.tasks, all || options.vehicles, all || options.controller};
  if (options.format == "json") {
    nlohmann::json j = nlohmann::json::parse(*state, nullptr, false);
    if (!j.is_object()) {
      session.diagnostics.error(Location{}, fmt::format("the server at {} sent a state that is not JSON",
                                                        connection->url()));
      return session.finish();
    }
    if (!parts.tasks) j.erase("tasks");
    if (!parts.vehicles) j.erase("resources");
    if (!parts.controller) {
      j.erase("controller");
      j.erase("tokens");
    }
    session.out << j.dump(2) << '\n';
    return session.finish();
  }
  std::string history;
  if (parts.tasks) {
    std::optional<std::string> answer = fetch(session, *connection, "/api/v1/history");
    if (!answer) return session.finish();
    history = std::move(*answer);
  }
  std::string error;
  std::optional<std::string> text = client::state_text(*state, history, parts, error);
  if (!text) {
    session.diagnostics.error(Location{}, fmt::format("the server at {}: {}", connection->url(), error));
    return session.finish();
  }
  session.out << *text;
  return session.finish();
}

struct HistoryOptions {
  ServerConnectionOptions server;
  std::optional<double> from;
  std::optional<double> to;
  std::string format = "text";
};

int run_history(Session& session, const HistoryOptions& options) {
  int code = kExitOk;
  std::optional<client::Connection> connection = open_connection(session, options.server, code);
  if (!connection) {
    session.finish();
    return code;
  }
  std::string path = "/api/v1/history";
  std::string separator = "?";
  for (const auto& [name, value] : {std::pair{"from", options.from}, std::pair{"to", options.to}}) {
    if (!value) continue;
    path += fmt::format("{}{}={}", separator, name, client::query_value(fmt::format("{}", *value)));
    separator = "&";
  }
  std::optional<std::string> answer = fetch(session, *connection, path);
  if (!answer) return session.finish();
  if (options.format == "json") {
    const nlohmann::json j = nlohmann::json::parse(*answer, nullptr, false);
    session.out << (j.is_discarded() ? *answer : j.dump(2)) << '\n';
    return session.finish();
  }
  std::string error;
  std::optional<std::string> text = client::history_text(*answer, error);
  if (!text) {
    session.diagnostics.error(Location{}, fmt::format("the server at {}: {}", connection->url(), error));
    return session.finish();
  }
  session.out << *text;
  return session.finish();
}

}  // namespace

Command add_state_command(CLI::App& parent) {
  auto options = std::make_shared<StateOptions>();
  CLI::App* app = parent.add_subcommand("state", "Print a running engine's live state (from cslrun --serve)");
  app->add_option("--format", options->format,
                  "text: tables (the tasks as in summary.txt); json: the server's state; xml: one of the "
                  "paper's documents")
      ->check(CLI::IsMember({"text", "json", "xml"}))
      ->capture_default_str();
  app->add_flag("--tasks", options->tasks, "Only the tasks (xml: tasks.xml)");
  app->add_flag("--vehicles", options->vehicles, "Only the vehicles (xml: resources.xml)");
  app->add_flag("--controller", options->controller,
                "Only the controller: missions, transitions, tokens (xml: controller.xml, the default)");
  add_server_connection_options(*app, options->server);
  return {app, [options](Session& session) { return run_state(session, *options); }};
}

Command add_history_command(CLI::App& parent) {
  auto options = std::make_shared<HistoryOptions>();
  CLI::App* app = parent.add_subcommand(
      "history", "Print a running engine's journaled changes (patches, firings, task changes) between two times");
  app->add_option("--from", options->from, "From this run time, in seconds (default: the start)")
      ->check(number_in(0, 1e15));
  app->add_option("--to", options->to, "Up to this run time, in seconds (default: now)")->check(number_in(0, 1e15));
  app->add_option("--format", options->format, "Output format")
      ->check(CLI::IsMember({"text", "json"}))
      ->capture_default_str();
  add_server_connection_options(*app, options->server);
  return {app, [options](Session& session) { return run_history(session, *options); }};
}

}  // namespace csl::driver
