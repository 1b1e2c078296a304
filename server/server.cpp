#include "server/server.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sched.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <unistd.h>
#include <fmt/format.h>
#include <httplib.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <regex>
#include <thread>

#include "analysis/prepatch.h"
#include "analysis/prepatch_render.h"
#include "frontend/dot/dot_writer.h"
#include "frontend/load.h"
#include "frontend/xml/xml_writer.h"
#include "ir/checker.h"
#include "ir/net.h"
#include "runtime/core/csl_state.h"
#include "runtime/core/export.h"
#include "runtime/engine/rpl_folder.h"
#include "server/convert_route.h"
#include "server/event_id.h"
#include "server/history.h"
#include "server/kml_feed.h"
#include "server/page_assets.h"
#include "server/patch_scope.h"
#include "server/signal_route.h"
#include "server/state_json.h"
#include "support/numbers.h"

namespace csl::server {
namespace {

constexpr const char* kJson = "application/json";
constexpr const char* kCookie = "csl_session";
// An event stream waits this long for news before it looks at the stop flag again.
constexpr int kStreamWaitMs = 200;
// A comment line keeps idle streams (and proxies) alive.
constexpr double kKeepAliveSeconds = 15;

std::string cookie_value(const httplib::Request& req, std::string_view name) {
  const std::string cookies = req.get_header_value("Cookie");
  std::size_t pos = 0;
  while (pos < cookies.size()) {
    std::size_t end = cookies.find(';', pos);
    if (end == std::string::npos) end = cookies.size();
    std::string_view part(cookies.data() + pos, end - pos);
    while (!part.empty() && part.front() == ' ') part.remove_prefix(1);
    if (part.size() > name.size() && part.substr(0, name.size()) == name &&
        part[name.size()] == '=') {
      return std::string(part.substr(name.size() + 1));
    }
    pos = end + 1;
  }
  return {};
}

enum class Via { None, Bearer, Query, Cookie };

struct Credential {
  std::string token;
  Via via = Via::None;
};

Credential credential(const httplib::Request& req) {
  const std::string auth = req.get_header_value("Authorization");
  if (auth.rfind("Bearer ", 0) == 0) return {auth.substr(7), Via::Bearer};
  if (req.has_param("token")) return {req.get_param_value("token"), Via::Query};
  std::string cookie = cookie_value(req, kCookie);
  if (!cookie.empty()) return {cookie, Via::Cookie};
  return {};
}

void send_error(httplib::Response& res, int status, const std::string& message,
                const Diagnostics* diagnostics = nullptr, SourceId patch = {}) {
  res.status = status;
  res.set_content(error_json(message, diagnostics, patch), kJson);
}

// httplib compresses a body the client accepts compressed, with brotli at its highest
// quality when the client takes it (browsers do): 0.8-1.5 s for the 168 KB state of
// 1,000 tasks. A content provider of known length is sent as it is.
void send_uncompressed(httplib::Response& res, std::string body, const char* type) {
  auto text = std::make_shared<const std::string>(std::move(body));
  res.set_content_provider(text->size(), type,
                           [text](std::size_t offset, std::size_t length, httplib::DataSink& sink) {
                             return sink.write(text->data() + offset, length);
                           });
}

void serve_page_asset(const std::string& path, httplib::Response& res) {
  const PageAsset* asset = find_page_asset(path);
  if (asset == nullptr) {
    send_error(res, 404, fmt::format("no such resource: GET {}", path));
    return;
  }
  res.set_header("Cache-Control", "no-cache");
  // Sent as it is, from the binary: httplib would compress a body (brotli at its
  // highest quality takes seconds over the 1.3 MB of viz-global.js), not a provider's.
  const std::string_view body = asset->body;
  res.set_content_provider(body.size(), std::string(asset->content_type),
                           [body](std::size_t offset, std::size_t length, httplib::DataSink& sink) {
                             return sink.write(body.data() + offset, length);
                           });
}

std::string media_type(const httplib::Request& req) {
  std::string type = req.get_header_value("Content-Type");
  type = type.substr(0, type.find(';'));
  while (!type.empty() && type.back() == ' ') type.pop_back();
  for (char& c : type) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return type;
}

// One more than the highest source id a location of the running state uses (the
// engine's own files: the initial controller, each patch it read). A request's patch is
// given an id above them, so a location into the engine's files is told from one in the
// patch (and sent unlocated, not as a line of the submitted text).
std::int32_t sources_in_use(const runtime::CslState& state) {
  std::int32_t n = 0;
  const auto see = [&n](const Location& l) { n = std::max(n, l.file.index + 1); };
  const ir::Net& net = state.net();
  for (std::size_t i = 0; i < net.mission_count(); ++i) {
    see(net.mission(ir::MissionId(static_cast<std::int32_t>(i))).location);
  }
  for (std::size_t i = 0; i < net.transition_count(); ++i) {
    see(net.transition(ir::TransitionId(static_cast<std::int32_t>(i))).location);
  }
  for (std::size_t i = 0; i < net.input_arc_count(); ++i) {
    see(net.input_arc(ir::InputArcId(static_cast<std::int32_t>(i))).location);
  }
  for (std::size_t i = 0; i < net.output_arc_count(); ++i) {
    see(net.output_arc(ir::OutputArcId(static_cast<std::int32_t>(i))).location);
  }
  for (std::size_t i = 0; i < state.task_count(); ++i) {
    see(state.task(ir::TaskId(static_cast<std::int32_t>(i))).location);
  }
  return n;
}

}  // namespace

bool is_loopback(const std::string& host) {
  if (host == "localhost" || host == "::1") return true;
  in_addr addr{};
  return ::inet_pton(AF_INET, host.c_str(), &addr) == 1 && (ntohl(addr.s_addr) >> 24) == 127;
}

struct Server::Impl {
  ServerOptions options;
  Users users;
  SnapshotStore& store;
  const std::atomic<bool>& read_only;
  httplib::Server http;
  std::thread thread;
  std::thread relay;  // SnapshotStore::relay_events
  std::atomic<bool> stopping{false};
  runtime::RplFolder folder;
  History history;
  const std::string event_epoch = new_event_epoch();  // server/event_id.h

