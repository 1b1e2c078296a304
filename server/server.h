#pragma once
// The operator server (docs/SERVER.md): an HTTP server (cpp-httplib) inside cslrun's
// process. It reads the engine's state only through the SnapshotStore the engine
// publishes into, and it changes the run only by writing patches into the RPL folder
// through RplFolder::submit(), after parsing and checking them itself, so a patch from
// the server goes through the same parse, check, pre-patch review, apply and journal as
// any other. The engine's thread never waits for a client.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "ir/net_limits.h"
#include "runtime/engine/atomic_file.h"
#include "runtime/engine/signal_queue.h"
#include "server/snapshot_store.h"
#include "server/users.h"

namespace csl::server {

// The bounds and settings of a server (each a cslrun option, docs/SERVER.md).
struct ServerOptions {
  std::string host = "127.0.0.1";
  int port = 0;                                   // 0: any free port
  std::size_t threads = 64;                       // request threads; each SSE stream holds one
  // The nice value of the server's threads (the listener and every request thread; not
  // the engine's), unless they are nicer already: on a machine with few cores the
  // Publisher cycle gets a core first when server threads want one too (docs/SERVER.md,
  // "Threads").
  int nice = 10;
  // Run the server's threads in Linux's SCHED_IDLE class instead (`--serve-sched idle`):
  // a core goes to them only when no normal thread (the engine's) wants it. Off by
  // default: on a machine kept busy by other work they would barely run (docs/SERVER.md).
  bool idle_class = false;
  std::size_t max_body_bytes = std::size_t{1} << 20;  // a larger patch is refused: 413
  std::string rpl_dir;                            // where patches are submitted
  runtime::SyncMode sync = runtime::SyncMode::Full;
  double period = 0.25;                           // the engine's, for the dry run's analysis
  bool users_file = false;                        // tokens come from --users (not the one admin)
  std::string journal_path;                       // OUT/journal.sqlite, for the history
  std::size_t history_rows = 10000;               // per table in one history answer
  runtime::SignalQueue* signals = nullptr;        // POST /api/v1/signals/NAME; none: 503
  std::size_t max_depth = ir::kDefaultMaxMissionDepth;  // the run's --max-depth
};

// Loopback addresses are served to anyone holding a token; others only with --users.
bool is_loopback(const std::string& host);

class Server {
 public:
  Server(ServerOptions options, Users users, SnapshotStore& store);
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  // Binds and starts serving on a thread of its own; false with `error`.
  bool start(std::string& error);
  [[nodiscard]] int port() const { return port_; }
  // http://HOST:PORT
  [[nodiscard]] std::string base_url() const;
  // After the run's last cycle: every request that would change the run gets 409.
  void set_read_only() { read_only_.store(true); }
  // Closes the listener, ends the event streams and joins the server's thread.
  void stop();

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
  int port_ = 0;
  std::atomic<bool> read_only_{false};
};

}  // namespace csl::server
