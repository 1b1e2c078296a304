// POST /api/v1/signals/NAME (server/signal_route.h, docs/SERVER.md "Signals"): roles,
// scopes, bodies, and the way through the engine's queue into the journal and history.
#include <gtest/gtest.h>

#include "frontend/load.h"
#include "runtime/engine/engine.h"
#include "runtime/engine/signal_queue.h"
#include "server/server.h"
#include "server/signal_route.h"
#include "server/snapshot_store.h"
#include "tests/runtime_engine/engine_fixture.h"
// After the project's headers: <resolv.h>, which it pulls in, defines a macro `_res`.
#include <httplib.h>

namespace csl::server {
namespace {

using runtime::testing::TempDir;

// Zone Z reads signal `inside`; the top level reads `outside`.
runtime::CslState zones_state() {
  SourceManager sources;
  Diagnostics diags;
  const SourceId id = sources.add("test.csl", R"(mcl {
  transition t;
  iarc a: 7 -> t when signal outside remove one;
  mission 7 = visit point (35.7, -120.7);
  mission Z {
    transition u;
    iarc b: Z1 -> u when signal inside remove one clear;
    mission Z1 = visit point (35.72, -120.77);
  }
}
)");
  auto doc = frontend::parse(sources, id, diags, frontend::Syntax::Text);
  EXPECT_TRUE(doc) << "the test controller does not parse";
  auto state = runtime::CslState::load(std::get<ast::MclDocument>(doc->body), 0, diags);
  EXPECT_TRUE(state) << "the test controller does not load";
  return std::move(*state);
}

User operator_in(std::vector<std::string> scope) {
  return User{"ann", Role::Operator, std::string(64, '0'), std::move(scope)};
}

TEST(SignalRoute, AScopedOperatorSetsASignalReadInsideItsScope) {
  runtime::SignalQueue queue("server");
  auto answer = post_signal(operator_in({"Z"}), zones_state(), "inside",
                            R"({"value": true, "lat": 35.72, "lon": -120.77})", &queue);
  EXPECT_EQ(answer.status, 202) << answer.message;
  auto updates = queue.poll(0);
  ASSERT_EQ(updates.size(), 1u);
  EXPECT_EQ(updates[0].source, "server:ann");
  ASSERT_TRUE(updates[0].point);
  EXPECT_DOUBLE_EQ(updates[0].point->lon, -120.77);
}

TEST(SignalRoute, AScopedOperatorIsRefusedASignalReadOutsideOrNowhere) {
  runtime::SignalQueue queue("server");
  auto outside = post_signal(operator_in({"Z"}), zones_state(), "outside", R"({"value": true})", &queue);
  EXPECT_EQ(outside.status, 403);
  EXPECT_NE(outside.message.find("input arc 'a', outside your scope (Z)"), std::string::npos)
      << outside.message;
  auto unused = post_signal(operator_in({"Z"}), zones_state(), "nobody", R"({"value": true})", &queue);
  EXPECT_EQ(unused.status, 403);
  EXPECT_TRUE(queue.poll(0).empty());
  // Unscoped operators and admins set any signal.
  EXPECT_EQ(post_signal(operator_in({}), zones_state(), "nobody", R"({"value": true})", &queue).status, 202);
}

TEST(SignalRoute, AViewerIsRefused) {
  runtime::SignalQueue queue("server");
  User viewer{"vic", Role::Viewer, std::string(64, '0'), {}};
  EXPECT_EQ(post_signal(viewer, zones_state(), "inside", R"({"value": true})", &queue).status, 403);
}

TEST(SignalRoute, AMalformedBodyIs400) {
  runtime::SignalQueue queue("server");
  const User admin{"root", Role::Admin, std::string(64, '0'), {}};
  for (const char* body : {"", "{", "[true]", R"({"value": "yes"})", R"({"lat": 1, "lon": 2})",
                           R"({"value": true, "lat": 1})", R"({"value": true, "colour": "red"})",
                           R"({"value": true, "lat": "1", "lon": 2})"}) {
    SCOPED_TRACE(body);
    EXPECT_EQ(post_signal(admin, zones_state(), "inside", body, &queue).status, 400);
  }
  EXPECT_EQ(post_signal(admin, zones_state(), "not a name", R"({"value": true})", &queue).status, 400);
  EXPECT_TRUE(queue.poll(0).empty());
}

TEST(SignalRoute, NaNInfinityAndOutOfRangeCoordinatesAreRefused) {
  runtime::SignalQueue queue("server");
  const User admin{"root", Role::Admin, std::string(64, '0'), {}};
  for (const char* body : {R"({"value": true, "lat": NaN, "lon": 0})",
                           R"({"value": true, "lat": 1e999, "lon": 0})",
                           R"({"value": true, "lat": 0, "lon": -1e999})",
                           R"({"value": true, "lat": 90.5, "lon": 0})",
                           R"({"value": true, "lat": 0, "lon": 181})"}) {
    SCOPED_TRACE(body);
    EXPECT_EQ(post_signal(admin, zones_state(), "inside", body, &queue).status, 400);
  }
  EXPECT_TRUE(queue.poll(0).empty());
}

TEST(SignalRoute, ThroughHttpTheNextCycleSetsTheSignalAndTheHistoryShowsIt) {
  TempDir tmp;
  SnapshotStore store{StoreLimits{4, 10, 0.5}};
  runtime::NullCcs port;
  runtime::PosixFileWriter writer{runtime::SyncMode::None};
  runtime::SignalQueue queue("server");
  runtime::testing::EngineSetup setup{tmp / "rpl", tmp / "out"};
  runtime::EngineConfig config = setup.config();
  config.observer = &store;
  config.signal_sources = {&queue};
  auto opened = runtime::Engine::open(config, port, writer);
  ASSERT_TRUE(opened.engine) << opened.error;
  ServerOptions options;
  options.rpl_dir = tmp / "rpl";
  options.journal_path = tmp / "out/journal.sqlite";
  options.threads = 4;
  options.sync = runtime::SyncMode::None;
  options.signals = &queue;
  const std::string token = random_token();
  Server server(options, Users::single_admin(token), store);
  std::string error;
  ASSERT_TRUE(server.start(error)) << error;
  httplib::Client c("127.0.0.1", server.port());
  c.set_connection_timeout(5);
  c.set_read_timeout(5);
  const httplib::Headers auth{{"Authorization", "Bearer " + token}};

  auto bad = c.Post("/api/v1/signals/truck", auth, R"({"value": true, "lat": NaN})", "application/json");
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->status, 400) << bad->body;
  auto none = c.Post("/api/v1/signals/truck", R"({"value": true})", "application/json");
  ASSERT_TRUE(none);
  EXPECT_EQ(none->status, 401);
  auto ok = c.Post("/api/v1/signals/truck", auth, R"({"value": true, "lat": 35.7, "lon": -120.7})",
                   "application/json");
  ASSERT_TRUE(ok);
  EXPECT_EQ(ok->status, 202) << ok->body;
  ASSERT_TRUE(opened.engine->run_cycle(error)) << error;
  EXPECT_TRUE(opened.engine->state().signal_set("truck"));
  EXPECT_EQ(opened.engine->state().signal("truck")->source, "server:admin");
  auto history = c.Get("/api/v1/history?from=0&to=10", auth);
  ASSERT_TRUE(history);
  EXPECT_NE(history->body.find(R"("signal":"truck")"), std::string::npos) << history->body;
  EXPECT_NE(history->body.find(R"("source":"server:admin")"), std::string::npos) << history->body;
  server.set_read_only();
  auto late = c.Post("/api/v1/signals/truck", auth, R"({"value": false})", "application/json");
  ASSERT_TRUE(late);
  EXPECT_EQ(late->status, 409);
  server.stop();
}

}  // namespace
}  // namespace csl::server