  Impl(ServerOptions o, Users u, SnapshotStore& s, const std::atomic<bool>& ro)
      : options(std::move(o)), users(std::move(u)), store(s), read_only(ro),
        folder(options.rpl_dir), history(options.journal_path, options.history_rows) {}

  // The user, or an answer (401) already in `res`.
  std::optional<User> authenticate(const httplib::Request& req, httplib::Response& res,
                                   Via* via = nullptr) const {
    Credential c = credential(req);
    if (via != nullptr) *via = c.via;
    if (c.via == Via::None) {
      send_error(res, 401, "no token: send 'Authorization: Bearer TOKEN' or open /?token=TOKEN");
      return std::nullopt;
    }
    std::optional<User> user = users.authenticate(c.token);
    if (!user) send_error(res, 401, "the token is not valid");
    return user;
  }

  std::shared_ptr<const Snapshot> snapshot(httplib::Response& res) const {
    auto s = store.latest();
    if (!s) send_error(res, 503, "the engine has not published its state yet");
    return s;
  }

  // The journal's patches, with the submission times this process knows and the ones
  // still pending; nullopt with a 500 in `res`.
  std::optional<std::vector<PatchEntry>> all_patches(httplib::Response& res) {
    std::string error;
    auto journaled = history.patches(error);
    if (!journaled) {
      send_error(res, 500, "cannot read the journal: " + error);
      return std::nullopt;
    }
    std::map<std::int64_t, PatchEntry> merged;
    for (PatchEntry& e : *journaled) merged[e.number] = std::move(e);
    for (const PatchEntry& mine : store.patches()) {
      auto it = merged.find(mine.number);
      if (it == merged.end()) {
        merged[mine.number] = mine;
      } else {
        it->second.submitted = mine.submitted;
      }
    }
    std::vector<PatchEntry> out;
    for (auto& [number, e] : merged) out.push_back(std::move(e));
    return out;
  }

