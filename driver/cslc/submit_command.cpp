// cslc submit PATCH [--dry-run] [--wait] [--yes] [--format text|json]: sends an RPL patch
// to a running engine's operator server (docs/CLIENT.md). Its errors come back located
// in the text sent and are printed against the local file, as `cslc check` prints them.
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include <chrono>
#include <iostream>
#include <memory>
#include <ostream>
#include <thread>

#include "analysis/prepatch_render.h"
#include "client/server_diagnostics.h"
#include "driver/cslc/commands.h"
#include "driver/cslc/server_connection.h"
#include "driver/cslc/session.h"
#include "frontend/load.h"

namespace csl::driver {
namespace {

struct SubmitOptions {
  ServerConnectionOptions server;
  std::string file;
  bool dry_run = false;
  bool wait = false;
  bool yes = false;
  std::string format = "text";
  double wait_timeout = 60;
};

// The server's refusal of the patch: its diagnostics against the local file (422, 403),
// or one error naming the server.
int refused(Session& session, const client::Connection& connection, const client::Reply& reply, SourceId file) {
  if (reply.status == 422 || (reply.status == 403 && reply.body.find("\"line\"") != std::string::npos)) {
    client::add_server_diagnostics(reply.body, file, client::error_message(reply), session.diagnostics);
  } else {
    report_refusal(session, connection, reply);
  }
  session.finish();
  return kExitErrors;
}

// Asks on the terminal; false (refused) when standard input is not one.
bool confirmed(Session& session, std::size_t warnings) {
  if (::isatty(STDIN_FILENO) == 0) {
    session.diagnostics.error(Location{}, fmt::format("the patch's pre-patch check has {} new warning(s); not "
                                                      "submitted, as standard input is not a terminal to confirm "
                                                      "on: give --yes to submit it anyway",
                                                      warnings));
    return false;
  }
  session.err << fmt::format("the patch's pre-patch check has {} new warning(s) (above). Submit it? [y/N] ",
                             warnings)
              << std::flush;
  std::string answer;
  std::getline(std::cin, answer);
  if (answer == "y" || answer == "Y" || answer == "yes") return true;
  session.diagnostics.error(Location{}, "not submitted (give --yes to submit without asking)");
  return false;
}

// Polls the patch until the engine has applied or rejected it.
int wait_for_outcome(Session& session, client::Connection& connection, std::int64_t number, double timeout) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
  while (true) {
    std::string error;
    std::optional<client::Reply> reply = connection.get(fmt::format("/api/v1/patches/{}", number), error);
    if (!reply) {
      session.diagnostics.error(Location{}, error);
      return session.finish();
    }
    if (reply->status != 200) {
      report_refusal(session, connection, *reply);
      return session.finish();
    }
    const nlohmann::json patch = nlohmann::json::parse(reply->body, nullptr, false);
    const std::string status = patch.is_object() ? patch.value("status", std::string()) : std::string();
    if (status == "applied" || status == "rejected") {
      const auto cycle = patch.value("cycle", nlohmann::json()).is_number() ? patch["cycle"].get<std::int64_t>() : -1;
      const auto time = patch.value("time", nlohmann::json()).is_number() ? patch["time"].get<double>() : 0.0;
      const std::string diagnostics = patch.value("diagnostics", std::string());
      if (status == "applied") {
        session.out << fmt::format("patch {} applied in cycle {} at t={:.2f}\n", number, cycle, time);
        if (!diagnostics.empty()) session.err << diagnostics << (diagnostics.back() == '\n' ? "" : "\n");
        return session.finish();
      }
      // The engine's own diagnostics, clang-style against the RPL folder's N.xml.
      if (!diagnostics.empty()) session.err << diagnostics << (diagnostics.back() == '\n' ? "" : "\n");
      session.diagnostics.error(Location{}, fmt::format("patch {} was rejected by the engine in cycle {} at t={:.2f}",
                                                        number, cycle, time));
      return session.finish();
    }
    if (std::chrono::steady_clock::now() >= deadline) {
      session.diagnostics.error(Location{}, fmt::format("patch {} is still {} after {} s (--wait-timeout)", number,
                                                        status.empty() ? "unknown" : status, timeout));
      return session.finish();
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
}

int run(Session& session, const SubmitOptions& options) {
  std::optional<SourceId> file =
      frontend::read_source(session.sources, options.file, session.diagnostics, session.read);
  if (!file) return session.finish();
  const std::string body(session.sources.file(*file).text());
  const bool xml = frontend::detect_syntax(options.file, body) == frontend::Syntax::Xml;
  const std::string type = xml ? "application/xml" : "text/x-csl";
  int code = kExitOk;
  std::optional<client::Connection> connection = open_connection(session, options.server, code);
  if (!connection) {
    session.finish();
    return code;
  }

  // The dry run first: what the patch would do, and whether its check warns.
  std::string error;
  std::optional<client::Reply> review = connection->post(
      "/api/v1/patches?dry_run=1&name=" + client::query_value(options.file), body, type, error);
  if (!review) {
    session.diagnostics.error(Location{}, error);
    return session.finish();
  }
  if (review->status != 200) return refused(session, *connection, *review, *file);
  std::optional<std::string> text = analysis::render_text_from_json(review->body, error);
  if (!text) {
    session.diagnostics.error(Location{}, fmt::format("the server at {} sent a dry run that is not a pre-patch "
                                                      "report: {}",
                                                      connection->url(), error));
    return session.finish();
  }
  if (options.dry_run) {
    session.out << (options.format == "json" ? review->body : *text);
    return session.finish();
  }
  const nlohmann::json report = nlohmann::json::parse(review->body, nullptr, false);
  const std::size_t warnings = report.is_object() ? report.value("warnings", std::size_t{0}) : 0;
  if (warnings > 0 && !options.yes) {
    session.err << *text;
    if (!confirmed(session, warnings)) return session.finish();
  }

  std::optional<client::Reply> sent = connection->post("/api/v1/patches", body, type, error);
  if (!sent) {
    session.diagnostics.error(Location{}, error);
    return session.finish();
  }
  if (sent->status != 202) return refused(session, *connection, *sent, *file);
  const nlohmann::json accepted = nlohmann::json::parse(sent->body, nullptr, false);
  const std::int64_t number = accepted.is_object() ? accepted.value("number", std::int64_t{-1}) : -1;
  session.out << fmt::format("{}: submitted as patch {} ({}.xml in the engine's RPL folder)\n", options.file,
                             number, number);
  if (!options.wait) return session.finish();
  return wait_for_outcome(session, *connection, number, options.wait_timeout);
}

}  // namespace

Command add_submit_command(CLI::App& parent) {
  auto options = std::make_shared<SubmitOptions>();
  CLI::App* app = parent.add_subcommand(
      "submit", "Send an RPL patch to a running engine's operator server (cslrun --serve)");
  app->add_option("file", options->file, "The RPL patch (.csl or .xml)")->required();
  app->add_flag("--dry-run", options->dry_run,
                "Print the pre-patch report (as cslc analyze --patch does) and send nothing");
  app->add_flag("--wait", options->wait, "Wait until the engine has applied (exit 0) or rejected (exit 1) it");
  app->add_flag("--yes", options->yes, "Submit a patch whose check warns without asking");
  app->add_option("--format", options->format, "The dry run's format")
      ->check(CLI::IsMember({"text", "json"}))
      ->capture_default_str();
  app->add_option("--wait-timeout", options->wait_timeout, "Seconds --wait waits at most")
      ->check(number_in(0.1, 86400))
      ->capture_default_str();
  add_server_connection_options(*app, options->server);
  return {app, [options](Session& session) { return run(session, *options); }};
}

}  // namespace csl::driver
