#pragma once
// cslrun's operator server options (--serve, --users, --speed, --serve-threads) and the
// `cslrun users add` command; the server itself is server/ (docs/SERVER.md).
#include <atomic>
#include <iosfwd>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "runtime/engine/engine.h"
#include "runtime/engine/signal_queue.h"
#include "server/server.h"
#include "server/snapshot_store.h"

namespace csl::driver {

struct ServeOptions {
  std::string serve;  // [ADDR:]PORT; empty: no server
  std::string users_file;
  double speed = 1;  // simulated seconds per wall second (a wall-clock run)
  std::size_t threads = 64;
  int nice = 10;  // the server threads' nice value (--serve-nice)
  std::string sched = "normal";  // the server threads' scheduling class (--serve-sched)
  std::size_t max_body_bytes = std::size_t{1} << 20;
  std::size_t history_rows = 10000;
  // Where POST /api/v1/signals/NAME puts its updates (set by cslrun; not owned).
  runtime::SignalQueue* signals = nullptr;
  server::StoreLimits store;  // --serve-events, --serve-track-points
  // From `serve`, by check_serve_options.
  std::string host = "127.0.0.1";
  int port = 0;
  [[nodiscard]] bool enabled() const { return !serve.empty(); }
};

void add_serve_options(CLI::App& app, ServeOptions& o);
// Parses --serve and refuses a non-loopback address without --users (messages on err).
bool check_serve_options(ServeOptions& o, std::ostream& err);

struct RunningServer {
  std::unique_ptr<server::Server> server;  // null: it did not start (said on err)
};
// Starts the server over `store` and prints its URL (with the admin token when there is
// no users file) on `out`.
RunningServer start_server(const ServeOptions& o, server::SnapshotStore& store,
                           const runtime::EngineConfig& engine, std::ostream& out,
                           std::ostream& err);
// After the run's last cycle: serves read-only until `stop`, then stops the server.
void serve_until_stopped(RunningServer& served, const std::atomic<bool>* stop, std::ostream& err);

// cslrun users add NAME --role ROLE [--scope ID ...] --file FILE
int run_users_command(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

}  // namespace csl::driver