  void routes();
  void post_patch(const httplib::Request& req, httplib::Response& res);
  void post_signal(const httplib::Request& req, httplib::Response& res);
  void post_convert(const httplib::Request& req, httplib::Response& res);
  void events(const httplib::Request& req, httplib::Response& res);
};

void Server::Impl::routes() {
  http.Get("/", [this](const httplib::Request& req, httplib::Response& res) {
    if (req.has_param("token")) {
      // The browser's way in: the token becomes a session cookie and leaves the address.
      if (!authenticate(req, res)) return;
      res.set_header("Set-Cookie", fmt::format("{}={}; HttpOnly; SameSite=Strict; Path=/", kCookie,
                                               req.get_param_value("token")));
      res.set_redirect("/", 303);
      return;
    }
    serve_page_asset("/", res);
  });

  // The page's own files (docs/PAGE.md): embedded, public (they hold no run data).
  http.Get(R"(/page/[A-Za-z0-9._/@-]{1,200})",
           [this](const httplib::Request& req, httplib::Response& res) {
             serve_page_asset(req.path, res);
           });

  http.Get("/api/v1/me", [this](const httplib::Request& req, httplib::Response& res) {
    if (auto user = authenticate(req, res)) res.set_content(me_json(*user), kJson);
  });

  http.Get("/api/v1/controller.dot", [this](const httplib::Request& req, httplib::Response& res) {
    if (!authenticate(req, res)) return;
    if (auto s = snapshot(res)) {
      res.set_content(frontend::write_dot(runtime::controller_document(*s->state)),
                      "text/vnd.graphviz");
    }
  });

  http.Get("/api/v1/tracks", [this](const httplib::Request& req, httplib::Response& res) {
    if (!authenticate(req, res)) return;
    res.set_content(tracks_json(store.tracks()), kJson);
  });

  http.Get("/api/v1/state", [this](const httplib::Request& req, httplib::Response& res) {
    if (!authenticate(req, res)) return;
    if (auto s = snapshot(res)) send_uncompressed(res, state_json(*s), kJson);
  });

  http.Get("/api/v1/metrics", [this](const httplib::Request& req, httplib::Response& res) {
    if (!authenticate(req, res)) return;
    auto s = snapshot(res);
    if (!s) return;
    // Read from the engine's timers now, on this thread (the engine only records).
    const bool with_buckets = req.get_param_value("buckets") == "1";
    const auto times = [with_buckets](const std::shared_ptr<const runtime::CycleTimer>& timer) {
      const runtime::CycleTimes t = timer ? timer->summary() : runtime::CycleTimes{};
      nlohmann::json j{{"count", t.count}, {"p50", t.p50},   {"p90", t.p90}, {"p99", t.p99},
                       {"p999", t.p999},   {"max", t.max},   {"total", t.total}};
      if (with_buckets) {
        nlohmann::json buckets = nlohmann::json::array();
        if (timer) {
          for (const auto& [largest, n] : timer->buckets()) buckets.push_back({largest, n});
        }
        j["buckets_ns"] = std::move(buckets);
      }
      return j;
    };
    const nlohmann::json body{{"cycle", s->cycle},
                              {"quantile_relative_width", runtime::CycleTimer::kRelativeWidth},
                              {"cycle_seconds", times(s->cycle_timer)},
                              {"cycle_cpu_seconds", times(s->cycle_cpu_timer)}};
    res.set_content(body.dump(), kJson);
  });

  http.Get(R"(/api/v1/documents/(controller|tasks|resources|tokens)\.xml)",
           [this](const httplib::Request& req, httplib::Response& res) {
             if (!authenticate(req, res)) return;
             auto s = snapshot(res);
             if (!s) return;
             const std::string& which = req.matches[1].str();
             const Documents& d = s->documents;
             const std::shared_ptr<const std::string>& text =
                 which == "controller" ? d.controller
                 : which == "tasks"    ? d.tasks
                 : which == "resources" ? d.resources
                                        : d.tokens;
             res.set_content(text ? *text : std::string(), "application/xml");
           });

  http.Post("/api/v1/patches", [this](const httplib::Request& req, httplib::Response& res) {
    post_patch(req, res);
  });
  http.Post(R"(/api/v1/signals/([^/]{1,256}))",
            [this](const httplib::Request& req, httplib::Response& res) { post_signal(req, res); });
  http.Post("/api/v1/convert", [this](const httplib::Request& req, httplib::Response& res) {
    post_convert(req, res);
  });

  http.Get("/api/v1/patches", [this](const httplib::Request& req, httplib::Response& res) {
    if (!authenticate(req, res)) return;
    if (auto all = all_patches(res)) res.set_content(patches_json(*all), kJson);
  });

  http.Get(R"(/api/v1/patches/(\d{1,18}))",
           [this](const httplib::Request& req, httplib::Response& res) {
             if (!authenticate(req, res)) return;
             const std::int64_t number = std::stoll(req.matches[1].str());
             std::optional<PatchEntry> entry = store.patch(number);
             if (!entry || entry->status == "pending") {
               // Outcomes not seen by this process (before a restart) are in the journal.
               if (auto all = all_patches(res)) {
                 for (const PatchEntry& e : *all) {
                   if (e.number == number) entry = e;
                 }
               } else {
                 return;
               }
             }
             if (!entry) {
               send_error(res, 404, fmt::format("no patch {} (submitted or journaled)", number));
               return;
             }
             res.set_content(patch_json(*entry), kJson);
           });

  http.Get("/api/v1/events", [this](const httplib::Request& req, httplib::Response& res) {
    events(req, res);
  });

  http.Get("/api/v1/history", [this](const httplib::Request& req, httplib::Response& res) {
    if (!authenticate(req, res)) return;
    const auto bound = [&](const char* name, double fallback) -> std::optional<double> {
      if (!req.has_param(name)) return fallback;
      auto v = parse_number(req.get_param_value(name));
      if (!v || !std::isfinite(*v)) return std::nullopt;
      return v;
    };
    auto from = bound("from", 0);
    auto to = bound("to", std::numeric_limits<double>::max());
    if (!from || !to) {
      send_error(res, 400, "from and to are run times in seconds");
      return;
    }
    std::string error;
    auto answer = history.between(*from, *to, error);
    if (!answer) {
      send_error(res, 500, "cannot read the journal: " + error);
      return;
    }
    send_uncompressed(res, std::move(*answer), kJson);
  });

  http.Get("/kml/live.kml", [this](const httplib::Request& req, httplib::Response& res) {
    if (!authenticate(req, res)) return;
    const std::string host = req.get_header_value("Host");
    const std::string url =
        fmt::format("http://{}/kml/fleet.kml?token={}",
                    host.empty() ? fmt::format("{}:{}", options.host, options.port) : host,
                    httplib::detail::encode_query_param(credential(req).token));
    res.set_content(live_kml(url), "application/vnd.google-earth.kml+xml");
  });

  http.Get("/kml/fleet.kml", [this](const httplib::Request& req, httplib::Response& res) {
    if (!authenticate(req, res)) return;
    if (auto s = snapshot(res)) {
      res.set_content(fleet_kml(*s, store.tracks()), "application/vnd.google-earth.kml+xml");
    }
  });

  // Everything else, and httplib's own refusals (413, 400): one JSON error.
  http.set_error_handler([](const httplib::Request& req, httplib::Response& res) {
    if (!res.body.empty()) return;
    const std::string message =
        res.status == 404   ? fmt::format("no such resource: {} {}", req.method, req.path)
        : res.status == 413 ? "the request body is larger than the server's limit"
                            : fmt::format("HTTP {}", res.status);
    res.set_content(error_json(message), kJson);
  });
}

// POST /api/v1/signals/NAME (server/signal_route.h).
void Server::Impl::post_signal(const httplib::Request& req, httplib::Response& res) {
  Via via = Via::None;
  std::optional<User> user = authenticate(req, res, &via);
  if (!user) return;
  const std::string origin = req.get_header_value("Origin");
  if (via == Via::Cookie && (origin.empty() || origin != "http://" + req.get_header_value("Host"))) {
    send_error(res, 403, "a request authenticated by cookie must come from this server's origin");
    return;
  }
  if (read_only.load()) {
    send_error(res, 409, "the run has ended: the server answers read-only");
    return;
  }
  auto snap = snapshot(res);
  if (!snap) return;
  SignalAnswer answer =
      server::post_signal(*user, *snap->state, req.matches[1].str(), req.body, options.signals);
  if (answer.status >= 400) {
    send_error(res, answer.status, answer.message);
    return;
  }
  res.status = answer.status;
  res.set_content(nlohmann::json{{"accepted", true}, {"message", answer.message}}.dump(), kJson);
}

// POST /api/v1/convert?to=xml|text (server/convert_route.h): any role; it reads nothing
// of the run, so it is answered after the run's end too.
void Server::Impl::post_convert(const httplib::Request& req, httplib::Response& res) {
  Via via = Via::None;
  if (!authenticate(req, res, &via)) return;
  const std::string origin = req.get_header_value("Origin");
  if (via == Via::Cookie && (origin.empty() || origin != "http://" + req.get_header_value("Host"))) {
    send_error(res, 403, "a request authenticated by cookie must come from this server's origin");
    return;
  }
  if (req.body.size() > options.max_body_bytes) {  // httplib refuses most of these first
    send_error(res, 413,
               fmt::format("the document is larger than {} bytes", options.max_body_bytes));
    return;
  }
  frontend::ReadOptions read;
  read.max_depth = options.max_depth;
  ConvertAnswer answer = convert_document(
      req.body, media_type(req), req.has_param("to") ? req.get_param_value("to") : "", read);
  res.status = answer.status;
  res.set_content(answer.body, answer.content_type);
}

void Server::Impl::post_patch(const httplib::Request& req, httplib::Response& res) {
  Via via = Via::None;
  std::optional<User> user = authenticate(req, res, &via);
  if (!user) return;
  if (via == Via::Cookie) {
    // A cookie travels with cross-site requests too: only the page's own origin may post.
    const std::string origin = req.get_header_value("Origin");
    if (origin.empty() || origin != "http://" + req.get_header_value("Host")) {
      send_error(res, 403, "a request authenticated by cookie must come from this server's origin");
      return;
    }
  }
  if (user->role == Role::Viewer) {
    send_error(res, 403, fmt::format("user '{}' is a viewer: submitting patches needs the "
                                     "operator or admin role",
                                     user->name));
    return;
  }
  const bool dry_run = req.has_param("dry_run") && req.get_param_value("dry_run") != "0";
  if (read_only.load() && !dry_run) {
    send_error(res, 409, "the run has ended: the server answers read-only");
    return;
  }
  const std::string type = media_type(req);
  std::optional<frontend::Syntax> syntax;
  if (type == "text/plain" || type == "text/x-csl") syntax = frontend::Syntax::Text;
  if (type == "application/xml" || type == "text/xml") syntax = frontend::Syntax::Xml;
  if (!syntax) {
    send_error(res, 415, fmt::format("Content-Type '{}': send RPL as text/plain, text/x-csl or "
                                     "application/xml",
                                     type));
    return;
  }
  if (req.body.size() > options.max_body_bytes) {  // httplib refuses most of these first
    send_error(res, 413, fmt::format("the patch is larger than {} bytes", options.max_body_bytes));
    return;
  }
  auto snap = snapshot(res);
  if (!snap) return;

  // The same parse and check the engine will do, so errors come back located in the
  // submitted text rather than as a rejected file later.
  SourceManager sources;
  Diagnostics diags;
  // Unnamed stand-ins for the engine's sources, so the patch's id is none of theirs
  // (sources_in_use); reports print their locations as "line L".
  for (std::int32_t i = sources_in_use(*snap->state); i > 0; --i) sources.add("", "");
  // The dry run's report names the source as the client's file (cslc submit --dry-run
  // prints what `cslc analyze --patch FILE` prints); the name is only echoed back.
  const SourceId id =
      sources.add(req.has_param("name") ? req.get_param_value("name") : "patch", req.body);
  frontend::ReadOptions read;
  read.max_depth = options.max_depth;
  std::optional<ast::Document> document = frontend::parse(sources, id, diags, syntax, read);
  const ast::RplProgram* parsed =
      document ? std::get_if<ast::RplProgram>(&document->body) : nullptr;
  if (document && parsed == nullptr) {
    diags.error(document->location(), "expected an RPL program; this is an MCL controller");
  }
  if (parsed != nullptr) ir::check_rpl_standalone(*parsed, diags, options.max_depth);
  if (parsed == nullptr || diags.has_errors()) {
    send_error(res, 422, "the patch does not parse or check", &diags, id);
    return;
  }
  const ast::RplProgram& program = *parsed;
  if (user->role == Role::Operator && !user->scope.empty()) {
    if (auto violation = scope_violation(*snap->state, program, user->scope)) {
      Diagnostics scope_diags;
      scope_diags.error(violation->location, violation->message);
      send_error(res, 403, violation->message, &scope_diags, id);
      return;
    }
  }
  analysis::PrePatchOptions review;
  review.analysis.period = options.period;
  review.now = snap->time;
  const analysis::PrePatchReport report = analysis::check_patch(*snap->state, program, review);
  if (!report.applies) {
    send_error(res, 422, "the patch would not apply to the current state",
               &report.patch_diagnostics, id);
    return;
  }
  if (dry_run) {
    res.set_content(analysis::render_json(report, &sources), kJson);
    return;
  }
  const std::string xml =
      *syntax == frontend::Syntax::Xml ? req.body : frontend::write_xml(*document);
  std::string error;
  std::optional<std::int64_t> number =
      store.submit(user->name, snap->time, folder, xml, options.sync, error, snap->next_rpl);
  if (!number) {
    send_error(res, 500, "cannot write the patch into the RPL folder: " + error);
    return;
  }
  res.status = 202;
  res.set_content(nlohmann::json{{"number", *number}, {"status", "pending"}}.dump(), kJson);
}

void Server::Impl::events(const httplib::Request& req, httplib::Response& res) {
  if (!authenticate(req, res)) return;
  std::int64_t last = store.last_event_id();
  const std::string header = req.get_header_value("Last-Event-ID");
  if (!header.empty()) {
    // Another process's id, or none: treated as too old, so the client resyncs.
    last = parse_event_id(event_epoch, header).value_or(-1);
  }
  res.set_header("Cache-Control", "no-cache");
  auto position = std::make_shared<std::int64_t>(last);
  auto greeted = std::make_shared<bool>(header.empty());
  auto idle_since = std::make_shared<std::chrono::steady_clock::time_point>(
      std::chrono::steady_clock::now());
  res.set_chunked_content_provider(
      "text/event-stream", [this, position, greeted, idle_since](std::size_t,
                                                                 httplib::DataSink& sink) {
        const auto id = [this](std::int64_t n) { return format_event_id(event_epoch, n); };
        if (stopping.load()) return false;
        const auto write = [&](const std::string& text) {
          return sink.write(text.data(), text.size());
        };
        if (*greeted) {
          // A new stream starts with where the run is, so a client sees something at once.
          *greeted = false;
          auto s = store.latest();
          const std::string hello =
              nlohmann::json{{"cycle", s ? s->cycle : -1}, {"time", s ? s->time : 0.0}}.dump();
          if (!write(fmt::format("id: {}\nevent: hello\ndata: {}\n\n", id(*position), hello))) {
            return false;
          }
        }
        std::optional<std::vector<Event>> events = store.events_after(*position);
        if (!events) {
          *position = store.last_event_id();
          return write(fmt::format("id: {}\nevent: resync\ndata: {{}}\n\n", id(*position)));
        }
        if (events->empty()) {
          store.wait_for_event(*position, kStreamWaitMs);
          const auto now = std::chrono::steady_clock::now();
          if (std::chrono::duration<double>(now - *idle_since).count() >= kKeepAliveSeconds) {
            *idle_since = now;
            return write(": keep-alive\n\n");
          }
          return true;
        }
        for (const Event& e : *events) {
          if (!write(fmt::format("id: {}\nevent: {}\ndata: {}\n\n", id(e.id), e.type, e.data))) {
            return false;
          }
          *position = e.id;
        }
        *idle_since = std::chrono::steady_clock::now();
        return true;
      });
}

namespace {

// Debian's cpp-httplib is a compiled library (0.11.4) whose listen backlog is fixed at 5:
// 500 clients connecting at once overflow it and then wait on their SYN retries (1, 3,
// 7, 15 s ...). Linux takes a second listen() on a listening socket as a new backlog, so
// the socket bound to `port` is found among this process's descriptors and given
// SOMAXCONN.
void raise_listen_backlog(int port) {
  constexpr int kDescriptorsScanned = 4096;
  for (int fd = 0; fd < kDescriptorsScanned; ++fd) {
    int listening = 0;
    socklen_t size = sizeof listening;
    if (::getsockopt(fd, SOL_SOCKET, SO_ACCEPTCONN, &listening, &size) != 0 || listening == 0) {
      continue;
    }
    sockaddr_storage address{};
    socklen_t length = sizeof address;
    if (::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length) != 0) continue;
    int bound = -1;
    if (address.ss_family == AF_INET) {
      bound = ntohs(reinterpret_cast<const sockaddr_in*>(&address)->sin_port);
    } else if (address.ss_family == AF_INET6) {
      bound = ntohs(reinterpret_cast<const sockaddr_in6*>(&address)->sin6_port);
    }
    if (bound == port) ::listen(fd, SOMAXCONN);
  }
}

}  // namespace

