#include "driver/cslrun/serve.h"

#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <ostream>
#include <thread>

#include "driver/command_line.h"
#include "server/users.h"
#include "support/numbers.h"

namespace csl::driver {

// Bounds of the options (docs/SERVER.md).
constexpr double kMinSpeed = 0.01;
constexpr double kMaxSpeed = 1000;
constexpr std::uint64_t kMaxServeThreads = 4096;
constexpr int kMaxNice = 19;  // Linux's lowest priority
constexpr std::uint64_t kMaxBodyBytes = std::uint64_t{64} << 20;
constexpr std::uint64_t kMaxHistoryRows = 10000000;
constexpr std::uint64_t kMinEvents = 16;
constexpr std::uint64_t kMaxEvents = 1000000;
constexpr std::uint64_t kMaxTrackPoints = 100000;

void add_serve_options(CLI::App& app, ServeOptions& o) {
  app.add_option("--serve", o.serve,
                 "[ADDR:]PORT: serve the operator API (docs/SERVER.md) on ADDR (default "
                 "127.0.0.1); PORT 0 picks a free port. The URL is printed");
  app.add_option("--users", o.users_file,
                 "The server's users file (JSON, tokens stored as SHA-256; `cslrun users add` "
                 "writes it); needed to serve a non-loopback address. Without it one admin "
                 "token is made and printed");
  app.add_option("--speed", o.speed,
                 "Simulated seconds per wall second of a paced run (default 1 with --serve)")
      ->check(number_in(kMinSpeed, kMaxSpeed));
  app.add_option("--serve-threads", o.threads,
                 "The server's request threads; each open event stream holds one")
      ->default_val(64)
      ->check(CLI::Range(std::uint64_t{2}, kMaxServeThreads));
  app.add_option("--serve-nice", o.nice,
                 "The nice value of the server's threads (the engine's thread keeps the "
                 "process's): 0 to 19, higher yields the cores to the Publisher cycle sooner")
      ->default_val(10)
      ->check(CLI::Range(0, kMaxNice));
  app.add_option("--serve-sched", o.sched,
                 "The scheduling class of the server's threads: normal (at --serve-nice), or "
                 "idle (Linux SCHED_IDLE: a core only when the engine's thread does not want "
                 "it; for a machine that runs nothing else)")
      ->default_val("normal")
      ->check(CLI::IsMember({"normal", "idle"}));
  app.add_option("--serve-max-body", o.max_body_bytes,
                 "The largest patch (or document to convert) the server takes, in bytes (larger: 413)")
      ->default_val(std::size_t{1} << 20)
      ->check(CLI::Range(std::uint64_t{1}, kMaxBodyBytes));
  app.add_option("--serve-history-rows", o.history_rows,
                 "The most patches, firings and task changes (each) in one history answer")
      ->default_val(10000)
      ->check(CLI::Range(std::uint64_t{1}, kMaxHistoryRows));
  app.add_option("--serve-events", o.store.events,
                 "Events the server keeps for a client that reconnects with Last-Event-ID "
                 "(older ones: resync)")
      ->capture_default_str()
      ->check(whole_number_in(kMinEvents, kMaxEvents));
  app.add_option("--serve-track-points", o.store.track_points,
                 "Positions kept per vehicle for the track in fleet.kml")
      ->capture_default_str()
      ->check(whole_number_in(1, kMaxTrackPoints));
}

bool check_serve_options(ServeOptions& o, std::ostream& err) {
  std::string port = o.serve;
  const std::size_t colon = o.serve.rfind(':');
  if (colon != std::string::npos) {
    o.host = o.serve.substr(0, colon);
    port = o.serve.substr(colon + 1);
    if (o.host.size() > 2 && o.host.front() == '[' && o.host.back() == ']') {
      o.host = o.host.substr(1, o.host.size() - 2);
    }
  }
  auto number = parse_number(port);
  if (o.host.empty() || !number || *number < 0 || *number > 65535 ||
      *number != static_cast<double>(static_cast<int>(*number))) {
    err << fmt::format("cslrun: --serve {}: expected [ADDR:]PORT with PORT 0 to 65535\n", o.serve);
    return false;
  }
  o.port = static_cast<int>(*number);
  if (!server::is_loopback(o.host) && o.users_file.empty()) {
    err << fmt::format("cslrun: --serve {}: a non-loopback address is served only with --users "
                       "FILE (anyone who can reach it could otherwise try the one token)\n",
                       o.serve);
    return false;
  }
  return true;
}

RunningServer start_server(const ServeOptions& o, server::SnapshotStore& store,
                           const runtime::EngineConfig& engine, std::ostream& out,
                           std::ostream& err) {
  std::string error;
  std::optional<server::Users> users;
  std::string admin_token;
  if (!o.users_file.empty()) {
    users = server::Users::load(o.users_file, error);
    if (!users) {
      err << "cslrun: " << error << '\n';
      return {};
    }
  } else {
    admin_token = server::random_token();
    if (admin_token.empty()) {
      err << "cslrun: no randomness from getrandom: cannot make the admin token\n";
      return {};
    }
    users = server::Users::single_admin(admin_token);
  }
  server::ServerOptions options;
  options.host = o.host;
  options.port = o.port;
  options.threads = o.threads;
  options.nice = o.nice;
  options.idle_class = o.sched == "idle";
  options.max_body_bytes = o.max_body_bytes;
  options.rpl_dir = engine.rpl_dir;
  options.signals = o.signals;
  options.sync = engine.sync ? runtime::SyncMode::Full : runtime::SyncMode::None;
  options.period = engine.period;
  options.users_file = !o.users_file.empty();
  options.journal_path = (std::filesystem::path(engine.out_dir) / "journal.sqlite").string();
  options.history_rows = o.history_rows;
  options.max_depth = engine.input.max_depth;
  RunningServer running{std::make_unique<server::Server>(options, std::move(*users), store)};
  if (!running.server->start(error)) {
    err << "cslrun: " << error << '\n';
    running.server.reset();
    return running;
  }
  if (admin_token.empty()) {
    out << "cslrun: serving on " << running.server->base_url() << "/" << std::endl;
  } else {
    out << "cslrun: serving on " << running.server->base_url() << "/?token=" << admin_token
        << std::endl;
  }
  return running;
}

void serve_until_stopped(RunningServer& served, const std::atomic<bool>* stop, std::ostream& err) {
  served.server->set_read_only();
  if (stop != nullptr && !stop->load()) {
    err << "cslrun: the run has ended; still serving (read-only) until SIGINT or SIGTERM\n";
    while (!stop->load()) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  served.server->stop();
}

int run_users_command(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  CLI::App app{"cslrun users: manage the operator server's users file"};
  app.require_subcommand(1);
  auto* add = app.add_subcommand("add", "Add a user and print its new token (shown only once)");
  std::string name, role_name, file;
  std::vector<std::string> scope;
  add->add_option("name", name, "The user's name")->required();
  add->add_option("--role", role_name, "viewer, operator or admin")
      ->required()
      ->check(CLI::IsMember({"viewer", "operator", "admin"}));
  add->add_option("--scope", scope,
                  "Composite-mission ids an operator's patches must stay inside (repeatable)");
  add->add_option("--file", file, "The users file (created when absent)")->required();
  if (auto code = parse_command_line(app, argc, argv, out, err)) return *code;
  std::string error;
  auto token = server::add_user(file, name, *server::role_from(role_name), scope, error);
  if (!token) {
    err << "cslrun users add: " << error << '\n';
    return kExitErrors;
  }
  out << *token << '\n';
  err << fmt::format("cslrun users add: added {} ({}) to {}; the token above is not stored and "
                     "is not shown again\n",
                     name, role_name, file);
  return kExitOk;
}

}  // namespace csl::driver
