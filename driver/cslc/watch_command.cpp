// cslc watch [--since EVENT_ID]: follows a running engine's event stream and prints one
// line per change (time, what, who), reconnecting with Last-Event-ID after a dropped
// connection, until SIGINT or SIGTERM (exit 0). docs/CLIENT.md.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <ostream>
#include <thread>

#include "client/event_stream.h"
#include "driver/cslc/commands.h"
#include "driver/cslc/server_connection.h"
#include "driver/cslc/session.h"

namespace csl::driver {
namespace {

struct WatchOptions {
  ServerConnectionOptions server;
  std::string since;
  double retry = 0.5;
};

bool stop_requested(const Session& session) {
  return session.interrupt.requested != nullptr && session.interrupt.requested->load();
}

// Sleeps `seconds` in short slices, so that a stop request ends the wait at once.
void pause(const Session& session, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (!stop_requested(session) && std::chrono::steady_clock::now() < end) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

int run(Session& session, const WatchOptions& options) {
  int code = kExitOk;
  std::optional<client::Connection> connection = open_connection(session, options.server, code);
  if (!connection) {
    session.finish();
    return code;
  }
  if (session.interrupt.arm) session.interrupt.arm();
  std::string last_id = options.since;
  bool connected = false;  // once connected, a lost connection is retried until stopped
  bool reported = false;   // the current outage has been reported
  while (!stop_requested(session)) {
    client::EventStreamParser parser;
    std::atomic<bool> done{false};
    // The stream blocks in a read; a stop request closes its socket from here.
    std::thread stopper([&] {
      while (!done.load()) {
        if (stop_requested(session)) connection->stop();
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      }
    });
    std::string error;
    const int status = connection->stream(
        "/api/v1/events", last_id,
        [&] {
          connected = true;
          if (reported) session.err << "cslc: watch: reconnected to " << connection->url() << std::endl;
          reported = false;
        },
        [&](std::string_view bytes) {
          for (const client::StreamEvent& event : parser.feed(bytes)) {
            if (!event.id.empty()) last_id = event.id;
            for (const std::string& line : client::event_lines(event)) session.out << line << '\n';
          }
          session.out.flush();
          return !stop_requested(session) && !parser.failed() && static_cast<bool>(session.out);
        },
        error);
    done.store(true);
    stopper.join();
    if (stop_requested(session)) break;
    if (!session.out) break;  // the reader went away: finish() reports it
    if (parser.failed()) {
      session.diagnostics.error(Location{}, fmt::format("the server at {} sent an event larger than {} bytes",
                                                        connection->url(), client::kMaxStreamEventBytes));
      break;
    }
    if (status != 0 && status != 200) {
      session.diagnostics.error(Location{}, fmt::format("the server at {} refused the event stream: {}",
                                                        connection->url(), error));
      break;
    }
    if (!connected) {  // never reached: the one-line error, not an endless retry
      session.diagnostics.error(Location{}, error);
      break;
    }
    if (!reported) {
      session.err << fmt::format("cslc: watch: {}; reconnecting (after event {})", error,
                                 last_id.empty() ? "none" : last_id)
                  << std::endl;
      reported = true;
    }
    pause(session, options.retry);
  }
  return session.finish();
}

}  // namespace

Command add_watch_command(CLI::App& parent) {
  auto options = std::make_shared<WatchOptions>();
  CLI::App* app = parent.add_subcommand(
      "watch", "Follow a running engine's changes (patches, firings, tasks), one line each, until Ctrl-C");
  app->add_option("--since", options->since, "Start after this event id (the server's `id:`)")
      ->check(whole_number_in(0, std::uint64_t{1} << 62));
  app->add_option("--retry", options->retry, "Seconds between attempts to reconnect after a lost connection")
      ->check(number_in(0.05, 3600))
      ->capture_default_str();
  add_server_connection_options(*app, options->server);
  return {app, [options](Session& session) { return run(session, *options); }};
}

}  // namespace csl::driver