Server::Server(ServerOptions options, Users users, SnapshotStore& store)
    : impl_(std::make_unique<Impl>(std::move(options), std::move(users), store, read_only_)) {}

Server::~Server() { stop(); }

bool Server::start(std::string& error) {
  Impl& s = *impl_;
  const std::size_t threads = s.options.threads;
  // httplib owns the queue it is given (its API takes a raw pointer).
  s.http.new_task_queue = [threads] { return new httplib::ThreadPool(threads); };
  s.http.set_payload_max_length(s.options.max_body_bytes);
  // An idle connection (also one that connected and sent nothing) is closed after 1 s:
  // httplib's stop() does not interrupt that wait, so it bounds the time shutdown takes.
  s.http.set_keep_alive_timeout(1);
  s.http.set_read_timeout(10, 0);
  // A client that stops reading holds its thread until a write has waited this long
  // with its socket buffer full; short, so shutdown never waits long for one.
  s.http.set_write_timeout(1, 0);
  s.routes();
  if (s.options.port == 0) {
    port_ = s.http.bind_to_any_port(s.options.host);
  } else {
    port_ = s.http.bind_to_port(s.options.host, s.options.port) ? s.options.port : -1;
  }
  if (port_ <= 0) {
    error = fmt::format("cannot listen on {}:{}: {}", s.options.host, s.options.port,
                        std::strerror(errno));
    return false;
  }
  s.options.port = port_;
  raise_listen_backlog(port_);
  const int nice = s.options.nice;
  const bool idle_class = s.options.idle_class;
  s.thread = std::thread([&s, nice, idle_class] {
    // Linux keeps a nice value and a scheduling class per thread and a new thread starts
    // with its creator's: cpp-httplib makes its pool's threads inside listen_after_bind(),
    // on this thread, so they all run at this one's. Raising one's own nice value, and
    // moving oneself to SCHED_IDLE, need no privilege.
    const auto self = static_cast<id_t>(::gettid());
    errno = 0;
    const int current = ::getpriority(PRIO_PROCESS, self);
    if (errno == 0 && nice > current) ::setpriority(PRIO_PROCESS, self, nice);
    if (idle_class) {
      const sched_param none{};
      ::sched_setscheduler(static_cast<pid_t>(self), SCHED_IDLE, &none);
    }
    s.relay = std::thread([&s] { s.store.relay_events(s.stopping); });  // at the same nice value
    s.http.listen_after_bind();
  });
  // 0.11 has no wait_until_ready(): the listener is bound already; wait for the loop.
  for (int i = 0; i < 200 && !s.http.is_running(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

std::string Server::base_url() const {
  return fmt::format("http://{}:{}", impl_->options.host, port_);
}

void Server::stop() {
  if (!impl_ || !impl_->thread.joinable()) return;
  impl_->stopping.store(true);
  impl_->store.wake_all();
  impl_->http.stop();
  impl_->thread.join();
  if (impl_->relay.joinable()) impl_->relay.join();
}

}  // namespace csl::server
